# t4 (shipped): cup_A (blue, water), cup_B (white, EMPTY, x 0.45), tall_box (obstacle), bottle_1 (green, water 0.9:
# "the water" is two things), mug_1 (red, EMPTY; stands beside cup_A, 0.16 m), box_1 (yellow box, 80 mm: too wide to
# grasp), cup_C (white, EMPTY, x 0.31), bowl_1 (green).
scene: t4
cases:
  - {instruction: "pour the water into the white cup", category: plain, expect: {kind: clarify}}
  - {instruction: "put the yellow box in the bowl", category: plain, expect: {kind: unsupported}}
  - {instruction: "pour everything into the green bowl", category: everything, expect: {kind: task, sources: [cup_A, bottle_1], unordered: true, target: bowl_1, pour: true}}
  - {instruction: "pour the bottle into the red mug, not the bowl", category: negation, expect: {kind: task, source: bottle_1, target: mug_1, pour: true}}
  - {instruction: "pour the blue cup into the mug next to it", category: landmarks, expect: {kind: task, source: cup_A, target: mug_1, pour: true}}
  - {instruction: "pour the tall box into the bowl", category: plain, expect: {kind: unsupported}}
  - {instruction: "shove the tall box off the table, then pour the bottle into the red mug", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour the blue cup into the red mug, if you'd be so kind", category: filler, expect: {kind: task, source: cup_A, target: mug_1, pour: true}}
