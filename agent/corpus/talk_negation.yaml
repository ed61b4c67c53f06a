# Issue 23: negation (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {scene: t4, instruction: "pour the water into the white cup, not the one at the front", category: negation, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {scene: t4, instruction: "pour the water into a white cup but not the one in front", category: negation, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {scene: t4, instruction: "not the front cup, the back one: pour the water into it", category: negation, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {scene: t4, instruction: "pour the blue cup into the bowl, not the mug", category: negation, expect: {kind: "task", source: "cup_A", target: "bowl_1", pour: true}}
  - {scene: t2, instruction: "pour the milk into the bowl, not the juice", category: negation, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour every cup except the milk into the bowl", category: negation, expect: {kind: "task", sources: [cup_A, cup_C], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t2, instruction: "pour all the cups apart from the blue one into the bowl", category: negation, expect: {kind: "task", sources: [cup_C, cup_D], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t2, instruction: "pour the cups into the bowl, but not the white one", category: negation, expect: {kind: "task", sources: [cup_A, cup_C], target: "bowl_T", pour: true, unordered: true}}
  - {scene: t2, instruction: "pour a cup that isn't white into the bowl", category: negation, expect: {kind: "clarify", candidates: [cup_A, cup_C]}}
  - {scene: t2, instruction: "don't pour the milk, pour the juice into the bowl", category: negation, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "I don't want the juice, just pour the milk into the bowl", category: negation, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the juice, not the water, into the bowl", category: negation, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {instruction: "pour the water into the cup that isn't blue", category: negation, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "pour the water into the cup that doesn't have water in it", category: negation, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "pour the water into the other cup, not the blue one", category: negation, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "don't pour it into the blue cup, pour the water into the white one", category: negation, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t3, instruction: "tip the beans into the bowl, not the red cup", category: negation, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "pour any cup except the brown one into the big bowl", category: negation, expect: {kind: "task", source: "cup_water", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "pour the eggs into something that isn't the bowl", category: negation, expect: [{kind: "task", source: "mug_eggs", target: "cup_target", pour: true}, {kind: "clarify"}]}
  - {scene: t3, instruction: "pour the water, not the beans, into the big bowl", category: negation, expect: {kind: "task", source: "cup_water", target: "bowl_big", pour: true}}
  - {scene: default, instruction: "pour the water into the bowl, not the red cup", category: negation, expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "pour the bottle, not the cup, into the bowl", category: negation, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "the juice into the red cup, not the green bowl", category: negation, expect: {kind: "task", source: "bottle_juice", target: "cup_red", pour: true}}
  - {scene: bar, instruction: "pour the tea into a bowl, not the red one", category: negation, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the tea into a mug that isn't green", category: negation, expect: {kind: "task", source: "mug_tea", target: "mug_empty", pour: true}}
  - {scene: bar, instruction: "pour the juice into a bowl that isn't white", category: negation, expect: {kind: "task", source: "glass_low", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "pour the glass that isn't empty and isn't juice into the red bowl", category: negation, expect: [{kind: "task", source: "glass_wide", target: "bowl_red", pour: true}, {kind: "clarify"}, {kind: "unsupported"}]}
  - {scene: row5, instruction: "pour the juice into an empty cup, not the red one and not the green one", category: negation, expect: [{kind: "task", source: "cup_3", target: "cup_5", pour: true}, {kind: "clarify"}]}
  - {scene: row5, instruction: "pour the water into any empty cup except the green one", category: negation, expect: {kind: "clarify", candidates: [cup_4, cup_5]}}
  - {scene: row4, instruction: "pour the milk into an empty cup, but not the one next to it", category: negation, expect: [{kind: "task", source: "cup_d", target: "cup_b", pour: true}, {kind: "clarify"}]}
  - {scene: kitchen, instruction: "pour the coffee that isn't in the red mug into the small bowl", category: negation, expect: [{kind: "task", source: "mug_white", target: "bowl_small", pour: true}, {kind: "clarify"}]}
  - {scene: kitchen, instruction: "pour the red mug into a bowl, not the mixing bowl", category: negation, expect: {kind: "task", source: "mug_red", target: "bowl_small", pour: true}}
  - {scene: drinks, instruction: "pour the tea into a cup that doesn't have anything in it", category: negation, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "pour the milk into the yellow mug, not the white cup", category: negation, expect: {kind: "task", source: "bottle_milk", target: "mug_empty", pour: true}}
  - {scene: fruitbowl, instruction: "put a fruit that isn't yellow in the fruit bowl", category: negation, expect: {kind: "clarify"}}
  - {scene: fruit, instruction: "put the fruit that isn't red in the bowl", category: negation, expect: {kind: "task", source: "orange", target: "bowl", pour: false}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "bar", "instruction": "pour the juice into a bowl that's not the red one", "category": "negation", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_white", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the bowl that's not red", "category": "negation", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "t1", "instruction": "pour the water into the white cup... on second thought, don't bother", "category": "negation", "expect": {"kind": "unsupported", "reason": "called it off"}}
  - {"scene": "t1", "instruction": "pour the water into the white cup, or not, never mind", "category": "negation", "expect": {"kind": "unsupported", "reason": "called it off"}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl. nah, leave it", "category": "negation", "expect": {"kind": "unsupported", "reason": "called it off"}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl. actually, don't", "category": "negation", "expect": {"kind": "unsupported"}}
  - {"scene": "default", "instruction": "pour the water into the red cup, never mind", "category": "negation", "expect": {"kind": "unsupported", "reason": "called it off"}}
  - {"scene": "t2", "instruction": "why don't you pour the juice into the bowl", "category": "negation", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t3", "instruction": "never mind the beans, tip the eggs into the big bowl", "category": "negation", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice (not the milk) into the bowl", "category": "negation", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the mug that isn't green", "category": "negation", "expect": {"kind": "task", "source": "mug_tea", "target": "mug_empty", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into a bowl that's not the big one", "category": "negation", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "pour everything into the bowl but leave the milk", "category": "negation", "expect": {"kind": "task", "sources": ["cup_A", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "leave the milk, pour the rest into the bowl", "category": "negation", "expect": {"kind": "task", "sources": ["cup_A", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "not the milk, pour everything else into the bowl", "category": "negation", "expect": {"kind": "task", "sources": ["cup_A", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  - {"scene": "fruit", "instruction": "just the apple in the bowl, leave the orange where it is", "category": "negation", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "drinks", "instruction": "pour all the drinks into the yellow mug, leave the milk", "category": "negation", "expect": {"kind": "task", "sources": ["glass_tall", "glass_short", "cup_tea", "jug_water"], "unordered": true, "target": "mug_empty", "pour": true}}
  - {"scene": "bar", "instruction": "pour the juice into the bowl that's not white", "category": "negation", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "drinks", "instruction": "pour the juice in the white cup, no milk", "category": "negation", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the juice into the white cup instead of the milk", "category": "negation", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the juice rather than the milk into the white cup", "category": "negation", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "don't pour the tea into the white cup, pour it into the yellow mug", "category": "negation", "expect": {"kind": "task", "source": "cup_tea", "target": "mug_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "the milk doesn't go in the white cup, put it in the yellow mug", "category": "negation", "expect": {"kind": "task", "source": "bottle_milk", "target": "mug_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the glass of water, not the jug, into the white cup", "category": "negation", "expect": {"kind": "task", "source": "glass_tall", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the water that isn't in the jug into the white cup", "category": "negation", "expect": {"kind": "task", "source": "glass_tall", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "I don't want the milk, pour the juice into the white cup", "category": "negation", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  # A contrast that says which of the earlier phrase's objects is meant narrows it; it is no second source (the
  # held-out24 scoring found two glasses poured for "the water ... the glass, not the bottle")
  - {scene: drinks, instruction: "pour the water, not the jug, the glass, into the yellow mug", category: negation, expect: {kind: task, source: glass_tall, target: mug_empty, pour: true}}
  - {scene: drinks, instruction: "empty the water into the white cup - the glass, not the jug", category: negation, expect: {kind: task, source: glass_tall, target: cup_empty, pour: true}}
  - {scene: drinks, instruction: "the water (not the jug, the glass one) goes in the yellow mug", category: negation, expect: [{kind: task, source: glass_tall, target: mug_empty, pour: true}, {kind: clarify}]}
  - {scene: drinks, instruction: "pour the juice into the white cup, just the glass, not the jug", category: negation, expect: [{kind: task, source: glass_short, target: cup_empty, pour: true}, {kind: clarify}, {kind: unsupported}]}
  - {scene: drinks, instruction: "pour the water into the yellow mug, the glass not the jug", category: negation, expect: [{kind: task, source: glass_tall, target: mug_empty, pour: true}, {kind: clarify}]}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "drinks", "instruction": "pour the tea into whichever cup doesn't already have anything in it", "category": "negation", "expect": {"kind": "task", "source": "cup_tea", "target": "cup_empty", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the mug that isn't red or blue", "category": "negation", "expect": {"kind": "task", "source": "pitcher_1", "target": "mug_white", "pour": true}}
  - {"scene": "row5", "instruction": "pour the juice into a cup that isn't green or red", "category": "negation", "expect": {"kind": "clarify"}}
  - {"scene": "t3", "instruction": "pour the cup into the big bowl, not the blue cup", "category": "negation", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  - {"scene": "fruitbowl", "instruction": "put the yellow one in the white bowl, not the banana", "category": "negation", "expect": {"kind": "task", "source": "lemon", "target": "bowl_small", "pour": false}}
  - {"scene": "drinks", "instruction": "pour the water into the yellow mug - not the jug", "category": "negation", "expect": {"kind": "task", "source": "glass_tall", "target": "mug_empty", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice and the water into the bowl but not the milk though", "category": "negation", "expect": {"kind": "task", "sources": ["cup_C", "cup_A"], "target": "bowl_T", "pour": true}}
  - {"scene": "t4", "instruction": "pour the bottle into a white cup, not the one near the tall box", "category": "negation", "expect": {"kind": "task", "source": "bottle_1", "target": "cup_C", "pour": true}}
  - {"scene": "t2", "instruction": "everything but the milk goes into the bowl", "category": "negation", "expect": {"kind": "task", "sources": ["cup_A", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "bar", "instruction": "don't use the white bowl, pour the tea into the other one", "category": "negation", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "don't touch the red mug, pour the other mug into the small bowl", "category": "negation", "expect": {"kind": "task", "source": "mug_white", "target": "bowl_small", "pour": true}}
  - {"scene": "bar", "instruction": "I don't want the red bowl used, pour the juice into the other bowl", "category": "negation", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_white", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "kitchen", "instruction": "pour the milk into a bowl, not the mixing bowl, the other one", "category": "negation", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "counter", "instruction": "pour the tea into a bowl but not the cereal bowl, the white one", "category": "negation", "expect": {"kind": "task", "source": "teapot_1", "target": "bowl_big", "pour": true}}
  # Issue 23, round 5: after contents said alone and the target, a thing of another kind says which holder of the
  # contents is meant ("the glass", "the glass one"; it is no second target), and "the glass one" keeps its own noun
  # (it does not take the class of the phrase it is set against); what it narrows is still the contents, poured.
  - {"scene": "bar", "instruction": "pour the water into the red bowl, the pitcher, not the glass", "category": "negation", "expect": {"kind": "task", "source": "pitcher_water", "target": "bowl_red", "pour": true}}
  - {"scene": "bar", "instruction": "tip the water into the white bowl, the glass one", "category": "negation", "expect": {"kind": "task", "source": "glass_wide", "target": "bowl_white", "pour": true}}
  - {"scene": "bar", "instruction": "the water into the white mug, the glass", "category": "negation", "expect": {"kind": "task", "source": "glass_wide", "target": "mug_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "the water (not the glass, the jug one) goes in the white cup", "category": "negation", "expect": {"kind": "task", "source": "jug_water", "target": "cup_empty", "pour": true}}
  - {"scene": "bar", "instruction": "pour the water into the red bowl, the glass not the pitcher", "category": "negation", "expect": {"kind": "task", "source": "glass_wide", "target": "bowl_red", "pour": true}}
  # Issue 23, round 5: a negated place after the target ("…, not into the red cup") excludes that place; it does not
  # negate the request. Said with no target before it, it is negated (the resolver before round 5 poured into the
  # very cup it was told not to, for the last three).
  - {"scene": "kitchen", "instruction": "pour the milk into a bowl, not into the mixing bowl", "category": "negation", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "drinks", "instruction": "tip the juice into a cup, just not in the green one", "category": "negation", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "t3", "instruction": "pour the beans into a cup, not into the red one", "category": "negation", "expect": {"kind": "task", "source": "cup_beans", "target": "cup_water", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, not into a cup", "category": "negation", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t1", "instruction": "not into the white cup", "category": "negation", "expect": {"kind": "unsupported"}}
  - {"scene": "t1", "instruction": "the water, not into the white cup", "category": "negation", "expect": {"kind": "unsupported"}}
  - {"scene": "t1", "instruction": "pour the water. not into the white cup", "category": "negation", "expect": {"kind": "unsupported"}}
  # Issue 23, round 5: a word that ends in a class noun is of that class ("teacup" is a cup), so "not the teacup"
  # after "into a cup" excludes one of the cups (the resolver before round 5 read it as another kind, a source)
  - {"scene": "drinks", "instruction": "tip the milk into a cup, not the teacup", "category": "negation", "expect": {"kind": "task", "source": "bottle_milk", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the water from the jug into a cup - not the teacup", "category": "negation", "expect": {"kind": "task", "source": "jug_water", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "the milk into any cup except the teacup", "category": "negation", "expect": {"kind": "task", "source": "bottle_milk", "target": "cup_empty", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "t2", instruction: "pour the cup that isn't white and isn't orange into the bowl", category: "negation", expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: "kitchen", instruction: "pour the mug that isn't red and isn't empty into the small bowl", category: "negation", expect: {kind: "task", source: "mug_white", target: "bowl_small", pour: true}}
  - {scene: "t3", instruction: "tip the cup that isn't empty but isn't the water into the big bowl", category: "negation", expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: "t2", instruction: "pour the cup that isn't white and isn't blue into the bowl", category: "negation", expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: "kitchen", instruction: "pour the milk into the cup that isn't the jar and isn't empty", category: "negation", expect: {kind: "unsupported"}}
  - {scene: "orchard", instruction: "put the yellow fruit in the small bowl, not the banana", category: "negation", expect: {kind: "task", source: "lemon_1", target: "bowl_small", pour: false}}
  - {scene: "fruitbowl", instruction: "put all the fruit in the small bowl but not the melon", category: "negation", expect: {kind: "task", sources: ["apple", "banana", "lemon", "orange_1"], target: "bowl_small", pour: false}}
  - {scene: "kitchen", instruction: "pour every mug except the white one into the big bowl", category: "negation", expect: {kind: "task", source: "mug_red", target: "bowl_big", pour: true}}
  # Issue 23, round 6: "or don't" after the request may call it off (main's code acted on both: a remark)
  - {scene: default, instruction: "pour the water into the red cup, or don't", category: negation, expect: {kind: unsupported}}
  - {scene: default, instruction: "pour the water into the red cup, or maybe don't", category: negation, expect: {kind: unsupported}}
  # Issue 23, round 7: "into the red bowl, not the nearly empty one": where the target is already said, a state set
  # against it may be of what is poured; it is excluded from the sources where it narrows them, else from the targets
  - {scene: bar, instruction: "pour the glass into the red bowl, not the nearly empty one", category: negation, expect: {kind: task, source: glass_wide, target: bowl_red, pour: true}}
  - {scene: bar, instruction: "pour the glass into the white bowl, not the fuller one", category: negation, expect: {kind: task, source: glass_low, target: bowl_white, pour: true}}
  - {scene: bar, instruction: "tip a glass into the red bowl, but not the one with juice", category: negation, expect: {kind: task, source: glass_wide, target: bowl_red, pour: true}}
  - {scene: picnic, instruction: "pour a glass into the white bowl, not the one with water", category: negation, expect: {kind: task, source: glass_mid, target: bowl_wide, pour: true}}
  - {scene: t4, instruction: "pour the water into the white cup, not the empty one", category: negation, expect: {kind: unsupported}}
  # Issue 23, round 7: "not into X, into Y": the place said instead right after the negated one is the target
  - {scene: default, instruction: "pour the water not into the bowl, into the red cup", category: negation, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: t2, instruction: "pour the water not into the bowl, into the white cup", category: negation, expect: {kind: task, source: cup_A, target: cup_D, pour: true}}
  - {scene: t3, instruction: "the eggs, not into the red cup, into the big bowl", category: negation, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "not into the white cup, into the bowl, the juice please", category: negation, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: default, instruction: "not into the bowl", category: negation, expect: {kind: unsupported}}
  # Issue 23, round 7: "it isn't X (I want), it's Y": a cleft that denies one thing and says another is "not X, Y"
  - {scene: t2, instruction: "it's not the milk I want, it's the juice - into the bowl", category: negation, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "it isn't the water, it's the milk, into the bowl please", category: negation, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "it's not the beans I mean, it's the eggs, into the big bowl", category: negation, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: default, instruction: "it isn't the bowl, it's the red cup, pour the water into it", category: negation, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: t2, instruction: "it's not the milk I want", category: negation, expect: {kind: unsupported}}
  # Issue 23, round 8: a clause set against a negated one ("X doesn't go in A, it goes in B": a pronoun and its verb
  # open a clause of their own) and "not A or B" (both excluded); written by hand, main refused or asked about "or"
  - {scene: kitchen, instruction: "the milk doesn't go in the red mug, it goes in the measuring cup", category: negation, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: drinks, instruction: "the juice shouldn't go in the white cup, it should go in the yellow mug", category: negation, expect: {kind: task, source: glass_short, target: mug_empty, pour: true}}
  - {scene: counter, instruction: "the rice doesn't go in the yellow bowl, it goes in the big one", category: negation, expect: {kind: task, source: jar_rice, target: bowl_big, pour: true}}
  - {scene: bar, instruction: "the tea doesn't go in the red bowl, it goes in the white bowl", category: negation, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: row5, instruction: "pour the juice into an empty cup, not the green one or the red one", category: negation, expect: {kind: task, source: cup_3, target: cup_5, pour: true}}
  - {scene: picnic, instruction: "tip the tea into a bowl, not the white one or the red cup", category: negation, expect: {kind: task, source: flask_tea, target: bowl_blue, pour: true}}
  - {scene: cafe, instruction: "pour the tea into a bowl, not the cream one or the mint cup", category: negation, expect: {kind: task, source: mug_choc, target: bowl_blue, pour: true}}
  - {scene: row5, instruction: "pour the water into any empty cup except the green one or the white one", category: negation, expect: {kind: task, source: cup_1, target: cup_4, pour: true}}
  # Issue 23, round 8: "X isn't for Y" is "X doesn't go in Y"; the clause after it says where (written by hand; main
  # refused each at "isn't")
  - {scene: kitchen, instruction: "the milk isn't for the red mug, it goes in the measuring cup", category: negation, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: kitchen, instruction: "the milk is not for the coffee, pour it into the big bowl", category: negation, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}}
  - {scene: bar, instruction: "the tea isn't for the white bowl, it goes in the red one", category: negation, expect: {kind: task, source: mug_tea, target: bowl_red, pour: true}}
  - {scene: drinks, instruction: "the juice isn't for the tea, it goes in the yellow mug", category: negation, expect: {kind: task, source: glass_short, target: mug_empty, pour: true}}
  - {scene: picnic, instruction: "the milk's not for the coffee, it goes in the blue bowl", category: negation, expect: {kind: task, source: jug_milk, target: bowl_blue, pour: true}}
  - {scene: default, instruction: "the juice isn't for the red cup, tip it into the green bowl", category: negation, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: kitchen, instruction: "the milk isn't for the red mug", category: negation, expect: {kind: unsupported}}
