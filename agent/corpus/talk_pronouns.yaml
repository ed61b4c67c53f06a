# Issue 23: pronouns (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "pour it into the white cup", category: pronouns, expect: {kind: "clarify"}}
  - {instruction: "tip that into the white cup", category: pronouns, expect: {kind: "clarify"}}
  - {instruction: "pour this one into the white cup", category: pronouns, expect: {kind: "clarify"}}
  - {scene: t2, instruction: "pour that one into the bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: t2, instruction: "tip them into the bowl", category: pronouns, expect: [{kind: "clarify"}, {kind: "unsupported"}]}
  - {scene: t3, instruction: "pour it into the big bowl please", category: pronouns, expect: {kind: "clarify"}}
  - {scene: t3, instruction: "empty this into the red cup", category: pronouns, expect: {kind: "clarify"}}
  - {scene: default, instruction: "pour that into the green bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: default, instruction: "could you tip it into the red cup", category: pronouns, expect: {kind: "clarify"}}
  - {scene: fruit, instruction: "put it in the bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: fruit, instruction: "put that one in the bowl please", category: pronouns, expect: {kind: "clarify"}}
  - {scene: bar, instruction: "pour it into the red bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: bar, instruction: "tip that one into the white bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: kitchen, instruction: "pour it into the small bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: drinks, instruction: "pour this into the white cup", category: pronouns, expect: {kind: "clarify"}}
  - {scene: t4, instruction: "tip that one into the big bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: t4, instruction: "pour them into the bowl", category: pronouns, expect: [{kind: "clarify"}, {kind: "unsupported"}]}
  - {scene: pairs, instruction: "pour it into the bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: row4, instruction: "empty that into the bowl", category: pronouns, expect: {kind: "clarify"}}
  - {scene: fruitbowl, instruction: "put this in the fruit bowl", category: pronouns, expect: {kind: "clarify"}}
  - {instruction: "grab the blue cup and pour it into the white one", category: pronouns, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "take the water and pour it into the white cup", category: pronouns, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t2, instruction: "pick up the juice and tip it into the bowl", category: pronouns, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "default", "instruction": "that bottle of juice — could you pour it into the bowl", "category": "pronouns", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "t2", "instruction": "the cup with juice in it, pour it into the bowl", "category": "pronouns", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "the one with milk, pour that into the bowl", "category": "pronouns", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "that glass of water, tip it into the red bowl", "category": "pronouns", "expect": {"kind": "task", "source": "glass_wide", "target": "bowl_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "the mug of coffee on the left — pour it into the measuring cup", "category": "pronouns", "expect": {"kind": "clarify", "candidates": ["mug_red", "mug_white"]}}
  - {"scene": "t1", "instruction": "just pour it into the white cup", "category": "pronouns", "expect": {"kind": "clarify"}}
  - {"scene": "t2", "instruction": "pour that into the bowl", "category": "pronouns", "expect": {"kind": "clarify"}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "the white cup is empty, could you fill it with the water", "category": "pronouns", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "fruitbowl", "instruction": "the banana, could you put it in the fruit bowl", "category": "pronouns", "expect": {"kind": "task", "source": "banana", "target": "bowl_big", "pour": false}}
  - {"scene": "t2", "instruction": "pour it into the bowl please", "category": "pronouns", "expect": {"kind": "clarify"}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "pairs", "instruction": "you see that bottle? pour it into the bowl", "category": "pronouns", "expect": {"kind": "task", "source": "bottle_b", "target": "bowl_g", "pour": true}}
  - {"scene": "pairs", "instruction": "the mug with the milk, yeah, tip that into the bowl", "category": "pronouns", "expect": {"kind": "task", "source": "mug_m", "target": "bowl_g", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "kitchen", "instruction": "I can't reach the milk, could you pour it into the blue bowl", "category": "pronouns", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "kitchen", "instruction": "I can't lift the pitcher, pour it into the big bowl for me", "category": "pronouns", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "t3", "instruction": "find the eggs and put them in the big bowl", "category": "pronouns", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "fruit", "instruction": "my dad bought this enormous apple for no reason, put it in the bowl", "category": "pronouns", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "counter", "instruction": "someone bought this tiny banana for some reason, pop it in the cereal bowl", "category": "pronouns", "expect": {"kind": "task", "source": "banana_1", "target": "bowl_cereal", "pour": false}}
  - {"scene": "kitchen", "instruction": "the red mug's gone cold, pour it away into the small bowl", "category": "pronouns", "expect": {"kind": "task", "source": "mug_red", "target": "bowl_small", "pour": true}}
  # Issue 23, round 5: "X has (got) Y in it" beside a clause that asks with a verb of its own tells what X holds;
  # a later "it" is X (the resolver before round 5 read X as a target and asked about a source it had named)
  - {"scene": "t1", "instruction": "the blue cup has water in it, pour it into the white cup", "category": "pronouns", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "the orange cup's got juice in it. tip it into the bowl", "category": "pronouns", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t1", "instruction": "the blue cup has some water in it; tip it into the white one", "category": "pronouns", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "picnic", instruction: "pour them both into the blue bowl", category: "pronouns", expect: {kind: "clarify"}}
