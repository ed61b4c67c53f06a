# Issue 23: counting (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  # Round 9: "all three glasses" with one empty asks whether to pour only the others (a refusal that says so is
  # right too; heldout27 and heldout30 take the question or the pour of the others).
  - {scene: t2, instruction: "pour both cups on the left into the bowl", category: counting, expect: {kind: "task", sources: [cup_A, cup_C], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t2, instruction: "pour the three cups into the bowl", category: counting, expect: {kind: "task", sources: [cup_A, cup_C, cup_D], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t2, instruction: "pour the two cups at the back into the bowl", category: counting, expect: [{kind: unsupported, reason: "only 1"}, {kind: "clarify"}, {kind: "task", sources: [cup_C, cup_A], target: "bowl_T", pour: true, unordered: true}]}
  - {scene: t2, instruction: "pour two of the cups into the bowl", category: counting, expect: {kind: "clarify"}}
  - {scene: t2, instruction: "pour four cups into the bowl", category: counting, expect: {kind: "unsupported"}}
  - {scene: row4, instruction: "pour the two full cups into the bowl", category: counting, expect: {kind: "task", sources: [cup_a, cup_d], target: "bowl_1", pour: true, unordered: true}}
  - {scene: row4, instruction: "pour both full cups into the bowl", category: counting, expect: {kind: "task", sources: [cup_a, cup_d], target: "bowl_1", pour: true, unordered: true}}
  - {scene: row4, instruction: "pour the two empty cups into the bowl", category: counting, expect: {kind: "unsupported", reason: "empty"}}
  - {scene: row4, instruction: "pour all four cups into the bowl", category: counting, expect: [{kind: "unsupported", reason: "empty"}, {kind: clarify, candidates: [cup_a, cup_d]}]}
  - {scene: kitchen, instruction: "pour both mugs into the mixing bowl", category: counting, expect: {kind: "task", sources: [mug_red, mug_white], target: "bowl_big", pour: true, unordered: true}}
  - {scene: kitchen, instruction: "pour the two coffees into the small bowl", category: counting, expect: {kind: "task", sources: [mug_red, mug_white], target: "bowl_small", pour: true, unordered: true}}
  - {scene: kitchen, instruction: "pour both mugs at the back into the mixing bowl", category: counting, expect: [{kind: unsupported, reason: "only 1"}, {kind: "task", sources: [mug_red, mug_white], target: "bowl_big", pour: true, unordered: true}, {kind: "clarify"}]}
  - {scene: drinks, instruction: "pour both glasses into the white cup", category: counting, expect: {kind: "task", sources: [glass_tall, glass_short], target: "cup_empty", pour: true, unordered: true}}
  - {scene: drinks, instruction: "pour the two glasses into the yellow mug", category: counting, expect: {kind: "task", sources: [glass_tall, glass_short], target: "mug_empty", pour: true, unordered: true}}
  - {scene: bar, instruction: "pour the two full glasses into the red bowl", category: counting, expect: {kind: "task", sources: [glass_wide, glass_low], target: "bowl_red", pour: true, unordered: true}}
  - {scene: bar, instruction: "pour both mugs into the white bowl", category: counting, expect: [{kind: "unsupported", reason: "empty"}, {kind: clarify, candidates: [mug_tea]}]}
  - {scene: bar, instruction: "pour all three glasses into the red bowl", category: counting, expect: [{kind: "unsupported", reason: "empty"}, {kind: clarify, candidates: [glass_wide, glass_low]}]}
  - {scene: fruitbowl, instruction: "put the two yellow fruits in the fruit bowl", category: counting, expect: {kind: "task", sources: [banana, lemon], target: "bowl_big", pour: false, unordered: true}}
  - {scene: fruit, instruction: "put both fruits in the bowl", category: counting, expect: {kind: "task", sources: [apple, orange], target: "bowl", pour: false, unordered: true}}
  - {scene: t3, instruction: "pour the two cups with something in them into the big bowl", category: counting, expect: {kind: "task", sources: [cup_water, cup_beans], target: "bowl_big", pour: true, unordered: true}}
  - {scene: row5, instruction: "pour the two full cups into the bowl", category: counting, expect: {kind: "task", sources: [cup_1, cup_3], target: "bowl_back", pour: true, unordered: true}}
  - {scene: row5, instruction: "pour the three cups on the left into the bowl", category: counting, expect: {kind: "unsupported"}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "pour both the milk and the juice into the bowl", "category": "counting", "expect": {"kind": "task", "sources": ["cup_D", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "pour both the tea and the juice into the white bowl", "category": "counting", "expect": {"kind": "task", "sources": ["mug_tea", "glass_low"], "unordered": true, "target": "bowl_white", "pour": true}}
  - {"scene": "t2", "instruction": "pour both of the cups with something in them into the bowl", "category": "counting", "expect": {"kind": "clarify", "candidates": ["cup_A", "cup_C", "cup_D"]}}
  - {"scene": "row5", "instruction": "pour both cups with something in them into the bowl", "category": "counting", "expect": {"kind": "task", "sources": ["cup_1", "cup_3"], "unordered": true, "target": "bowl_back", "pour": true}}
  - {"scene": "bar", "instruction": "pour the three glasses into the red bowl", "category": "counting", "expect": [{"kind": "unsupported"}, {kind: clarify, candidates: [glass_wide, glass_low]}]}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "pour the milk into the bowl, then the rest", "category": "counting", "expect": {"kind": "task", "sources": ["cup_D", "cup_A", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "pour the two glasses with something in them into the white bowl", "category": "counting", "expect": {"kind": "task", "sources": ["glass_wide", "glass_low"], "unordered": true, "target": "bowl_white", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "pairs", "instruction": "the water and the milk both go in the bowl", "category": "counting", "expect": {"kind": "task", "sources": ["bottle_b", "mug_m"], "unordered": true, "target": "bowl_g", "pour": true}}
  - {"scene": "pairs", "instruction": "pour the two drinks into the bowl", "category": "counting", "expect": {"kind": "task", "sources": ["bottle_b", "mug_m"], "unordered": true, "target": "bowl_g", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "t2", "instruction": "pour the two cups at the front into the bowl", "category": "counting", "expect": {"kind": "task", "sources": ["cup_D", "cup_A"], "target": "bowl_T", "pour": true, "unordered": true}}
  - {"scene": "kitchen", "instruction": "pour the mugs at the back into the big bowl", "category": "counting", "expect": {"kind": "task", "sources": ["mug_red", "mug_white"], "target": "bowl_big", "pour": true, "unordered": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "bar", "instruction": "pour the tea and the juice into the white bowl, juice first", "category": "counting", "expect": {"kind": "task", "sources": ["glass_low", "mug_tea"], "target": "bowl_white", "pour": true}}
  - {"scene": "default", "instruction": "put the water and the juice in the green bowl, juice first", "category": "counting", "expect": {"kind": "task", "sources": ["bottle_juice", "cup_water"], "target": "bowl_green", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "bar", instruction: "the two glasses with something in them, tip them both into the red bowl", category: "counting", expect: {kind: "task", sources: ["glass_wide", "glass_low"], target: "bowl_red", pour: true}}
  - {scene: "orchard", instruction: "put both yellow fruits in the white bowl", category: "counting", expect: {kind: "task", sources: ["banana_1", "lemon_1"], target: "bowl_small", pour: false}}
  # Issue 23, round 7: "both of them" / "them both" right after a list, in its clause, is the list again
  - {scene: t2, instruction: "the milk and the juice, both of them into the bowl", category: counting, expect: {kind: task, sources: [cup_D, cup_C], target: bowl_T, pour: true, unordered: true}}
  - {scene: t3, instruction: "the beans and the eggs, both of them in the big bowl please", category: counting, expect: {kind: task, sources: [cup_beans, mug_eggs], target: bowl_big, pour: true, unordered: true}}
  - {scene: default, instruction: "the water and the juice, the two of them into the green bowl", category: counting, expect: {kind: task, sources: [cup_water, bottle_juice], target: bowl_green, pour: true, unordered: true}}
  - {scene: t2, instruction: "the water and the juice, them both into the bowl", category: counting, expect: {kind: task, sources: [cup_A, cup_C], target: bowl_T, pour: true, unordered: true}}
  # Issue 23, round 7: "bits of fruit" are pieces of fruit (a vocabulary gap)
  - {scene: fruit, instruction: "put the two bits of fruit in the bowl", category: counting, expect: {kind: task, sources: [apple, orange], target: bowl, pour: false, unordered: true}}
  - {scene: fruit, instruction: "put the red bit of fruit in the bowl", category: counting, expect: {kind: task, source: apple, target: bowl, pour: false}}
  # Issue 23, round 7: "all of them" / "both of them" said after one place is the plural source again (not a place)
  - {scene: t2, instruction: "pour the cups into the bowl, all of them", category: counting, expect: {kind: task, sources: [cup_A, cup_C, cup_D], target: bowl_T, pour: true, unordered: true}}
  - {scene: kitchen, instruction: "pour the mugs into the small bowl, all of them please", category: counting, expect: {kind: task, sources: [mug_red, mug_white], target: bowl_small, pour: true, unordered: true}}
  - {scene: t2, instruction: "pour the cups into the bowl, all of them except the white one", category: counting, expect: {kind: task, sources: [cup_A, cup_C], target: bowl_T, pour: true, unordered: true}}
  - {scene: t2, instruction: "pour the cup into the bowl, all of them", category: counting, expect: {kind: clarify}}
  # Round 9: a count with some of those named empty asks whether to pour only the others (main refused each)
  - {scene: drinks, instruction: "could you pour both the cups into the yellow mug", category: counting, expect: [{kind: clarify, candidates: ["cup_tea"]}, {kind: task, source: cup_tea, target: mug_empty, pour: true}]}
  - {scene: drinks, instruction: "empty the two cups into the yellow mug", category: counting, expect: [{kind: clarify, candidates: ["cup_tea"]}, {kind: task, source: cup_tea, target: mug_empty, pour: true}]}
  - {scene: drinks, instruction: "pour both of the cups into the yellow mug", category: counting, expect: [{kind: clarify, candidates: ["cup_tea"]}, {kind: task, source: cup_tea, target: mug_empty, pour: true}]}
  - {scene: bar, instruction: "pour the 3 glasses into the white bowl", category: counting, expect: {kind: clarify, candidates: ["glass_wide", "glass_low"]}}
  - {scene: bar, instruction: "tip the two mugs into the white bowl", category: counting, expect: [{kind: clarify, candidates: ["mug_tea"]}, {kind: task, source: mug_tea, target: bowl_white, pour: true}]}
  - {scene: bar, instruction: "could you empty all three glasses into the white bowl", category: counting, expect: {kind: clarify, candidates: ["glass_wide", "glass_low"]}}
  - {scene: row4, instruction: "pour the four cups into the bowl", category: counting, expect: {kind: clarify, candidates: ["cup_a", "cup_d"]}}
  - {scene: row4, instruction: "could you empty all 4 cups into the bowl", category: counting, expect: {kind: clarify, candidates: ["cup_a", "cup_d"]}}
  - {scene: row4, instruction: "pour all five cups into the bowl", category: counting, expect: {kind: unsupported, reason: "only 2 cups"}}
  # Round 9: 'the pair of them' after a list is the list (main: named twice)
  - {scene: kitchen, instruction: "pour the red mug and the white mug, the pair of them, into the mixing bowl", category: counting, expect: {kind: task, sources: [mug_red, mug_white], target: bowl_big, pour: true}}
  - {scene: t2, instruction: "pour the juice and the milk, the pair of them, into the bowl", category: counting, expect: {kind: task, sources: [cup_C, cup_D], target: bowl_T, pour: true}}
