# heldout24, corpus scene pairs (copied): bowl_g (green), cup_1 and cup_2 (alike, white, empty; cup_2 23 cm from the
# bottle, cup_1 50 cm), bottle_b (blue bottle, water), mug_m (red mug, milk), box_1 (yellow box).
scene: pairs
cases:
  - {instruction: "pour the milk into the cup beside the bottle of water", category: landmarks, expect: {kind: task, source: mug_m, target: cup_2, pour: true}}
  - {instruction: "pour the bottle into the white cup furthest from the mug of milk", category: landmarks, expect: {kind: task, source: bottle_b, target: cup_1, pour: true}}
  - {instruction: "pour the milk into the white cup", category: plain, expect: {kind: clarify, candidates: [cup_1, cup_2]}}
  - {instruction: "pour both drinks into the green bowl", category: counting, expect: {kind: task, sources: [bottle_b, mug_m], unordered: true, target: bowl_g, pour: true}}
  - {instruction: "pour everything into the green bowl", category: everything, expect: {kind: task, sources: [bottle_b, mug_m], unordered: true, target: bowl_g, pour: true}}
  - {instruction: "hey hey, morning! could you be a gem and pour the milk into the green bowl", category: filler, expect: {kind: task, source: mug_m, target: bowl_g, pour: true}}
