# Held-out-30: topic first, then the request ("the rice - tip it into the blue bowl"). Scene named per case.
scene: farmhouse
cases:
  - {instruction: "the lentils - tip them into the white bowl", category: topic_first, expect: {kind: task, source: jar_lentils, target: bowl_white, pour: true}}
  - {instruction: "that milk jug, pour it into the green mug", category: topic_first, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {instruction: "The coffee: big bowl, please.", category: topic_first, expect: {kind: task, source: mug_blue, target: bowl_blue, pour: true}}
  - {instruction: "pear -> big bowl", category: topic_first, expect: {kind: task, source: pear_1, target: bowl_blue, pour: false}}
  - {instruction: "the sugar, could you tip it into the white bowl", category: topic_first, expect: {kind: unsupported}, fact: {too_wide: tin_sugar}}
  - {scene: juicebar, instruction: "the tea — pour it into the big bowl", category: topic_first, expect: {kind: task, source: pitcher_tea, target: bowl_big, pour: true}}
  - {scene: juicebar, instruction: "the orange cup, empty it into the white cup", category: topic_first, expect: {kind: task, source: cup_orange, target: cup_white, pour: true}}
  - {scene: juicebar, instruction: "water bottle... into the small glass, please", category: topic_first, expect: {kind: task, source: bottle_water, target: glass_small, pour: true}}
  - {scene: juicebar, instruction: "The lime? Stick it in the red bowl.", category: topic_first, expect: {kind: task, source: lime_1, target: bowl_small, pour: false}}
  - {scene: juicebar, instruction: "the juice, pour it in the white cup", category: topic_first, expect: {kind: clarify, candidates: [cup_orange, cup_yellow]}, note: "two cups hold juice"}
  - {scene: bistro, instruction: "the juice — into the empty mug with it", category: topic_first, expect: {kind: task, source: glass_3, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "the plum, pop it in the bowl", category: topic_first, expect: {kind: task, source: plum_1, target: bowl_grey, pour: false}}
  - {scene: bistro, instruction: "sweets jar: tip it into the bowl", category: topic_first, expect: {kind: task, source: jar_sweets, target: bowl_grey, pour: true}}
  - {scene: default, instruction: "the water, pour it into the red cup", category: topic_first, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: t2, instruction: "milk. bowl. please.", category: topic_first, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "the eggs, tip them into the big bowl", category: topic_first, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: kitchen, instruction: "the milk — pour it into the measuring cup", category: topic_first, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: counter, instruction: "the rice - tip it into the cereal bowl", category: topic_first, expect: {kind: task, source: jar_rice, target: bowl_cereal, pour: true}}
  - {scene: drinks, instruction: "that bottle of milk, pour it into the white cup", category: topic_first, expect: {kind: task, source: bottle_milk, target: cup_empty, pour: true}}
  - {scene: picnic, instruction: "the flask, pour it into the paper cup", category: topic_first, expect: {kind: task, source: flask_tea, target: cup_paper, pour: true}}
  - {scene: fruitbowl, instruction: "the melon, put it in the big bowl", category: topic_first, expect: {kind: unsupported}, fact: {too_wide: melon}}
  - {scene: bar, instruction: "the pitcher - pour it into the red bowl", category: topic_first, expect: {kind: task, source: pitcher_water, target: bowl_red, pour: true}}
  - {scene: kitchen, instruction: "red mug. tip it into the mixing bowl for me", category: topic_first, expect: {kind: task, source: mug_red, target: bowl_big, pour: true}}
