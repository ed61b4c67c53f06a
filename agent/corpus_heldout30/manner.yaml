# Held-out-30: manner ("slowly", "gently") is fine within the limits; a stated tilt or hold is honoured; a tilt past
# the pour's ceiling is refused. Scene named per case.
scene: farmhouse
cases:
  - {instruction: "slowly pour the milk into the green mug", category: manner, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {instruction: "gently tip the lentils into the small bowl", category: manner, expect: {kind: task, source: jar_lentils, target: bowl_white, pour: true}}
  - {instruction: "carefully pour the nearly full glass into the tall glass, it'll slop otherwise", category: manner, expect: {kind: task, source: glass_short, target: glass_tall, pour: true}}
  - {instruction: "pour the coffee into the big bowl nice and slow", category: manner, expect: {kind: task, source: mug_blue, target: bowl_blue, pour: true}}
  - {scene: juicebar, instruction: "very gently, pour the tea into the big bowl", category: manner, expect: {kind: task, source: pitcher_tea, target: bowl_big, pour: true}}
  - {scene: juicebar, instruction: "pour the orange cup into the white cup, take your time", category: manner, expect: {kind: task, source: cup_orange, target: cup_white, pour: true}}
  - {scene: juicebar, instruction: "tilt the water bottle slowly into the small glass", category: manner, expect: {kind: task, source: bottle_water, target: glass_small, pour: true}}
  - {scene: juicebar, instruction: "pour the tea into the red bowl, tilting it to about 60 degrees", category: manner, expect: {kind: task, source: pitcher_tea, target: bowl_small, pour: true, tilt_deg: 60}}
  - {scene: juicebar, instruction: "pour the tea into the big bowl and tip it right over to 200 degrees", category: manner, expect: {kind: unsupported}, note: "past the pour's tilt ceiling (liquid 100 deg + margin)"}
  - {scene: bistro, instruction: "pour the water into the tall glass, carefully please", category: manner, expect: {kind: task, source: glass_2, target: glass_1, pour: true}}
  - {scene: bistro, instruction: "pour the juice into the bowl and hold it tipped for 3 seconds", category: manner, expect: {kind: task, source: glass_3, target: bowl_grey, pour: true, duration_s: 3}}
  - {scene: bistro, instruction: "tip the sweets into the bowl gently so they don't bounce out", category: manner, expect: {kind: task, source: jar_sweets, target: bowl_grey, pour: true}}
  - {scene: default, instruction: "pour the water into the red cup as slowly as you like", category: manner, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: default, instruction: "pour the juice into the green bowl at a tilt of 45 degrees", category: manner, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true, tilt_deg: 45}}
  - {scene: t1, instruction: "slowly and carefully, pour the water into the white cup", category: manner, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t2, instruction: "pour the milk into the bowl, gently does it", category: manner, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "tip the beans into the big bowl, steady as you go", category: manner, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the measuring cup sloooowly, it's my good cup", category: manner, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: drinks, instruction: "pour the tea into the yellow mug but gently, it's hot", category: manner, expect: {kind: task, source: cup_tea, target: mug_empty, pour: true}}
  - {scene: counter, instruction: "ever so gently pour the tea into the cereal bowl", category: manner, expect: {kind: task, source: teapot_1, target: bowl_cereal, pour: true}}
  - {scene: picnic, instruction: "pour the coffee into the blue bowl, only tilt it to 70 degrees", category: manner, expect: {kind: task, source: mug_coffee, target: bowl_blue, pour: true, tilt_deg: 70}}
  - {scene: fruit, instruction: "gently put the orange in the bowl", category: manner, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {scene: bar, instruction: "softly softly, pour the water from the pitcher into the white bowl", category: manner, expect: {kind: task, source: pitcher_water, target: bowl_white, pour: true}}
