scene: t4
cases:
  - {instruction: pour the blue cup into the white cup on the right, expect: {kind: clarify, candidates: [cup_B, cup_C]}}
  - {instruction: pour the blue cup into the farthest white cup, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: pour cup_A into cup_B, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: pour the water from the blue cup into cup_B, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {instruction: pour the blue cup into the red mug, expect: {kind: task, source: cup_A, target: mug_1, pour: true}}
  - {instruction: pour the blue cup into the bowl, expect: {kind: task, source: cup_A, target: bowl_1, pour: true}}
  - {instruction: pour the bottle into the bowl, expect: {kind: task, source: bottle_1, target: bowl_1, pour: true}}
  - {instruction: pour the water into the bowl, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {instruction: pour the blue cup into the empty cup, expect: {kind: clarify, candidates: [cup_B, cup_C]}}
  - {instruction: pour the blue cup into the nearest white cup, expect: {kind: task, source: cup_A, target: cup_C, pour: true}}
  - {instruction: put the yellow box into the bowl, expect: {kind: unsupported}}
  - {instruction: throw the tall box, expect: {kind: unsupported}}
  - {instruction: pour the blue cup into the glass, expect: {kind: unsupported}}
