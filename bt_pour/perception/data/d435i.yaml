# Intel RealSense D435i, colour stream 640x480, depth aligned to colour.
# Override with `--camera-file F` or a scene's `camera: {file: F}`; `bt-pour calibrate` writes a copy with
# the estimated T_base_camera (camera -> robot base) added.
name: d435i_color_640x480
width: 640
height: 480
# Nominal colour intrinsics of the D435i at 640x480 (a device's own factory values are close: fx ~ fy ~ 615 px).
# The principal point is centred: cx = W/2 - 0.5, cy = H/2 - 0.5 (pixel centres at integers, as OpenCV).
fx: 615.0
fy: 615.0
cx: 319.5
cy: 239.5
# The colour stream reports Brown-Conrady with (near) zero coefficients; a real device's are read from it.
distortion: [0.0, 0.0, 0.0, 0.0, 0.0]
depth:
  # Axial noise sigma_z = z^2 * subpixel / (focal_px * baseline): Intel's stereo RMS-error model
  # (Grunnet-Jepsen et al., "Tuning depth cameras for best performance", Intel RealSense white paper).
  baseline_m: 0.050        # D435i stereo baseline (datasheet)
  focal_px: 446.8          # depth focal length at 848x480: 424 / tan(87 deg / 2), HFOV 87 deg (datasheet)
  subpixel: 0.08           # subpixel disparity RMS, the white paper's typical value for a textured scene
  units_m: 0.001           # depth units (the device's default depth scale)
  min_m: 0.28              # minimum depth at 848x480 (datasheet)
  max_m: 3.0               # beyond this the simulated sensor returns nothing
  # Dropouts (pixels with no depth). Stereo occlusion beside near edges is computed from the geometry;
  # these are the probabilities of the other, material-dependent holes.
  edge_dropout: 0.5        # flying pixels at depth discontinuities are removed (D435 invalidates them)
  discontinuity_m: 0.02    # a step larger than this between neighbouring pixels is a discontinuity
  transparent_dropout: 0.7 # glass: the projector pattern passes through; most pixels come back empty
  glossy_dropout: 0.25     # specular metal/glazed surfaces: patchy holes
  range_error_rms: 0.02    # depth RMS error <= 2 % of the range (D400 datasheet; at 2 m, 80 % of the FOV)
