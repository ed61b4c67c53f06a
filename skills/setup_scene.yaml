name: setup_scene
description: Replace the planning scene with a shipped scene (scenes/<name>.yaml) and put the arm at the safe pose. Moves nothing physically; every earlier plan becomes stale.
kind: configuring
handler: setup_scene
parameters:
  scene:
    type: string
    description: name of a shipped scene
    enum: [default, t1, t2, t3, t4, fruit]
