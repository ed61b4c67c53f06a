name: pour
description: Tilt the held container about its lip toward the target in steps, dwell, hold, and return upright.
kind: actuating
template: pour
parameters:
  target:
    type: object_id
    description: the container being poured into
    reference: {container: true, not_held: true}
  tilt_deg:
    type: number
    unit: deg
    description: final tilt from upright
    minimum: 0
    maximum: 135
    default: 100
  duration_s:
    type: number
    unit: s
    description: hold at the final tilt
    exclusive_minimum: 0
    maximum: 10
    default: 2
preconditions: [holding_container, above_target]
