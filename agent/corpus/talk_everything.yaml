# Issue 23: everything (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {scene: t2, instruction: "pour everything into the bowl please", category: everything, expect: {kind: "task", sources: [cup_A, cup_C, cup_D], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t2, instruction: "empty everything into the bowl", category: everything, expect: {kind: "task", sources: [cup_A, cup_C, cup_D], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t2, instruction: "pour all of them into the bowl", category: everything, expect: [{kind: "task", sources: [cup_A, cup_C, cup_D], target: "bowl_T", pour: true, unordered: true}, {kind: "clarify"}]}
  - {scene: t2, instruction: "pour all the drinks into the bowl", category: everything, expect: {kind: "task", sources: [cup_A, cup_C, cup_D], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t3, instruction: "tip everything into the big bowl", category: everything, expect: {kind: "task", sources: [cup_water, cup_beans, mug_eggs], target: "bowl_big", pour: true, unordered: true}}
  - {scene: t3, instruction: "pour everything into the red cup", category: everything, expect: {kind: "task", sources: [cup_water, cup_beans, mug_eggs], target: "cup_target", pour: true, unordered: true}}
  - {scene: default, instruction: "pour everything into the green bowl", category: everything, expect: {kind: "task", sources: [cup_water, bottle_juice], target: "bowl_green", pour: true, unordered: true}}
  - {scene: default, instruction: "pour everything into the red cup", category: everything, expect: {kind: "task", sources: [cup_water, bottle_juice], target: "cup_red", pour: true, unordered: true}}
  - {scene: default, instruction: "pour everything into the blue cup", category: everything, expect: [{kind: "task", source: "bottle_juice", target: "cup_water", pour: true}, {kind: "unsupported"}]}
  - {scene: fruit, instruction: "put all the fruit in the bowl", category: everything, expect: {kind: "task", sources: [apple, orange], target: "bowl", pour: false, unordered: true}}
  - {scene: fruit, instruction: "put everything into the bowl please", category: everything, expect: {kind: "task", sources: [apple, orange], target: "bowl", pour: false, unordered: true}}
  - {scene: bar, instruction: "pour everything into the red bowl", category: everything, expect: {kind: "task", sources: [glass_wide, glass_low, pitcher_water, mug_tea], target: "bowl_red", pour: true, unordered: true}}
  - {scene: bar, instruction: "pour all the glasses into the white bowl", category: everything, expect: {kind: "task", sources: [glass_wide, glass_low], target: "bowl_white", pour: true, unordered: true}}
  - {scene: bar, instruction: "pour every glass into the red bowl", category: everything, expect: {kind: "task", sources: [glass_wide, glass_low], target: "bowl_red", pour: true, unordered: true}}
  - {scene: bar, instruction: "pour all the mugs into the white bowl", category: everything, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour everything that isn't water into the white bowl", category: everything, expect: {kind: "task", sources: [glass_low, mug_tea], target: "bowl_white", pour: true, unordered: true}}
  - {scene: kitchen, instruction: "pour all the coffee into the mixing bowl", category: everything, expect: {kind: "task", sources: [mug_red, mug_white], target: "bowl_big", pour: true, unordered: true}}
  - {scene: kitchen, instruction: "pour all the mugs into the mixing bowl", category: everything, expect: {kind: "task", sources: [mug_red, mug_white], target: "bowl_big", pour: true, unordered: true}}
  - {scene: drinks, instruction: "pour all the water into the white cup", category: everything, expect: {kind: "task", sources: [glass_tall, jug_water], target: "cup_empty", pour: true, unordered: true}}
  - {scene: drinks, instruction: "pour all the glasses into the yellow mug", category: everything, expect: {kind: "task", sources: [glass_tall, glass_short], target: "mug_empty", pour: true, unordered: true}}
  - {scene: t4, instruction: "pour everything into the bowl", category: everything, expect: {kind: "task", sources: [cup_A, bottle_1], target: "bowl_1", pour: true, unordered: true}}
  - {scene: t4, instruction: "pour all the water into the bowl", category: everything, expect: {kind: "task", sources: [cup_A, bottle_1], target: "bowl_1", pour: true, unordered: true}}
  - {scene: row4, instruction: "pour all the cups into the bowl", category: everything, expect: {kind: "task", sources: [cup_a, cup_d], target: "bowl_1", pour: true, unordered: true}}
  - {scene: row5, instruction: "pour all the cups into the bowl", category: everything, expect: {kind: "task", sources: [cup_1, cup_3], target: "bowl_back", pour: true, unordered: true}}
  - {scene: pairs, instruction: "pour everything into the green bowl", category: everything, expect: {kind: "task", sources: [bottle_b, mug_m], target: "bowl_g", pour: true, unordered: true}}
  - {scene: fruitbowl, instruction: "put all the fruit in the fruit bowl", category: everything, expect: {kind: "unsupported", reason: "melon"}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "tip the lot into the bowl", "category": "everything", "expect": [{"kind": "task", "sources": ["cup_A", "cup_C", "cup_D"], "unordered": true, "target": "bowl_T", "pour": true}, {"kind": "clarify"}]}
  - {"scene": "t2", "instruction": "pour all three drinks into the bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_A", "cup_C", "cup_D"], "unordered": true, "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "pour everything except the tea and the water into the red bowl", "category": "everything", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}}
  - {"scene": "drinks", "instruction": "pour all the drinks except the milk into the yellow mug", "category": "everything", "expect": {"kind": "task", "sources": ["glass_tall", "glass_short", "cup_tea", "jug_water"], "unordered": true, "target": "mug_empty", "pour": true}}
  - {"scene": "t3", "instruction": "could you possibly tip everything into the big bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_water", "cup_beans", "mug_eggs"], "unordered": true, "target": "bowl_big", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "fruit", "instruction": "put everything in the bowl please", "category": "everything", "expect": {"kind": "task", "sources": ["apple", "orange"], "unordered": true, "target": "bowl", "pour": false}}
  - {"scene": "t3", "instruction": "tip everything except the water into the big bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_beans", "mug_eggs"], "unordered": true, "target": "bowl_big", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "bar", "instruction": "everything into the white bowl", "category": "everything", "expect": {"kind": "task", "sources": ["glass_wide", "glass_low", "pitcher_water", "mug_tea"], "unordered": true, "target": "bowl_white", "pour": true}}
  - {"scene": "t3", "instruction": "everything into the bowl please", "category": "everything", "expect": {"kind": "task", "sources": ["cup_water", "cup_beans", "mug_eggs"], "unordered": true, "target": "bowl_big", "pour": true}}
  - {"scene": "t3", "instruction": "everything except the red cup into the bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_water", "cup_beans", "mug_eggs"], "unordered": true, "target": "bowl_big", "pour": true}}
  - {"scene": "fruit", "instruction": "everything into the bowl", "category": "everything", "expect": {"kind": "task", "sources": ["apple", "orange"], "unordered": true, "target": "bowl", "pour": false}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "counter", "instruction": "pour all the dry stuff into the big bowl", "category": "everything", "expect": {"kind": "task", "source": "jar_rice", "target": "bowl_big", "pour": true}}
  - {"scene": "t3", "instruction": "tip all the dry stuff into the white bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_beans", "mug_eggs"], "target": "bowl_big", "pour": true, "unordered": true}}
  - {"scene": "t2", "instruction": "empty everything that's got a drink in it into the bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_A", "cup_C", "cup_D"], "target": "bowl_T", "pour": true, "unordered": true}}
  - {"scene": "t3", "instruction": "anything that's got something in it goes into the big bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_water", "cup_beans", "mug_eggs"], "target": "bowl_big", "pour": true, "unordered": true}}
  - {"scene": "pairs", "instruction": "just tip the whole lot into the green bowl", "category": "everything", "expect": [{"kind": "task", "sources": ["bottle_b", "mug_m"], "unordered": true, "target": "bowl_g", "pour": true}, {"kind": "clarify"}]}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "t3", "instruction": "dump the lot into the big bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_water", "cup_beans", "mug_eggs"], "target": "bowl_big", "pour": true, "unordered": true}}
  - {"scene": "bar", "instruction": "pour it all into the white bowl", "category": "everything", "expect": {"kind": "task", "sources": ["glass_wide", "glass_low", "pitcher_water", "mug_tea"], "target": "bowl_white", "pour": true, "unordered": true}}
  - {"scene": "pairs", "instruction": "whatever has something in it, empty it into the green bowl", "category": "everything", "expect": {"kind": "task", "sources": ["bottle_b", "mug_m"], "target": "bowl_g", "pour": true, "unordered": true}}
  - {"scene": "t2", "instruction": "pour everything there is into the bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_A", "cup_C", "cup_D"], "target": "bowl_T", "pour": true, "unordered": true}}
  - {"scene": "default", "instruction": "tip them all into the green bowl", "category": "everything", "expect": {"kind": "task", "sources": ["cup_water", "bottle_juice"], "target": "bowl_green", "pour": true, "unordered": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "fruitbowl", instruction: "put every fruit in the small bowl", category: "everything", expect: {kind: "unsupported"}}
  - {scene: "fruitbowl", instruction: "pop all the fruit you can grab into the small bowl", category: "everything", expect: {kind: "task", sources: ["apple", "banana", "lemon", "orange_1"], target: "bowl_small", pour: false}}
  - {scene: "counter", instruction: "pour everything you can pick up into the big bowl", category: "everything", expect: {kind: "task", sources: ["teapot_1", "carafe_1", "tumbler_1", "jar_rice"], target: "bowl_big", pour: true}}
  - {scene: "fruitbowl", instruction: "put every fruit you can pick up in the small bowl", category: "everything", expect: {kind: "task", sources: ["apple", "banana", "lemon", "orange_1"], target: "bowl_small", pour: false}}
