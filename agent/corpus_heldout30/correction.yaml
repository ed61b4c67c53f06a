# Held-out-30: self-correction. Scene named per case.
scene: farmhouse
cases:
  - {instruction: "pour the milk into the blue mug — sorry, the green mug", category: correction, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {instruction: "tip the lentils into the big bowl, no wait, the small one", category: correction, expect: {kind: task, source: jar_lentils, target: bowl_white, pour: true}}
  - {instruction: "pour the coffee into the tall glass... actually make that the white bowl", category: correction, expect: {kind: task, source: mug_blue, target: bowl_white, pour: true}}
  - {instruction: "put the pear in the white bowl, I mean the blue one", category: correction, expect: {kind: task, source: pear_1, target: bowl_blue, pour: false}}
  - {instruction: "pour the milk into the green mug - no actually, never mind, forget it", category: correction, expect: [{kind: unsupported}, {kind: clarify}], note: "the request is withdrawn"}
  - {scene: juicebar, instruction: "pour the yellow cup into the small glass, er, no, the orange cup", category: correction, expect: {kind: task, source: cup_orange, target: glass_small, pour: true}}
  - {scene: juicebar, instruction: "the tea into the red bowl. Scratch that, the big bowl", category: correction, expect: {kind: task, source: pitcher_tea, target: bowl_big, pour: true}}
  - {scene: juicebar, instruction: "pour the water into the white cup, sorry I meant the small glass", category: correction, expect: {kind: task, source: bottle_water, target: glass_small, pour: true}}
  - {scene: juicebar, instruction: "put the apple in the big bowl - oops, the lime, not the apple", category: correction, expect: {kind: task, source: lime_1, target: bowl_big, pour: false}}
  - {scene: bistro, instruction: "pour the juice into the tall glass, or rather the empty mug", category: correction, expect: {kind: task, source: glass_3, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "pour the water into the bowl. correction: into the tall glass", category: correction, expect: {kind: task, source: glass_2, target: glass_1, pour: true}}
  - {scene: bistro, instruction: "put the plum in the tall glass — no hang on, in the bowl", category: correction, expect: {kind: task, source: plum_1, target: bowl_grey, pour: false}}
  - {scene: bistro, instruction: "pour the water into the empty mug, sorry, the empty glass", category: correction, expect: {kind: task, source: glass_2, target: glass_1, pour: true}}
  - {scene: default, instruction: "pour the water into the green bowl, wait no, the red cup", category: correction, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: default, instruction: "pour the juice, no sorry, the water, into the green bowl", category: correction, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {scene: t2, instruction: "pour the juice into the bowl, actually, make it the milk", category: correction, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the small bowl - sorry, the mixing bowl", category: correction, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}}
  - {scene: drinks, instruction: "pour the tea into the white cup, I mean the yellow mug", category: correction, expect: {kind: task, source: cup_tea, target: mug_empty, pour: true}}
  - {scene: counter, instruction: "pour the rice into the big bowl; no, the cereal bowl, my mistake", category: correction, expect: {kind: task, source: jar_rice, target: bowl_cereal, pour: true}}
  - {scene: picnic, instruction: "pour the juice into the blue bowl... sorry, I meant the water", category: correction, expect: {kind: task, source: glass_short, target: bowl_blue, pour: true}}
  - {scene: fruitbowl, instruction: "put the orange in the small bowl, no, the big one", category: correction, expect: {kind: task, source: orange_1, target: bowl_big, pour: false}}
  - {scene: t3, instruction: "tip the beans into the red cup, no, into the bowl", category: correction, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: bar, instruction: "pour the tea into the red bowl.. hmm, on second thoughts the white bowl", category: correction, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
