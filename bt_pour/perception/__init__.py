"""Perception: an RGB-D camera (simulated D435i or a RealSense), detectors, lifting to base-frame objects, calibration.

Data flows camera → `detect(rgb, depth)` → `Lifter.lift` → perceived `SceneDescription` → the
runtime's `setup_scene` (a new scene revision). The estimator never reads the simulator's ground
truth; only the simulated sensor (rendering, noise) and the labelled `oracle` detector do.
"""
