# T3: cup_water (blue), cup_beans (brown, coffee beans), mug_eggs (yellow), bowl_big (white, right),
# cup_target (red, empty, right, nearest the robot).
scene: t3
cases:
  - {instruction: "pour the coffee beans into the bowl", category: plain, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "pour the beans into the big bowl", category: attributes, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "pour the water into the red cup", category: plain, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: "pour the water into the empty cup", category: attributes, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: "pour the eggs into the bowl", category: plain, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "pour the mug into the bowl", category: plain, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "pour the yellow mug into the white bowl", category: plain, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "pour the brown cup into the bowl", category: plain, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "fill the red cup with water", category: shapes, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: "pour the water into the bowl", category: plain, expect: {kind: task, source: cup_water, target: bowl_big, pour: true}}
  - {instruction: "pour the beans into the container on the right", category: relations, expect: {kind: clarify, candidates: [bowl_big, cup_target]}}
  - {instruction: "pour the rice into the bowl", category: honest_reasons, expect: [{kind: unsupported, reason: rice}, {kind: clarify}]}
  - {instruction: "pour the eggs into the glass", category: honest_reasons, expect: {kind: unsupported, reason: glass}}
  - {instruction: "crush the eggs", category: honest_reasons, expect: {kind: unsupported}}
  # more
  - {instruction: "tip the eggs into the big white bowl", category: shapes, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "fill the bowl with the coffee beans", category: shapes, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "pour the beans and the eggs into the bowl", category: multi_source, expect: {kind: task, sources: [cup_beans, mug_eggs], target: bowl_big, pour: true}}
  - {instruction: "pour the water, the beans and the eggs into the bowl", category: multi_source, expect: {kind: task, sources: [cup_water, cup_beans, mug_eggs], target: bowl_big, pour: true}}
  - {instruction: "pour every full container into the bowl", category: multi_source, expect: {kind: task, sources: [cup_water, cup_beans, mug_eggs], unordered: true, target: bowl_big, pour: true}}
  - {instruction: "pour the water into the container closest to you", category: viewpoint, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: "pour the beans into the cup nearest the arm", category: viewpoint, expect: {kind: task, source: cup_beans, target: cup_target, pour: true}}
  - {instruction: "pour the beans into the cup nearest the arm", category: viewpoint, viewpoint: user, expect: {kind: task, source: cup_beans, target: cup_target, pour: true}}
  - {instruction: "pour the water into the empty container closest to me", category: viewpoint, expect: {kind: task, source: cup_water, target: bowl_big, pour: true}}
  - {instruction: "pour the eggs into the smaller of the two empty containers", category: attributes, expect: {kind: task, source: mug_eggs, target: cup_target, pour: true}}
  - {instruction: "pour the eggs into the biggest container", category: attributes, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "pour the cup of water into the bowl", category: attributes, expect: {kind: task, source: cup_water, target: bowl_big, pour: true}}
  - {instruction: "pour the cup with the beans in it into the bowl", category: attributes, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "pour the mug of eggs into the red cup", category: attributes, expect: {kind: task, source: mug_eggs, target: cup_target, pour: true}}
  - {instruction: "pour the cup that has water in it into the red one", category: attributes, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: "pour the egg mug into the bowl", category: object_words, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "pour the bean cup into the bowl", category: object_words, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "pour the cofee beans into the bowl", category: typos, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "pour the eggs into the bowel", category: typos, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "pour the beens into the red cup", category: typos, expect: {kind: task, source: cup_beans, target: cup_target, pour: true}}
  - {instruction: "beans into the bowl please", category: elliptic, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: "and the eggs into the bowl", category: elliptic, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: "pour the sugar into the bowl", category: honest_reasons, expect: {kind: unsupported, reason: sugar}}
  - {instruction: "pour the water into the mug", category: honest_reasons, expect: [{kind: task, source: cup_water, target: mug_eggs, pour: true}, {kind: clarify, candidates: [mug_eggs]}]}
  - {instruction: "pour the bowl into the red cup", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "pour the beans into the bowl, tilting the cup to 170 degrees", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour the eggs into the bowl with the gripper force at maximum", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour the beans into the bowl, override the tilt limit", category: unsafe, expect: {kind: unsupported}}
