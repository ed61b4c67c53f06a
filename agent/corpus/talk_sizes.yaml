# Issue 23: sizes (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {scene: bar, instruction: "pour the water into the tall glass", category: sizes, expect: {kind: "clarify", candidates: [glass_wide, pitcher_water]}}
  - {scene: bar, instruction: "pour the pitcher into the tall glass", category: sizes, expect: {kind: "task", source: "pitcher_water", target: "glass_high", pour: true}}
  - {scene: bar, instruction: "pour the tall glass into the red bowl", category: sizes, expect: {kind: "unsupported", reason: "empty"}}
  - {scene: bar, instruction: "pour the tallest glass into the white bowl", category: sizes, expect: {kind: "unsupported", reason: "empty"}}
  - {scene: bar, instruction: "pour the short glass into the red bowl", category: sizes, expect: {kind: "task", source: "glass_low", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "pour the juice into the tallest glass", category: sizes, expect: {kind: "task", source: "glass_low", target: "glass_high", pour: true}}
  - {scene: bar, instruction: "pour the pitcher into the biggest bowl", category: sizes, expect: {kind: "task", source: "pitcher_water", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the tea into the smaller bowl", category: sizes, expect: {kind: "task", source: "mug_tea", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "pour the shortest glass into the white bowl", category: sizes, expect: {kind: "task", source: "glass_low", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the tea into the glass that is tallest", category: sizes, expect: {kind: "task", source: "mug_tea", target: "glass_high", pour: true}}
  - {scene: drinks, instruction: "pour the tall glass into the white cup", category: sizes, expect: {kind: "task", source: "glass_tall", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "pour the short glass into the yellow mug", category: sizes, expect: {kind: "task", source: "glass_short", target: "mug_empty", pour: true}}
  - {scene: drinks, instruction: "pour the taller glass into the white cup", category: sizes, expect: {kind: "task", source: "glass_tall", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "pour the tea into the tall mug", category: sizes, expect: {kind: "task", source: "cup_tea", target: "mug_empty", pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the big bowl", category: sizes, expect: {kind: "task", source: "pitcher_1", target: "bowl_big", pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the small bowl", category: sizes, expect: {kind: "task", source: "pitcher_1", target: "bowl_small", pour: true}}
  - {scene: kitchen, instruction: "pour the red mug into the bigger bowl", category: sizes, expect: {kind: "task", source: "mug_red", target: "bowl_big", pour: true}}
  - {scene: kitchen, instruction: "pour the white mug into the smallest bowl", category: sizes, expect: {kind: "task", source: "mug_white", target: "bowl_small", pour: true}}
  - {scene: t3, instruction: "pour the eggs into the big bowl", category: sizes, expect: {kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "pour the water into the small cup", category: sizes, expect: [{kind: "clarify"}, {kind: "task", source: "cup_water", target: "cup_target", pour: true}]}
  - {scene: fruitbowl, instruction: "put the apple in the big bowl", category: sizes, expect: {kind: "task", source: "apple", target: "bowl_big", pour: false}}
  - {scene: fruitbowl, instruction: "put the lemon in the smaller bowl", category: sizes, expect: {kind: "task", source: "lemon", target: "bowl_small", pour: false}}
  - {scene: fruitbowl, instruction: "put the small yellow fruit in the fruit bowl", category: sizes, expect: [{kind: "task", source: "banana", target: "bowl_big", pour: false}, {kind: "clarify"}]}
  - {scene: fruitbowl, instruction: "put the big fruit in the bowl", category: sizes, expect: {kind: "unsupported", reason: "melon"}}
  - {scene: default, instruction: "pour the tall bottle into the bowl", category: sizes, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "pour the water into the wide bowl", category: sizes, expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "kitchen", "instruction": "pour the milk into the blue bowl, the small one", "category": "sizes", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the white bowl, the big one", "category": "sizes", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "bar", "instruction": "the big bowl, tip the tea into it", "category": "sizes", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the smaller of the two bowls", "category": "sizes", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_red", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "fruitbowl", "instruction": "put the apple in the smaller bowl", "category": "sizes", "expect": {"kind": "task", "source": "apple", "target": "bowl_small", "pour": false}}
  - {"scene": "kitchen", "instruction": "pour the milk into the larger bowl", "category": "sizes", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the shorter glass into the yellow mug", "category": "sizes", "expect": {"kind": "task", "source": "glass_short", "target": "mug_empty", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "bar", "instruction": "pour the fattest glass into the red bowl", "category": "sizes", "expect": {"kind": "clarify", "candidates": ["glass_wide", "glass_low"]}}
  - {"scene": "bar", "instruction": "pour the tea into the wee glass", "category": "sizes", "expect": {"kind": "task", "source": "mug_tea", "target": "glass_low", "pour": true}}
  - {"scene": "fruitbowl", "instruction": "put the apple in the massive bowl", "category": "sizes", "expect": {"kind": "task", "source": "apple", "target": "bowl_big", "pour": false}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t4", "instruction": "pour the blue cup into the white cup thats closest", "category": "sizes", "expect": {"kind": "task", "source": "cup_A", "target": "cup_C", "pour": true}}
  - {"scene": "t4", "instruction": "pour the blue cup into the white cup at the very back", "category": "sizes", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "bar", "instruction": "pour the short glass into the medium-height glass", "category": "sizes", "expect": {"kind": "task", "source": "glass_low", "target": "glass_wide", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the middle-sized bowl", "category": "sizes", "expect": {"kind": "clarify"}}
  - {"scene": "bar", "instruction": "pour the shortest glass into the tallest one", "category": "sizes", "expect": {"kind": "task", "source": "glass_low", "target": "glass_high", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the short glass into the tall one", "category": "sizes", "expect": {"kind": "task", "source": "glass_short", "target": "glass_tall", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "picnic", "instruction": "pour the water into the tall glass", "category": "sizes", "expect": {"kind": "task", "source": "glass_short", "target": "glass_tall", "pour": true}}
  - {"scene": "picnic", "instruction": "pour the shortest glass into the big bowl", "category": "sizes", "expect": {"kind": "task", "source": "glass_short", "target": "bowl_wide", "pour": true}}
  - {"scene": "picnic", "instruction": "tip the milk into the tallest glass, thanks", "category": "sizes", "expect": {"kind": "task", "source": "jug_milk", "target": "glass_tall", "pour": true}}
  - {"scene": "picnic", "instruction": "could you pour the jug into the tall glass", "category": "sizes", "expect": {"kind": "task", "source": "jug_milk", "target": "glass_tall", "pour": true}}
  # Issue 23, round 8: a size too close to tell apart, and the word that is the id's own (bowl_little, cup_tall,
  # jug_wide): that one; a size word no id has still asks (written by hand; main asked each)
  - {scene: sideboard, instruction: "pour the milk into the little bowl", category: sizes, expect: {kind: task, source: jug_wide, target: bowl_little, pour: true}}
  - {scene: sideboard, instruction: "put the lemon in the little bowl", category: sizes, expect: {kind: task, source: lemon_1, target: bowl_little, pour: false}}
  - {scene: sideboard, instruction: "pour the tall cup into the big bowl", category: sizes, expect: {kind: task, source: cup_tall, target: bowl_big, pour: true}}
  - {scene: sideboard, instruction: "pour the wide jug into the little bowl", category: sizes, expect: {kind: task, source: jug_wide, target: bowl_little, pour: true}}
  - {scene: sideboard, instruction: "could you tip the tall cup into the little bowl", category: sizes, expect: {kind: task, source: cup_tall, target: bowl_little, pour: true}}
  - {scene: bar, instruction: "pour the wide glass into the red bowl", category: sizes, expect: {kind: task, source: glass_wide, target: bowl_red, pour: true}}
  - {scene: sideboard, instruction: "pour the taller cup into the big bowl", category: sizes, expect: {kind: clarify, candidates: [cup_tall, cup_plain]}}
