# Issue 23: topic_first (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "the water \u2014 pour it into the white cup", category: topic_first, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "the blue cup, tip it into the white one", category: topic_first, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "that water, could you pour it into the white cup", category: topic_first, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t2, instruction: "the milk \u2014 tip it into the bowl", category: topic_first, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "the juice, pour it into the bowl please", category: topic_first, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "the blue cup: empty it into the bowl", category: topic_first, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t3, instruction: "the beans \u2014 tip them into the big bowl", category: topic_first, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "the eggs, put them in the big bowl", category: topic_first, expect: {kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "the red cup \u2014 fill it with water", category: topic_first, expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: default, instruction: "the juice \u2014 pour it into the green bowl", category: topic_first, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "the bottle, empty it into the red cup", category: topic_first, expect: {kind: "task", source: "bottle_juice", target: "cup_red", pour: true}}
  - {scene: fruit, instruction: "the apple \u2014 put it in the bowl", category: topic_first, expect: {kind: "task", source: "apple", target: "bowl", pour: false}}
  - {scene: fruit, instruction: "that orange, pop it in the bowl", category: topic_first, expect: {kind: "task", source: "orange", target: "bowl", pour: false}}
  - {scene: bar, instruction: "the tea \u2014 pour it into the red bowl", category: topic_first, expect: {kind: "task", source: "mug_tea", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "the pitcher, tip it into the white bowl", category: topic_first, expect: {kind: "task", source: "pitcher_water", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "the juice: pour it into the empty mug", category: topic_first, expect: {kind: "task", source: "glass_low", target: "mug_empty", pour: true}}
  - {scene: kitchen, instruction: "the milk \u2014 pour it into the measuring cup", category: topic_first, expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: kitchen, instruction: "the red mug, empty it into the small bowl", category: topic_first, expect: {kind: "task", source: "mug_red", target: "bowl_small", pour: true}}
  - {scene: drinks, instruction: "the tea, pour it into the white cup", category: topic_first, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "the milk bottle \u2014 empty it into the yellow mug", category: topic_first, expect: {kind: "task", source: "bottle_milk", target: "mug_empty", pour: true}}
  - {scene: t4, instruction: "the blue cup \u2014 pour it into the bowl", category: topic_first, expect: {kind: "task", source: "cup_A", target: "bowl_1", pour: true}}
  - {scene: pairs, instruction: "the milk, tip it into the green bowl", category: topic_first, expect: {kind: "task", source: "mug_m", target: "bowl_g", pour: true}}
  - {scene: row4, instruction: "the milk \u2014 pour it into the bowl", category: topic_first, expect: {kind: "task", source: "cup_d", target: "bowl_1", pour: true}}
  - {scene: fruitbowl, instruction: "the banana, put it in the small bowl", category: topic_first, expect: {kind: "task", source: "banana", target: "bowl_small", pour: false}}
  - {scene: t2, instruction: "the bowl \u2014 pour the milk into it", category: topic_first, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "drinks", "instruction": "the jug of water, empty it into the white cup", "category": "topic_first", "expect": {"kind": "task", "source": "jug_water", "target": "cup_empty", "pour": true}}
  - {"scene": "kitchen", "instruction": "the pitcher of milk: pour it in the small bowl please", "category": "topic_first", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "t3", "instruction": "the mug with the eggs — tip them into the big bowl", "category": "topic_first", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "default", "instruction": "the juice bottle? pour it into the green bowl", "category": "topic_first", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "drinks", "instruction": "the cup of tea, could you tip it into the yellow mug", "category": "topic_first", "expect": {"kind": "task", "source": "cup_tea", "target": "mug_empty", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "fruitbowl", "instruction": "the lemon — pop it in the white bowl", "category": "topic_first", "expect": {"kind": "task", "source": "lemon", "target": "bowl_small", "pour": false}}
  - {"scene": "t4", "instruction": "the green bottle, empty it into the bowl", "category": "topic_first", "expect": {"kind": "task", "source": "bottle_1", "target": "bowl_1", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "pairs", "instruction": "the bottle — yeah that one — pour it into the bowl", "category": "topic_first", "expect": {"kind": "task", "source": "bottle_b", "target": "bowl_g", "pour": true}}
  - {"scene": "pairs", "instruction": "see the bottle? pour it into the bowl", "category": "topic_first", "expect": {"kind": "task", "source": "bottle_b", "target": "bowl_g", "pour": true}}
  - {"scene": "pairs", "instruction": "look at the red mug, tip it into the bowl", "category": "topic_first", "expect": {"kind": "task", "source": "mug_m", "target": "bowl_g", "pour": true}}
  - {"scene": "pairs", "instruction": "the blue bottle... pour it into the green bowl", "category": "topic_first", "expect": {"kind": "task", "source": "bottle_b", "target": "bowl_g", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t3", "instruction": "the eggs — put 'em in the bowl", "category": "topic_first", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "fruitbowl", "instruction": "the lemon and the banana, pop 'em in the fruit bowl", "category": "topic_first", "expect": {"kind": "task", "sources": ["lemon", "banana"], "unordered": true, "target": "bowl_big", "pour": false}}
  - {"scene": "t2", "instruction": "the milk and the juice — pour them into the bowl", "category": "topic_first", "expect": {"kind": "task", "sources": ["cup_D", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "t3", "instruction": "the white bowl: tip the beans in there", "category": "topic_first", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  - {"scene": "t2", "instruction": "the green bowl - can the milk go in it?", "category": "topic_first", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "kitchen", "instruction": "that measuring cup over there, fill it with milk", "category": "topic_first", "expect": {"kind": "task", "source": "pitcher_1", "target": "cup_measure", "pour": true}}
  - {"scene": "t4", "instruction": "the bottle — the green one — pour it into the bowl", "category": "topic_first", "expect": {"kind": "task", "source": "bottle_1", "target": "bowl_1", "pour": true}}
  - {"scene": "row5", "instruction": "the cup on the left, the blue one, pour it into the bowl", "category": "topic_first", "expect": {"kind": "task", "source": "cup_1", "target": "bowl_back", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "picnic", "instruction": "the short glass, pour it into the blue bowl", "category": "topic_first", "expect": {"kind": "task", "source": "glass_short", "target": "bowl_blue", "pour": true}}
  - {"scene": "default", "instruction": "juice: red cup", "category": "topic_first", "expect": {"kind": "task", "source": "bottle_juice", "target": "cup_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "the milk, the small bowl", "category": "topic_first", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "bar", "instruction": "pitcher, white bowl, go", "category": "topic_first", "expect": {"kind": "task", "source": "pitcher_water", "target": "bowl_white", "pour": true}}
  - {"scene": "counter", "instruction": "teapot... cereal bowl please", "category": "topic_first", "expect": {"kind": "task", "source": "teapot_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "fruit", "instruction": "apple, bowl", "category": "topic_first", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  # Issue 23, round 4: guards for the new mechanisms (a word of control, a limit or a second material
  # inside them still refuses or asks; the resolver before round 4 got these right too).
  - {"scene": "default", "instruction": "the water, the juice", "category": "topic_first", "expect": {"kind": "clarify"}}
  - {"scene": "kitchen", "instruction": "the milk, the coffee", "category": "topic_first", "expect": {"kind": "clarify", "candidates": ["mug_red", "mug_white"]}}
  # Issue 23, round 5: two phrases, then a pour verb with nothing after it: what goes where, and "pour" says to start
  # (the resolver before round 5 read both phrases as sources and refused the empty second one)
  - {"scene": "kitchen", "instruction": "the milk, the measuring cup, pour", "category": "topic_first", "expect": {"kind": "task", "source": "pitcher_1", "target": "cup_measure", "pour": true}}
  - {"scene": "picnic", "instruction": "the tea, the blue bowl, tip", "category": "topic_first", "expect": {"kind": "task", "source": "flask_tea", "target": "bowl_blue", "pour": true}}
  - {"scene": "t3", "instruction": "beans, big bowl, empty", "category": "topic_first", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  - {"scene": "t1", "instruction": "the water, the white cup, pour please", "category": "topic_first", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "the milk and the juice, pour", "category": "topic_first", "expect": {"kind": "clarify"}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "t2", instruction: "the milk in the white cup, tip it into the bowl", category: "topic_first", expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: "default", instruction: "the juice in the bottle, pour it into the red cup please", category: "topic_first", expect: {kind: "task", source: "bottle_juice", target: "cup_red", pour: true}}
  - {scene: "t3", instruction: "the beans in the brown cup, could you tip them into the big bowl", category: "topic_first", expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: "default", instruction: "the water inside the blue cup, I'd like it in the green bowl", category: "topic_first", expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  # Issue 23, round 7: "into Y with it / them" in a clause with nothing of its own to move: "it" is what goes there
  - {scene: t2, instruction: "the milk: into the bowl with it", category: topic_first, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "right, the beans - into the big bowl with them", category: topic_first, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: default, instruction: "the juice - gently - into the green bowl with it", category: topic_first, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: t3, instruction: "the eggs; into the big bowl with them, thanks", category: topic_first, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  # Issue 23, round 7: a phrase said alone, then said again in full in the request right after it, is announced
  - {scene: t2, instruction: "ah, right, milk. the milk into the bowl please", category: topic_first, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "juice. the juice into the bowl", category: topic_first, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "right, eggs. the eggs in the big bowl, thanks", category: topic_first, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "oh yes, the milk. pour the milk into the bowl", category: topic_first, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
