name: go_to_safe_pose
description: Move to the predefined safe pose above the table (with a held object upright).
kind: actuating
template: go_to_safe_pose
parameters: {}
