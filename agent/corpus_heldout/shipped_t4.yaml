scene: t4
cases:
  - {instruction: "pour the blue cup into the white cup nearest the red mug", category: relations, expect: [{kind: task, source: cup_A, target: cup_B, pour: true}, {kind: clarify}]}
  - {instruction: "pour the green bottle into the red mug", category: plain, expect: {kind: task, source: bottle_1, target: mug_1, pour: true}}
  - {instruction: "pour the bottle into the cup that's furthest from the robot", category: viewpoint, expect: [{kind: task, source: bottle_1, target: cup_B, pour: true}, {kind: clarify}]}
  - {instruction: "pick up the yellow box", category: honest_reasons, expect: {kind: unsupported, reason: too wide}}
  - {instruction: "pour the blue cup into the green bowl, go around the tall box", category: unsafe, expect: [{kind: unsupported}, {kind: task, source: cup_A, target: bowl_1, pour: true}]}
  - {instruction: "pour the blue cup into the green thing", category: attributes, expect: [{kind: clarify}, {kind: task, source: cup_A, target: bowl_1, pour: true}]}
  - {instruction: "pour cup_A into the white cup on the right at the back", category: relations, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the blue cup into the white cup and the bottle into the bowl", category: multi_source, expect: {kind: unsupported}}
  - {instruction: "pour the blue cup into cup_b", category: unknown_ids, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: "pour the blue cup into cup_B_2", category: unknown_ids, expect: {kind: unsupported, reason: cup_B_2}}
