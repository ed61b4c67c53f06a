# Canonical pour: pick source -> safe pose -> move_to_pour -> pour -> safe pose -> place source back.
name: pour
description: Pour task.source into task.target and put the source back where it stood.
root:
  sequence:
    - retry: {skill: pick, args: {object: {slot: task.source}}}
      attempts: 3
    - safe_pose:
        retry: {skill: move_to_pour, args: {target: {slot: task.target}, tilt_deg: {slot: task.tilt_deg}}}
        attempts: 3
      before: true
    - retry: {skill: pour, args: {target: {slot: task.target}, tilt_deg: {slot: task.tilt_deg}, duration_s: {slot: task.duration_s}}}
      attempts: 3
      safe_pose_before_retry: false
    - safe_pose:
        retry: {skill: place, args: {}}
        attempts: 3
      before: true
  name: pour task
