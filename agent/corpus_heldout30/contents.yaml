# Held-out-30: comparing contents (nearly full/empty, the one with the most). Scene named per case.
scene: farmhouse
cases:
  - {instruction: "pour the glass that's nearly full into the green mug", category: contents, expect: {kind: task, source: glass_short, target: mug_green, pour: true}}
  - {instruction: "tip the nearly empty jar into the small bowl", category: contents, expect: {kind: task, source: jar_lentils, target: bowl_white, pour: true}}
  - {instruction: "pour the mug with something in it into the big bowl", category: contents, expect: {kind: task, source: mug_blue, target: bowl_blue, pour: true}}
  - {instruction: "pour the full glass into the empty glass", category: contents, expect: {kind: task, source: glass_short, target: glass_tall, pour: true}}
  - {instruction: "pour the empty mug into the bowl", category: contents, expect: {kind: unsupported}, fact: {empty: mug_green}}
  - {scene: juicebar, instruction: "pour the cup with the most juice into the white cup", category: contents, expect: {kind: task, source: cup_orange, target: cup_white, pour: true}, fact: {fullest: [juice, cup_orange]}}
  - {scene: juicebar, instruction: "pour the juice cup that's nearly empty into the small glass", category: contents, expect: {kind: task, source: cup_yellow, target: glass_small, pour: true}, fact: {emptiest: [juice, cup_yellow]}}
  - {scene: juicebar, instruction: "pour the fuller of the two juices into the big bowl", category: contents, expect: {kind: task, source: cup_orange, target: bowl_big, pour: true}, fact: {fullest: [juice, cup_orange]}}
  - {scene: juicebar, instruction: "pour the empty cup into the red bowl", category: contents, expect: {kind: unsupported}, fact: {empty: cup_white}}
  - {scene: juicebar, instruction: "fill the empty glass with water", category: contents, expect: {kind: task, source: bottle_water, target: glass_small, pour: true}, fact: {empty: glass_small}}
  - {scene: bistro, instruction: "pour the mug with the most coffee into the bowl", category: contents, expect: {kind: task, source: mug_1, target: bowl_grey, pour: true}, fact: {fullest: [coffee, mug_1]}}
  - {scene: bistro, instruction: "pour the less full coffee into the empty mug", category: contents, expect: {kind: task, source: mug_2, target: mug_3, pour: true}, fact: {emptiest: [coffee, mug_2]}}
  - {scene: bistro, instruction: "pour the fullest glass into the empty mug", category: contents, expect: {kind: task, source: glass_2, target: mug_3, pour: true}, fact: {fullest: [glass, glass_2]}}
  - {scene: bistro, instruction: "fill the empty glass from the glass of juice", category: contents, expect: {kind: task, source: glass_3, target: glass_1, pour: true}}
  - {scene: kitchen, instruction: "pour the fuller mug of coffee into the measuring cup", category: contents, expect: {kind: task, source: mug_red, target: cup_measure, pour: true}, fact: {fullest: [coffee, mug_red]}}
  - {scene: kitchen, instruction: "pour the emptier coffee into the small bowl", category: contents, expect: {kind: task, source: mug_white, target: bowl_small, pour: true}, fact: {emptiest: [coffee, mug_white]}}
  - {scene: t2, instruction: "pour the cup with the most in it into the bowl", category: contents, expect: {kind: clarify, candidates: [cup_A, cup_C]}, note: "cup_A and cup_C are both half full"}
  - {scene: drinks, instruction: "pour the fuller of the two waters into the yellow mug", category: contents, expect: {kind: task, source: jug_water, target: mug_empty, pour: true}, fact: {fullest: [water, jug_water]}}
  - {scene: drinks, instruction: "pour the half full teacup into the white cup", category: contents, expect: {kind: task, source: cup_tea, target: cup_empty, pour: true}}
  - {scene: picnic, instruction: "pour the glass with the most in it into the paper cup", category: contents, expect: {kind: task, source: glass_short, target: cup_paper, pour: true}, fact: {fullest: [glass, glass_short]}}
  - {scene: counter, instruction: "pour whichever one has the most in it into the big bowl", category: contents, expect: [{kind: task, source: carafe_1, target: bowl_big, pour: true}, {kind: clarify}], note: "carafe 0.7 beats teapot and jar 0.6; 'one' has no class"}
  - {scene: bar, instruction: "pour the fullest glass into the red bowl", category: contents, expect: {kind: task, source: glass_wide, target: bowl_red, pour: true}, fact: {fullest: [glass, glass_wide]}}
  - {scene: bar, instruction: "pour the glass that's only about a quarter full into the empty mug", category: contents, expect: {kind: task, source: glass_low, target: mug_empty, pour: true}}
  - {scene: row4, instruction: "pour the fuller cup into the bowl", category: contents, expect: {kind: task, source: cup_a, target: bowl_1, pour: true}, fact: {fullest: [cup, cup_a]}}
