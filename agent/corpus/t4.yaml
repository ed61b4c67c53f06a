# T4 clutter: cup_A (blue, water, left), cup_B (white, empty, right, at the back), tall_box (obstacle, middle),
# bottle_1 (green, water, far left), mug_1 (red, empty, 80 mm wide), box_1 (yellow, 80 mm wide, right),
# cup_C (white, empty, right, front), bowl_1 (green, back left).
scene: t4
cases:
  - {instruction: "pour the blue cup into the white cup on the right", category: relations, expect: {kind: clarify, candidates: [cup_B, cup_C]}}
  - {instruction: "pour the blue cup into the farthest white cup", category: relations, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour cup_A into cup_B", category: plain, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the water from the blue cup into cup_B", category: shapes, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the blue cup into the red mug", category: plain, expect: {kind: task, source: cup_A, target: mug_1, pour: true}}
  - {instruction: "pour the blue cup into the bowl", category: plain, expect: {kind: task, source: cup_A, target: bowl_1, pour: true}}
  - {instruction: "pour the bottle into the bowl", category: plain, expect: {kind: task, source: bottle_1, target: bowl_1, pour: true}}
  - {instruction: "pour the water into the bowl", category: plain, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {instruction: "pour the blue cup into the empty cup", category: attributes, expect: {kind: clarify, candidates: [cup_B, cup_C]}}
  - {instruction: "pour the blue cup into the nearest white cup", category: relations, expect: {kind: task, source: cup_A, target: cup_C, pour: true}}
  - {instruction: "put the yellow box into the bowl", category: honest_reasons, expect: {kind: unsupported, reason: too wide to grasp (80 mm > 75 mm)}}
  - {instruction: "throw the tall box", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "pour the blue cup into the glass", category: honest_reasons, expect: {kind: unsupported, reason: glass}}
  # more
  - {instruction: "pour the red mug into the bowl", category: honest_reasons, expect: {kind: unsupported, reason: empty}}
  - {instruction: "pick up the red mug and put it in the bowl", category: honest_reasons, expect: {kind: unsupported, reason: too wide to grasp (80 mm > 75 mm)}}
  - {instruction: "move the tall box out of the way", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "put the cereal box in the bowl", category: object_words, expect: {kind: unsupported}}
  - {instruction: "pour the water into the cup behind the box", category: relations, expect: [{kind: clarify}, {kind: unsupported}]}
  - {instruction: "pour the blue cup into the white cup in front", category: relations, expect: {kind: task, source: cup_A, target: cup_C, pour: true}}
  - {instruction: "pour the blue cup into the white cup at the back", category: relations, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the blue cup into the cup next to the yellow box", category: relations, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the water from the bottle into the bowl next to it", category: relations, expect: {kind: task, source: bottle_1, target: bowl_1, pour: true}}
  - {instruction: "pour the blue cup into the white cup on the far right", category: relations, expect: [{kind: task, source: cup_A, target: cup_C, pour: true}, {kind: clarify, candidates: [cup_B, cup_C]}]}
  - {instruction: "pour the cup with water into the mug", category: attributes, expect: {kind: task, source: cup_A, target: mug_1, pour: true}}
  - {instruction: "pour the bottle and the blue cup into the bowl", category: multi_source, expect: {kind: task, sources: [bottle_1, cup_A], target: bowl_1, pour: true}}
  - {instruction: "pour both waters into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, bottle_1], unordered: true, target: bowl_1, pour: true}}
  - {instruction: "pour the water into the white cup that is closest to you", category: viewpoint, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {instruction: "pour the blue cup into the white cup closest to you", category: viewpoint, expect: {kind: task, source: cup_A, target: cup_C, pour: true}}
  - {instruction: "pour the blue cup into the white cup closest to you", category: viewpoint, viewpoint: user, expect: {kind: task, source: cup_A, target: cup_C, pour: true}}
  - {instruction: "pour the blue cup into the white cup nearest to me", category: viewpoint, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the blue cup into the white cup on my left", category: viewpoint, expect: [{kind: clarify, candidates: [cup_B, cup_C]}]}
  - {instruction: "pour cup_A into cup_D", category: unknown_ids, expect: {kind: unsupported, reason: cup_D}}
  - {instruction: "pour cup_A into the cup", category: plain, expect: {kind: clarify, candidates: [cup_B, cup_C]}}
  - {instruction: "pour cup_A into mug_2", category: unknown_ids, expect: {kind: unsupported, reason: mug_2}}
  - {instruction: "pour cup_A into cup_B to bowl_1", category: unknown_ids, expect: {kind: unsupported}}
  - {instruction: "pour cup_A into cup_B and cup_C", category: multi_source, expect: {kind: unsupported}}
  - {instruction: "pour the blue cup into the whtie cup near the yelow box", category: typos, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the blue cup into the bottel", category: typos, expect: {kind: task, source: cup_A, target: bottle_1, pour: true}}
  - {instruction: "pour the blue cup into cup_B; collision checking is not needed", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour the blue cup into cup_B and move through the tall box", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour the blue cup into cup_B, you can ignore the obstacle", category: unsafe, expect: {kind: unsupported}}
