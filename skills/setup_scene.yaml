name: setup_scene
description: Replace the planning scene and put the arm at the safe pose. With source file (default), a shipped scene (scenes/<name>.yaml); with source camera, the objects the camera perceives (the named scene gives the table, and in simulation the world the camera looks at). Moves nothing physically; every earlier plan becomes stale.
kind: configuring
handler: setup_scene
parameters:
  scene:
    type: string
    description: name of a shipped scene
    enum: [default, t1, t2, t3, t4, fruit]
  source:
    type: string
    description: where the objects come from (the scene file, or the camera through perception)
    enum: [file, camera]
    default: file
  detector:
    type: string
    description: the detector when source is camera (oracle is the simulator's ground truth, labelled as such)
    enum: [color, yolo, oracle]
    default: color
