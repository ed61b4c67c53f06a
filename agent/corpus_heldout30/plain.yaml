# Held-out-30: plain requests (and plain refusals: absent, too wide, not movable). Scene named per case.
scene: farmhouse
cases:
  - {instruction: "pour the milk into the green mug", category: plain, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {instruction: "put the pear in the white bowl", category: plain, expect: {kind: task, source: pear_1, target: bowl_white, pour: false}}
  - {instruction: "pour jug_milk into bowl_white", category: plain, expect: {kind: task, source: jug_milk, target: bowl_white, pour: true}}
  - {instruction: "pour the lentils into the big bowl", category: plain, expect: {kind: task, source: jar_lentils, target: bowl_blue, pour: true}}
  - {instruction: "pour the honey into the big bowl", category: plain, expect: {kind: unsupported}, fact: {absent: honey}}
  - {scene: juicebar, instruction: "pour the tea into the white cup", category: plain, expect: {kind: task, source: pitcher_tea, target: cup_white, pour: true}}
  - {scene: juicebar, instruction: "put the apple in the big bowl", category: plain, expect: {kind: task, source: apple_1, target: bowl_big, pour: false}}
  - {scene: juicebar, instruction: "pour the pint glass into the small bowl", category: plain, expect: {kind: unsupported}, fact: {too_wide: glass_pint}}
  - {scene: juicebar, instruction: "pour the juice into the big bowl", category: plain, expect: {kind: clarify, candidates: [cup_orange, cup_yellow]}}
  - {scene: bistro, instruction: "pour the water into the empty mug", category: plain, expect: {kind: task, source: glass_2, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "put the plum into the empty glass", category: plain, expect: {kind: task, source: plum_1, target: glass_1, pour: false}}
  - {scene: bistro, instruction: "pour the wine into the bowl", category: plain, expect: {kind: unsupported}, fact: {absent: wine}}
  - {scene: bistro, instruction: "pour glass_2 into mug_3", category: plain, expect: {kind: task, source: glass_2, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "pour the bowl into the empty mug", category: plain, expect: {kind: unsupported}, fact: {not_movable: [bowl_grey], empty: bowl_grey}}
  - {scene: default, instruction: "pour the water into the cup on the right", category: plain, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: t3, instruction: "pour the water into the red cup", category: plain, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {scene: t4, instruction: "put the yellow box in the green bowl", category: plain, expect: {kind: unsupported}, fact: {too_wide: box_1}}
  - {scene: drinks, instruction: "pour the milk into the yellow mug", category: plain, expect: {kind: task, source: bottle_milk, target: mug_empty, pour: true}}
  - {scene: fruitbowl, instruction: "put the melon in the fruit bowl", category: plain, expect: {kind: unsupported}, fact: {too_wide: melon}}
  - {scene: counter, instruction: "pour the carafe into the cereal bowl", category: plain, expect: {kind: task, source: carafe_1, target: bowl_cereal, pour: true}}
  - {scene: orchard, instruction: "put the pear in the small bowl", category: plain, expect: {kind: task, source: pear_1, target: bowl_small, pour: false}}
