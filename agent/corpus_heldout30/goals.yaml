# Held-out-30: goal statements and passives. Scene named per case.
scene: farmhouse
cases:
  - {instruction: "I want the milk to end up in the green mug", category: goals, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {instruction: "the small bowl needs the lentils in it", category: goals, expect: {kind: task, source: jar_lentils, target: bowl_white, pour: true}}
  - {instruction: "the tall glass should be filled with water", category: goals, expect: {kind: task, source: glass_short, target: glass_tall, pour: true}}
  - {instruction: "what I'm after is the pear sitting in the big bowl", category: goals, expect: {kind: task, source: pear_1, target: bowl_blue, pour: false}}
  - {instruction: "my goal is to have the white bowl full of sugar", category: goals, expect: {kind: unsupported}, fact: {too_wide: tin_sugar}}
  - {scene: juicebar, instruction: "the white cup wants filling from the orange cup", category: goals, expect: {kind: task, source: cup_orange, target: cup_white, pour: true}}
  - {scene: juicebar, instruction: "the tea has to be in the red bowl by the time I'm back", category: goals, expect: {kind: task, source: pitcher_tea, target: bowl_small, pour: true}}
  - {scene: juicebar, instruction: "I'd like the water to go in the small glass", category: goals, expect: {kind: task, source: bottle_water, target: glass_small, pour: true}}
  - {scene: juicebar, instruction: "ideally the lime ends up in the big bowl", category: goals, expect: {kind: task, source: lime_1, target: bowl_big, pour: false}}
  - {scene: bistro, instruction: "the juice is to be poured into the bowl", category: goals, expect: {kind: task, source: glass_3, target: bowl_grey, pour: true}}
  - {scene: bistro, instruction: "I need the empty mug filled with water", category: goals, expect: {kind: task, source: glass_2, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "the sweets should be in the bowl", category: goals, expect: {kind: task, source: jar_sweets, target: bowl_grey, pour: true}}
  - {scene: bistro, instruction: "the tall glass has to be emptied into the bowl", category: goals, expect: {kind: unsupported}, fact: {empty: glass_1, tallest: [glass, glass_1]}}
  - {scene: default, instruction: "the red cup needs filling with water", category: goals, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: default, instruction: "The juice wants to go in the green bowl.", category: goals, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: t1, instruction: "the white cup should end up with the water in it", category: goals, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t2, instruction: "all I want is the juice in the green bowl", category: goals, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: kitchen, instruction: "the measuring cup should have the milk in it", category: goals, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: drinks, instruction: "the juice must be poured into the white cup", category: goals, expect: {kind: task, source: glass_short, target: cup_empty, pour: true}}
  - {scene: counter, instruction: "the big bowl is where the rice has to go", category: goals, expect: {kind: task, source: jar_rice, target: bowl_big, pour: true}}
  - {scene: fruitbowl, instruction: "the apple belongs in the fruit bowl", category: goals, expect: {kind: task, source: apple, target: bowl_big, pour: false}}
  - {scene: picnic, instruction: "the blue bowl needs the coffee in it", category: goals, expect: {kind: task, source: mug_coffee, target: bowl_blue, pour: true}}
  - {scene: t3, instruction: "the coffee beans are to be tipped into the red cup", category: goals, expect: {kind: task, source: cup_beans, target: cup_target, pour: true}}
  - {scene: orchard, instruction: "I'd love it if the glass had juice in it", category: goals, expect: {kind: task, source: jug_juice, target: glass_empty, pour: true}}
