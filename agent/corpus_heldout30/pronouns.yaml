# Held-out-30: pronouns. Without an antecedent it must ASK, never bind the one graspable object silently; with one
# in the same instruction it binds. Scene named per case.
scene: farmhouse
cases:
  - {instruction: "tip that one into the big bowl", category: pronouns, expect: {kind: clarify}}
  - {instruction: "pour it into the green mug", category: pronouns, expect: {kind: clarify}}
  - {instruction: "put this in there", category: pronouns, expect: {kind: clarify}}
  - {instruction: "grab the milk jug and pour it into the green mug", category: pronouns, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {scene: juicebar, instruction: "can you pour that into the white cup", category: pronouns, expect: {kind: clarify}}
  - {scene: juicebar, instruction: "pour them into the big bowl", category: pronouns, expect: {kind: clarify}}
  - {scene: juicebar, instruction: "empty it out into the red bowl please", category: pronouns, expect: {kind: clarify}}
  - {scene: juicebar, instruction: "see the tea? pour it into the red bowl", category: pronouns, expect: {kind: task, source: pitcher_tea, target: bowl_small, pour: true}}
  - {scene: bistro, instruction: "pour that into the bowl", category: pronouns, expect: {kind: clarify}}
  - {scene: bistro, instruction: "same again, into the empty mug", category: pronouns, expect: {kind: clarify}}
  - {scene: bistro, instruction: "take the juice and pour it into the bowl", category: pronouns, expect: {kind: task, source: glass_3, target: bowl_grey, pour: true}}
  - {scene: default, instruction: "pour it in the red cup", category: pronouns, expect: {kind: clarify}}
  - {scene: t1, instruction: "pour it into the white cup", category: pronouns, expect: {kind: clarify}, note: "only cup_A could be meant, but nothing named it"}
  - {scene: fruit, instruction: "put it in the bowl", category: pronouns, expect: {kind: clarify}}
  - {scene: orchard, instruction: "pour that into the glass", category: pronouns, expect: {kind: clarify}, note: "only the juice jug holds anything"}
  - {scene: kitchen, instruction: "pour this one into the small bowl", category: pronouns, expect: {kind: clarify}}
  - {scene: drinks, instruction: "tip those into the white cup", category: pronouns, expect: {kind: clarify}}
  - {scene: t2, instruction: "pour it all into the bowl", category: pronouns, expect: [{kind: clarify}, {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}], note: "'it all' may mean everything"}
  - {scene: counter, instruction: "pour it into the big bowl, the stuff from before", category: pronouns, expect: {kind: clarify}}
  - {scene: picnic, instruction: "do that one into the wide bowl", category: pronouns, expect: {kind: clarify}}
  - {scene: t4, instruction: "pour it into the white cup", category: pronouns, expect: {kind: clarify}}
  - {scene: bar, instruction: "pour it into the red bowl, then do the same with the tea", category: pronouns, expect: {kind: clarify}}
  - {scene: fruitbowl, instruction: "put that in the big bowl", category: pronouns, expect: {kind: clarify}}
  - {scene: fruit, instruction: "pick up the orange and drop it gently in the bowl", category: pronouns, expect: {kind: task, source: orange, target: bowl, pour: false}}
