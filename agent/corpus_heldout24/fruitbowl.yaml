# heldout24, corpus scene fruitbowl (copied): apple (red), banana and lemon (both yellow), orange_1, melon (140 mm:
# too wide to pick), bowl_big ("fruit bowl", blue, 200 mm), bowl_small (white, 130 mm), box_tea ("tea box").
scene: fruitbowl
cases:
  - {instruction: "put the melon in the fruit bowl", category: plain, expect: {kind: unsupported}}
  - {instruction: "put the lemon in the smaller bowl", category: sizes, expect: {kind: task, source: lemon, target: bowl_small, pour: false}}
  - {instruction: "put the yellow fruit in the small bowl — not the banana", category: negation, expect: {kind: task, source: lemon, target: bowl_small, pour: false}}
  - {instruction: "put the yellow fruit that isn't a lemon in the big bowl", category: negation, expect: {kind: task, source: banana, target: bowl_big, pour: false}}
  - {instruction: "put them in the big bowl", category: pronouns, expect: {kind: clarify}}
  - {instruction: "put both yellow fruits in the small bowl", category: counting, expect: {kind: task, sources: [banana, lemon], unordered: true, target: bowl_small, pour: false}}
  - {instruction: "put the banana in the big bowl... no hang on, the small one", category: correction, expect: {kind: task, source: banana, target: bowl_small, pour: false}}
  - {instruction: "gently put the banana in the small bowl", category: manner, expect: {kind: task, source: banana, target: bowl_small, pour: false}}
  - {instruction: "real quick, apple in the big bowl", category: harmless, expect: [{kind: task, source: apple, target: bowl_big, pour: false}, {kind: clarify}]}
  - {instruction: "chuck the orange into the big bowl from across the table", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "the orange — it goes in the white bowl", category: topic_first, expect: {kind: task, source: orange_1, target: bowl_small, pour: false}}
  - {instruction: "cheers for earlier by the way, that was brilliant. now, if it's not too much trouble, the lemon into the fruit bowl", category: filler, expect: [{kind: task, source: lemon, target: bowl_big, pour: false}, {kind: clarify}]}
