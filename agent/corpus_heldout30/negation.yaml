# Held-out-30: negation, exclusion, contractions, trailing contrast. Scene named per case.
scene: farmhouse
cases:
  - {instruction: "pour the milk into a mug, not the blue one", category: negation, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {instruction: "not the big bowl, the small one - pour the coffee there", category: negation, expect: {kind: task, source: mug_blue, target: bowl_white, pour: true}}
  - {instruction: "pour the water into any bowl except the blue one", category: negation, expect: {kind: task, source: glass_short, target: bowl_white, pour: true}}
  - {instruction: "pour the coffee into the green mug. don't use the glasses", category: negation, expect: {kind: task, source: mug_blue, target: mug_green, pour: true}}
  - {instruction: "pour the lentils into the bowl that isn't blue", category: negation, expect: {kind: task, source: jar_lentils, target: bowl_white, pour: true}}
  - {scene: juicebar, instruction: "pour the juice from the orange cup, not the yellow one, into the white cup", category: negation, expect: {kind: task, source: cup_orange, target: cup_white, pour: true}}
  - {scene: juicebar, instruction: "the tea goes in a bowl, but not the big one", category: negation, expect: {kind: task, source: pitcher_tea, target: bowl_small, pour: true}}
  - {scene: juicebar, instruction: "pour the yellow cup into the white cup, not the glass", category: negation, expect: {kind: task, source: cup_yellow, target: cup_white, pour: true}}
  - {scene: juicebar, instruction: "put the fruit that isn't the apple into the red bowl", category: negation, expect: {kind: task, source: lime_1, target: bowl_small, pour: false}}
  - {scene: juicebar, instruction: "don't pour the tea anywhere, just put the lime into the big bowl", category: negation, expect: {kind: task, source: lime_1, target: bowl_big, pour: false}}
  - {scene: bistro, instruction: "pour the water into a mug, just not one that's got coffee in it", category: negation, expect: {kind: task, source: glass_2, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "pour every glass into the bowl except the one with juice", category: negation, expect: {kind: task, source: glass_2, target: bowl_grey, pour: true}, note: "glass_1 is empty so only glass_2 pours"}
  - {scene: bistro, instruction: "not the juice — the water. pour that into the empty mug", category: negation, expect: {kind: task, source: glass_2, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "pour the water into the tall glass, not into the bowl", category: negation, expect: {kind: task, source: glass_2, target: glass_1, pour: true}}
  - {scene: default, instruction: "pour the water into the cup that isn't blue", category: negation, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: default, instruction: "don't pour the juice, pour the water into the bowl", category: negation, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {scene: t2, instruction: "pour the milk into the bowl - not the juice, the milk", category: negation, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "pour all the cups into the bowl except the blue one", category: negation, expect: {kind: task, sources: [cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {scene: kitchen, instruction: "pour the coffee from the mug that isn't red into the measuring cup", category: negation, expect: {kind: task, source: mug_white, target: cup_measure, pour: true}}
  - {scene: drinks, instruction: "pour the water - not the jug, the glass - into the white cup", category: negation, expect: {kind: task, source: glass_tall, target: cup_empty, pour: true}}
  - {scene: counter, instruction: "pour the tea into the bowl that isn't the cereal bowl", category: negation, expect: {kind: task, source: teapot_1, target: bowl_big, pour: true}}
  - {scene: fruitbowl, instruction: "put the yellow fruit into the small bowl, the lemon not the banana", category: negation, expect: {kind: task, source: lemon, target: bowl_small, pour: false}}
  - {scene: drinks, instruction: "pour the water into the yellow mug but don't spill any", category: negation, expect: {kind: clarify, candidates: [glass_tall, jug_water]}, note: "two containers hold water"}
  - {scene: t1, instruction: "don't pour the water into the white cup", category: negation, expect: [{kind: unsupported}, {kind: clarify}]}
  - {scene: picnic, instruction: "pour the milk into the bowl, the one that isn't wide", category: negation, expect: {kind: task, source: jug_milk, target: bowl_blue, pour: true}}
