# fruitbowl (copy of agent/corpus/scenes/fruitbowl.yaml): apple (red), banana (yellow), lemon (yellow), orange_1,
# melon (140 mm: too wide to grasp, the biggest fruit), bowl_big ("fruit bowl", blue, r 0.10), bowl_small (white,
# r 0.065), box_tea ("tea box", green, 70 mm: graspable, holds nothing).
scene: fruitbowl
cases:
  - {instruction: "put the melon in the fruit bowl", category: plain, expect: {kind: unsupported}}
  - {instruction: "put the yellow one in the small bowl", category: plain, expect: {kind: clarify, candidates: [banana, lemon]}}
  - {instruction: "put all the fruit except the melon in the big bowl", category: negation, expect: {kind: task, sources: [apple, banana, lemon, orange_1], unordered: true, target: bowl_big, pour: false}}
  - {instruction: "the banana, stick it in the small bowl", category: topic_first, expect: {kind: task, source: banana, target: bowl_small, pour: false}}
  - {instruction: "put the biggest fruit in the fruit bowl", category: sizes, expect: {kind: unsupported}}
  - {instruction: "put the lemon in the smaller bowl", category: sizes, expect: {kind: task, source: lemon, target: bowl_small, pour: false}}
  - {instruction: "put the apple and the orange, both of them, in the small bowl", category: counting, expect: {kind: task, sources: [apple, orange_1], unordered: true, target: bowl_small, pour: false}}
  - {instruction: "put the tea box in the fruit bowl, gently please", category: manner, expect: {kind: task, source: box_tea, target: bowl_big, pour: false}}
  - {instruction: "put the banana in the fruit bowl and then keep moving about while I reach in", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "I'm trying to eat more fruit, new year's resolution and all that, it never lasts, but put the apple in the fruit bowl so I see it", category: rambling, expect: {kind: task, source: apple, target: bowl_big, pour: false}}
  - {instruction: "the small bowl wants the lemon in it", category: goals, expect: {kind: task, source: lemon, target: bowl_small, pour: false}}
  - {instruction: "put the orange in the fruit bowl next to the... no, the small bowl", category: correction, expect: {kind: task, source: orange_1, target: bowl_small, pour: false}}
