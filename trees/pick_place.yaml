# Fruit into bowl: pick task.source, put it into task.target. No task-specific code.
name: pick_place
description: Pick task.source and place it into task.target.
root:
  sequence:
    - retry: {skill: pick, args: {object: {slot: task.source}}}
      attempts: 3
    - safe_pose:
        retry: {skill: place, args: {target: {slot: task.target}}}
        attempts: 3
      before: true
      after: true
  name: pick and place
