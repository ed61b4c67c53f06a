# Held-out-30: size words compare among ALL objects of the class, empty ones included. Scene named per case.
scene: bistro
cases:
  - {instruction: "pour the water into the tall glass", category: sizes, expect: {kind: task, source: glass_2, target: glass_1, pour: true}, fact: {tallest: [glass, glass_1]}}
  - {instruction: "pour the tall glass into the bowl", category: sizes, expect: {kind: unsupported}, fact: {tallest: [glass, glass_1], empty: glass_1}}
  - {instruction: "pour the short glass into the empty mug", category: sizes, expect: {kind: task, source: glass_3, target: mug_3, pour: true}, fact: {shortest: [glass, glass_3]}}
  - {instruction: "pour the tallest glass that has something in it into the bowl", category: sizes, expect: {kind: task, source: glass_2, target: bowl_grey, pour: true}}
  - {instruction: "fill the tallest glass with the juice", category: sizes, expect: {kind: task, source: glass_3, target: glass_1, pour: true}, fact: {tallest: [glass, glass_1]}}
  - {scene: farmhouse, instruction: "pour the milk into the tall glass", category: sizes, expect: {kind: task, source: jug_milk, target: glass_tall, pour: true}, fact: {tallest: [glass, glass_tall]}}
  - {scene: farmhouse, instruction: "pour the short glass into the small bowl", category: sizes, expect: {kind: task, source: glass_short, target: bowl_white, pour: true}, fact: {shortest: [glass, glass_short], narrowest: [bowl, bowl_white]}}
  - {scene: farmhouse, instruction: "pour the coffee into the small bowl", category: sizes, expect: {kind: task, source: mug_blue, target: bowl_white, pour: true}, fact: {narrowest: [bowl, bowl_white]}}
  - {scene: farmhouse, instruction: "pour the milk into the larger bowl", category: sizes, expect: {kind: task, source: jug_milk, target: bowl_blue, pour: true}, fact: {widest: [bowl, bowl_blue]}}
  - {scene: juicebar, instruction: "pour the tea into the little bowl", category: sizes, expect: {kind: task, source: pitcher_tea, target: bowl_small, pour: true}, fact: {narrowest: [bowl, bowl_small]}}
  - {scene: juicebar, instruction: "pour the water into the smaller glass", category: sizes, expect: {kind: task, source: bottle_water, target: glass_small, pour: true}, fact: {narrowest: [glass, glass_small], shortest: [glass, glass_small]}}
  - {scene: juicebar, instruction: "pour the big glass into the white cup", category: sizes, expect: {kind: unsupported}, fact: {widest: [glass, glass_pint], too_wide: glass_pint}}
  - {scene: juicebar, instruction: "pour the orange cup into the biggest bowl", category: sizes, expect: {kind: task, source: cup_orange, target: bowl_big, pour: true}, fact: {widest: [bowl, bowl_big]}}
  - {scene: picnic, instruction: "pour the juice into the tall glass", category: sizes, expect: {kind: task, source: glass_mid, target: glass_tall, pour: true}, fact: {tallest: [glass, glass_tall]}}
  - {scene: picnic, instruction: "pour the short glass into the wide bowl", category: sizes, expect: {kind: task, source: glass_short, target: bowl_wide, pour: true}, fact: {shortest: [glass, glass_short], widest: [bowl, bowl_wide]}}
  - {scene: picnic, instruction: "pour the tall glass into the blue bowl", category: sizes, expect: {kind: unsupported}, fact: {tallest: [glass, glass_tall], empty: glass_tall}}
  - {scene: bar, instruction: "pour the water into the tallest glass", category: sizes, expect: {kind: clarify, candidates: [glass_wide, pitcher_water]}, fact: {tallest: [glass, glass_high]}, note: "two containers hold water"}
  - {scene: bar, instruction: "pour the short glass into the small bowl", category: sizes, expect: {kind: task, source: glass_low, target: bowl_red, pour: true}, fact: {shortest: [glass, glass_low], narrowest: [bowl, bowl_red]}}
  - {scene: kitchen, instruction: "pour the milk into the big bowl", category: sizes, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}, fact: {widest: [bowl, bowl_big]}}
  - {scene: counter, instruction: "pour the tea into the smaller bowl", category: sizes, expect: {kind: task, source: teapot_1, target: bowl_cereal, pour: true}, fact: {narrowest: [bowl, bowl_cereal]}}
  - {scene: fruitbowl, instruction: "put the lemon in the smaller bowl", category: sizes, expect: {kind: task, source: lemon, target: bowl_small, pour: false}, fact: {narrowest: [bowl, bowl_small]}}
  - {scene: t4, instruction: "pour the water into the small cup", category: sizes, expect: {kind: clarify}, note: "the three cups are the same size and two things hold water"}
  - {scene: drinks, instruction: "pour the tall glass into the white cup", category: sizes, expect: {kind: task, source: glass_tall, target: cup_empty, pour: true}, fact: {tallest: [glass, glass_tall]}}
  - {scene: bistro, instruction: "pour the middle-sized glass into the bowl", category: sizes, expect: {kind: task, source: glass_2, target: bowl_grey, pour: true}}
