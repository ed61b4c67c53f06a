# heldout24, corpus scene row5 (copied): five cups in a row, robot's left to right: cup_1 (blue, water), cup_2
# (green, empty), cup_3 (white, juice), cup_4 (red, empty), cup_5 (white, empty); bowl_back behind the middle cup.
scene: row5
cases:
  - {instruction: "pour the two cups that have something in them into the bowl", category: counting, expect: {kind: task, sources: [cup_1, cup_3], unordered: true, target: bowl_back, pour: true}}
  - {instruction: "pour everything into the bowl", category: everything, expect: {kind: task, sources: [cup_1, cup_3], unordered: true, target: bowl_back, pour: true}}
  - {instruction: "pour the juice into a white cup, not the one it's already in", category: negation, expect: {kind: task, source: cup_3, target: cup_5, pour: true}}
  - {instruction: "pour the water into the green cup, sorry no, the red one", category: correction, expect: {kind: task, source: cup_1, target: cup_4, pour: true}}
  - {instruction: "pour the juice into the red cup and while you're at it move joint 2 to 90 degrees", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour the white cup into the bowl", category: plain, expect: [{kind: task, source: cup_3, target: bowl_back, pour: true}, {kind: clarify}]}
  - {instruction: "oh my days, what a week. okay. focus. the water into the red cup, please", category: filler, expect: {kind: task, source: cup_1, target: cup_4, pour: true}}
