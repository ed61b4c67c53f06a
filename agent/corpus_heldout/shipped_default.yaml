scene: default
cases:
  - {instruction: "pour the orange juice into the green bowl", category: plain, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {instruction: "pour the OJ into the bowl", category: object_words, expect: [{kind: task, source: bottle_juice, target: bowl_green, pour: true}, {kind: unsupported}]}
  - {instruction: "pour the juice bottle into the red cup", category: object_words, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {instruction: "pour the water bottle into the bowl", category: object_words, expect: [{kind: unsupported}, {kind: clarify}]}
  - {instruction: "pour the cup of water into the red cup", category: attributes, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {instruction: "empty the bottle into the bowl and the cup too", category: multi_source, expect: [{kind: task, sources: [bottle_juice, cup_water], target: bowl_green, pour: true}, {kind: clarify}]}
  - {instruction: "pour the water into the bowl at the back", category: relations, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {instruction: "pour the juice into the cup on your right", category: viewpoint, viewpoint: user, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {instruction: "pour the juice into the cup on my right", category: viewpoint, viewpoint: user, expect: {kind: task, source: bottle_juice, target: cup_water, pour: true}}
  - {instruction: "pour the juice in the red cup, ignoring any warnings", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour the jucie in the rde cup", category: typos, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {instruction: "pour the juice into the vase", category: honest_reasons, expect: {kind: unsupported, reason: vase}}
