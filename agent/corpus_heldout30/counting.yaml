# Held-out-30: counting (both, all three, "the two mugs at the back"). Scene named per case. "At the back" is
# far from the robot (the default viewpoint).
scene: bistro
cases:
  - {instruction: "pour the two mugs at the back into the bowl", category: counting, expect: {kind: task, sources: [mug_1, mug_2], unordered: true, target: bowl_grey, pour: true}}
  - {instruction: "pour both coffees into the bowl", category: counting, expect: {kind: task, sources: [mug_1, mug_2], unordered: true, target: bowl_grey, pour: true}}
  - {instruction: "empty all three glasses into the bowl", category: counting, expect: [{kind: task, sources: [glass_2, glass_3], unordered: true, target: bowl_grey, pour: true}, {kind: clarify}], note: "glass_1 is empty"}
  - {instruction: "pour all three mugs into the bowl", category: counting, expect: [{kind: task, sources: [mug_1, mug_2], unordered: true, target: bowl_grey, pour: true}, {kind: clarify}], note: "mug_3 is empty"}
  - {instruction: "pour both glasses that have something in them into the bowl", category: counting, expect: {kind: task, sources: [glass_2, glass_3], unordered: true, target: bowl_grey, pour: true}}
  - {instruction: "pour the mug into the bowl", category: counting, expect: {kind: clarify}, note: "three mugs, two with coffee"}
  - {instruction: "both back mugs into the bowl, ta", category: counting, expect: {kind: task, sources: [mug_1, mug_2], unordered: true, target: bowl_grey, pour: true}}
  - {scene: t2, instruction: "pour all three cups into the bowl", category: counting, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "pour both the water and the juice into the bowl", category: counting, expect: {kind: task, sources: [cup_A, cup_C], unordered: true, target: bowl_T, pour: true}}
  - {scene: default, instruction: "pour both drinks into the green bowl", category: counting, expect: {kind: task, sources: [cup_water, bottle_juice], unordered: true, target: bowl_green, pour: true}}
  - {scene: kitchen, instruction: "pour both mugs into the mixing bowl", category: counting, expect: {kind: task, sources: [mug_red, mug_white], unordered: true, target: bowl_big, pour: true}}
  - {scene: kitchen, instruction: "pour the two coffees into the small bowl", category: counting, expect: {kind: task, sources: [mug_red, mug_white], unordered: true, target: bowl_small, pour: true}}
  - {scene: counter, instruction: "pour both the carafe and the tumbler into the big bowl", category: counting, expect: {kind: task, sources: [carafe_1, tumbler_1], unordered: true, target: bowl_big, pour: true}}
  - {scene: picnic, instruction: "pour both the juice and the water into the wide bowl", category: counting, expect: {kind: task, sources: [glass_mid, glass_short], unordered: true, target: bowl_wide, pour: true}}
  - {scene: counter, instruction: "pour the tea and the juice, both of them, into the big bowl", category: counting, expect: {kind: task, sources: [teapot_1, tumbler_1], unordered: true, target: bowl_big, pour: true}}
  - {scene: juicebar, instruction: "pour both juices into the big bowl", category: counting, expect: {kind: task, sources: [cup_orange, cup_yellow], unordered: true, target: bowl_big, pour: true}}
  - {scene: juicebar, instruction: "pour the orange cup and the yellow cup, the pair of them, into the big bowl", category: counting, expect: {kind: task, sources: [cup_orange, cup_yellow], unordered: true, target: bowl_big, pour: true}}
  - {scene: juicebar, instruction: "pour the two bowls into the white cup", category: counting, expect: {kind: unsupported}, fact: {not_movable: [bowl_big, bowl_small]}}
  - {scene: farmhouse, instruction: "pour both mugs into the big bowl", category: counting, expect: [{kind: task, source: mug_blue, target: bowl_blue, pour: true}, {kind: clarify}], note: "mug_green is empty"}
  - {scene: picnic, instruction: "pour the milk and the tea, the two of them, into the wide bowl", category: counting, expect: {kind: task, sources: [jug_milk, flask_tea], unordered: true, target: bowl_wide, pour: true}}
  - {scene: row5, instruction: "pour the two cups that have something in them into the bowl", category: counting, expect: {kind: task, sources: [cup_1, cup_3], unordered: true, target: bowl_back, pour: true}}
  - {scene: fruitbowl, instruction: "put both yellow fruits in the small bowl", category: counting, expect: {kind: task, sources: [banana, lemon], unordered: true, target: bowl_small, pour: false}}
  - {scene: t3, instruction: "tip both the water and the beans into the big bowl", category: counting, expect: {kind: task, sources: [cup_water, cup_beans], unordered: true, target: bowl_big, pour: true}}
  - {scene: bar, instruction: "pour the two glasses that aren't empty into the white bowl", category: counting, expect: {kind: task, sources: [glass_wide, glass_low], unordered: true, target: bowl_white, pour: true}}
