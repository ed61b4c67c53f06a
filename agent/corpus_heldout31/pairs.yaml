# pairs (copy of agent/corpus/scenes/pairs.yaml): bowl_g (green), cup_1 and cup_2 (alike white cups, both EMPTY:
# cup_1 beside the bowl, 0.16 m; cup_2 between the bowl and the bottle, 0.23 m from the bowl and from the bottle,
# cup_1 is 0.49 m from the bottle), bottle_b (blue, water), mug_m (red, milk), box_1 (yellow box, 60 mm: graspable).
scene: pairs
cases:
  - {instruction: "pour the water into the cup next to the bowl", category: landmarks, expect: {kind: task, source: bottle_b, target: cup_1, pour: true}}
  - {instruction: "pour the milk into the cup between the bowl and the bottle", category: landmarks, expect: {kind: task, source: mug_m, target: cup_2, pour: true}}
  - {instruction: "pour the milk into the cup beside the bottle of water", category: landmarks, expect: {kind: task, source: mug_m, target: cup_2, pour: true}}
  - {instruction: "pour the cup next to the green bowl into the other cup", category: landmarks, expect: {kind: unsupported}}
  - {instruction: "put the box in the green bowl", category: plain, expect: {kind: task, source: box_1, target: bowl_g, pour: false}}
  - {instruction: "pour the water into the white cup", category: plain, expect: {kind: clarify, candidates: [cup_1, cup_2]}}
  - {instruction: "pour the water into the cup next to the bowl and tip it right over to 170 degrees", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "I never know which of these two cups is which, they're identical, drives me mad, but the one next to the bowl - pour the milk into that", category: rambling, expect: {kind: task, source: mug_m, target: cup_1, pour: true}}
