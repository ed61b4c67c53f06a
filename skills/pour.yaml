name: pour
description: Tilt the held container about its lip toward the target as fast as its stream still lands inside, hold until the flow has stopped, and return upright.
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
    maximum: ceiling  # the pour's bound (the steepest material's tilt and 5 deg of margin)
    optional: true  # default: the material class's maximum tilt (liquid 100 deg = 90 + the fill's onset lag, granular 130, discrete 120)
  duration_s:
    type: number
    unit: s
    description: hold at the final tilt
    exclusive_minimum: 0
    maximum: ceiling  # the pour's bound on a hold
    optional: true  # default: until the flow model says the flow has stopped, plus 0.5 s (liquid) / 0.2 s (granular); the class's fixed hold without a flow law (discrete 2 s; liquid 1.5 s, granular 2.5 s with no fill)
  max_rate_deg_s:
    type: number
    unit: deg/s
    description: fastest tilt rate while the container holds material (the verifier checks the motion against this bound; back upright once the pour has emptied the source only the joint limits bound it)
    minimum: 5
    maximum: ceiling  # the pour template's fastest tilt
    optional: true
preconditions: [holding_container, above_target]
