# Issue 23: correction (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {scene: t4, instruction: "pour the water into the white cup at the front, sorry, I meant the one at the back", category: correction, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {scene: t4, instruction: "pour the water into the cup at the front \u2014 no, the one at the back", category: correction, expect: {kind: clarify, candidates: [cup_A, bottle_1]}}
  - {scene: t4, instruction: "pour the blue cup into the mug, I mean the bowl", category: correction, expect: {kind: "task", source: "cup_A", target: "bowl_1", pour: true}}
  - {scene: t4, instruction: "pour the green bottle into the white cup, sorry, into the bowl", category: correction, expect: {kind: "task", source: "bottle_1", target: "bowl_1", pour: true}}
  - {scene: t2, instruction: "pour the milk into the bowl, no wait, the juice", category: correction, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the water, sorry, the milk, into the bowl", category: correction, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the juice into the bowl... actually, the water", category: correction, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the blue cup into the bowl, I meant the orange one", category: correction, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {instruction: "pour the water into the blue cup, sorry, I meant the white cup", category: correction, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "pour the water into the left cup \u2014 sorry, I meant the right one", category: correction, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "pour the water into the cup on the left, no, on the right", category: correction, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t3, instruction: "tip the eggs into the red cup, or rather into the big bowl", category: correction, expect: {kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "pour the beans into the big bowl, actually make that the red cup", category: correction, expect: {kind: "task", source: "cup_beans", target: "cup_target", pour: true}}
  - {scene: t3, instruction: "pour the water \u2014 no wait, the beans \u2014 into the bowl", category: correction, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: default, instruction: "pour the juice into the red cup, scratch that, the green bowl", category: correction, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "pour the water into the bowl, sorry, I mean the red cup", category: correction, expect: {kind: "task", source: "cup_water", target: "cup_red", pour: true}}
  - {scene: default, instruction: "pour the water, I mean the juice, into the bowl", category: correction, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: fruit, instruction: "put the orange in the bowl, oops, I meant the apple", category: correction, expect: {kind: "task", source: "apple", target: "bowl", pour: false}}
  - {scene: bar, instruction: "pour the tea into the red bowl, no, the white one", category: correction, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the juice into the white bowl, sorry, into the empty mug", category: correction, expect: {kind: "task", source: "glass_low", target: "mug_empty", pour: true}}
  - {scene: bar, instruction: "pour the pitcher into the white bowl \u2014 I meant the red bowl", category: correction, expect: {kind: "task", source: "pitcher_water", target: "bowl_red", pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the small bowl, actually, the mixing bowl", category: correction, expect: {kind: "task", source: "pitcher_1", target: "bowl_big", pour: true}}
  - {scene: kitchen, instruction: "pour the red mug, sorry, the white mug into the small bowl", category: correction, expect: {kind: "task", source: "mug_white", target: "bowl_small", pour: true}}
  - {scene: drinks, instruction: "pour the tea into the yellow mug, no wait, the white cup", category: correction, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: row4, instruction: "pour the water into the bowl, sorry, I meant the milk", category: correction, expect: {kind: "task", source: "cup_d", target: "bowl_1", pour: true}}

  # contents excluded in a correction are what is poured, whatever was said last (issue 23 review)
  - {scene: default, instruction: "pour the juice into the red cup — no, not the juice, the water", category: correction, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: drinks, instruction: "pour the tea into the white cup, no, not the tea, the milk", category: correction, expect: {kind: task, source: bottle_milk, target: cup_empty, pour: true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "pour the milk into the bowl, no wait", "category": "correction", "expect": {"kind": "unsupported", "reason": "breaks off"}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl, actually scratch that", "category": "correction", "expect": {"kind": "unsupported"}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl. no, hang on, the milk", "category": "correction", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, never mind, the juice", "category": "correction", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "pour the juice into the red bowl, hold on, the white one", "category": "correction", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_white", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the white bowl, on second thought, the red one", "category": "correction", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_red", "pour": true}}
  - {"scene": "fruitbowl", "instruction": "put the lemon in the white bowl, oops, I meant the banana", "category": "correction", "expect": {"kind": "task", "source": "banana", "target": "bowl_small", "pour": false}}
  - {"scene": "fruit", "instruction": "put the orange in the bowl, sorry, I meant the apple", "category": "correction", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "fruit", "instruction": "put the apple in the bowl, wait, the orange", "category": "correction", "expect": {"kind": "task", "source": "orange", "target": "bowl", "pour": false}}
  - {"scene": "t1", "instruction": "pour the blue cup into the... white cup", "category": "correction", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "pour the, um, water into the white cup", "category": "correction", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "default", "instruction": "pour the juice into the, er, green bowl", "category": "correction", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the tea into the white cup, my mistake, the yellow mug", "category": "correction", "expect": {"kind": "task", "source": "cup_tea", "target": "mug_empty", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the small bowl, I've changed my mind, the big one", "category": "correction", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t4", "instruction": "pour the blue cup into the bowl, hang on, into the red mug", "category": "correction", "expect": {"kind": "task", "source": "cup_A", "target": "mug_1", "pour": true}}
  - {"scene": "t2", "instruction": "pour the water into the bowl — no, wait a sec, the milk", "category": "correction", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "pour the water into the red cup, hmm, I changed my mind", "category": "correction", "expect": {"kind": "unsupported"}}
  - {"scene": "t3", "instruction": "tip the beans into the red cup, oops, scratch that", "category": "correction", "expect": {"kind": "unsupported"}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "drinks", "instruction": "pour the tea - erm - the milk into the white cup", "category": "correction", "expect": {"kind": "task", "source": "bottle_milk", "target": "cup_empty", "pour": true}}
  - {"scene": "t2", "instruction": "pour the water, um, the juice into the bowl", "category": "correction", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the juice, no, the tea, into the white cup", "category": "correction", "expect": {"kind": "task", "source": "cup_tea", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the tea into the white cup. wait, no, the yellow mug", "category": "correction", "expect": {"kind": "task", "source": "cup_tea", "target": "mug_empty", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "t2", "instruction": "pour the bowl into the blue cup, no, the other way round", "category": "correction", "expect": {"kind": "task", "source": "cup_A", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "pour the red cup into the blue cup, sorry, vice versa", "category": "correction", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "t1", "instruction": "pour the white cup into the blue one - wait, I got that the wrong way round", "category": "correction", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "default", "instruction": "pour the juice into the red cup, no sorry, into the bowl", "category": "correction", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the red mug... actually no, make it the white one", "category": "correction", "expect": {"kind": "task", "source": "pitcher_1", "target": "mug_white", "pour": true}}
  - {"scene": "fruit", "instruction": "put the orange in the bowl, oh no, sorry, the apple", "category": "correction", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "t1", "instruction": "pour the blue cup into the white cup, actually, the other way round", "category": "correction", "expect": {"kind": "unsupported"}}
  - {"scene": "t2", "instruction": "the other way round, pour the milk into the bowl", "category": "correction", "expect": {"kind": "unsupported"}}
  - {"scene": "t2", "instruction": "pour the milk into the blue cup, no, into the bowl, it won't fit in the cup", "category": "correction", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "t4", "instruction": "pour the blue cup into the white cup at the back, sorry, I mean the other white one", "category": "correction", "expect": {"kind": "task", "source": "cup_A", "target": "cup_C", "pour": true}}
  - {"scene": "picnic", "instruction": "pour the milk into the paper cup, oops, I meant the other empty one", "category": "correction", "expect": [{"kind": "clarify"}, {"kind": "unsupported"}]}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "fruit", "instruction": "put the apple in the bowl. The apple. Thanks", "category": "correction", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "kitchen", "instruction": "pour the milk into the mixing bowl, no, the small bowl. Small.", "category": "correction", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "t1", "instruction": "pour the water into the white cup. White. The white one", "category": "correction", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 5: "the red one" after the target, when no such target is there, says which holder of the
  # contents said alone is meant (the resolver before round 5 asked "which mug?", a question no answer could finish)
  - {"scene": "kitchen", "instruction": "pour the coffee into the small bowl, the white one", "category": "correction", "expect": {"kind": "task", "source": "mug_white", "target": "bowl_small", "pour": true}}
  - {"scene": "kitchen", "instruction": "tip the coffee into the mixing bowl, the red one", "category": "correction", "expect": {"kind": "task", "source": "mug_red", "target": "bowl_big", "pour": true}}
  - {"scene": "bar", "instruction": "the water into the white bowl, the blue one", "category": "correction", "expect": {"kind": "task", "source": "pitcher_water", "target": "bowl_white", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, the blue one", "category": "correction", "expect": {"kind": "unsupported"}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "t2", instruction: "pour the milk into the - um - the bowl", category: "correction", expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: "default", instruction: "pour the juice into the... um... the red cup", category: "correction", expect: {kind: "task", source: "bottle_juice", target: "cup_red", pour: true}}
  - {scene: "t2", instruction: "juice into the - sorry, water into the bowl", category: "correction", expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: "kitchen", instruction: "pour the coffee from the - uh - from the red mug into the small bowl", category: "correction", expect: {kind: "task", source: "mug_red", target: "bowl_small", pour: true}}
  - {scene: "t2", instruction: "pour the milk into the - uh -", category: "correction", expect: {kind: "unsupported"}}
  - {scene: "t2", instruction: "pour the milk into the orange cup, actually no, the bowl's better", category: "correction", expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: "kitchen", instruction: "pour the milk into the small bowl, no wait, the mixing bowl is better", category: "correction", expect: {kind: "task", source: "pitcher_1", target: "bowl_big", pour: true}}
  - {scene: "default", instruction: "pour the water into the red cup, or actually, the green bowl would be better", category: "correction", expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  - {scene: "t3", instruction: "put the eggs in the red cup, no, sorry, the big bowl's safer", category: "correction", expect: {kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}}
  - {scene: "t2", instruction: "pour the water into the bowl, or rather, the white cup's fine", category: "correction", expect: {kind: "task", source: "cup_A", target: "cup_D", pour: true}}
  # Issue 23, round 6: "the other way round" said together with the task in full: the words in full say it
  - {scene: t2, instruction: "pour the bowl into the white cup, no, the other way round, the white cup into the bowl", category: correction, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: kitchen, instruction: "pour the measuring cup into the red mug - no wait, vice versa, the red mug into the measuring cup", category: correction, expect: {kind: task, source: mug_red, target: cup_measure, pour: true}}
  # Issue 23, round 7: a correction that does not say which phrase it replaces, no more like the source than the
  # target, where both readings are tasks: ask which (main's code took the target, the phrase said last)
  - {scene: drinks, instruction: "pour the bottle of milk into the yellow mug, no sorry, the blue jug", category: correction, expect: {kind: clarify, candidates: [jug_water, mug_empty, bottle_milk]}}
  - {scene: bar, instruction: "pour the green mug into the white bowl, no, the pitcher", category: correction, expect: {kind: clarify, candidates: [pitcher_water, bowl_white, mug_tea]}}
  - {scene: kitchen, instruction: "pour the red mug into the big bowl, um no, the pitcher", category: correction, expect: {kind: clarify, candidates: [pitcher_1, bowl_big, mug_red]}}
  - {scene: picnic, instruction: "pour the red mug into the white bowl - wait, the flask", category: correction, expect: {kind: clarify, candidates: [flask_tea, bowl_wide, mug_coffee]}}
  - {scene: picnic, instruction: "tip the flask into the blue bowl, er, I meant the jug", category: correction, expect: {kind: clarify, candidates: [jug_milk, bowl_blue, flask_tea]}}
  # ... and where the other reading is no task (the white cup is empty) or the correction is like one phrase, no question
  - {scene: drinks, instruction: "pour the bottle of milk into the yellow mug, no sorry, the white cup", category: correction, expect: {kind: task, source: bottle_milk, target: cup_empty, pour: true}}
  - {scene: bar, instruction: "pour the green mug into the white bowl, no, the red one", category: correction, expect: {kind: task, source: mug_tea, target: bowl_red, pour: true}}
  # Issue 23, round 8: two phrases of one source one after the other ("the short glass, the juice I mean"): one object
  # said twice, or the later one (with "I mean" / "sorry" after it) correcting; two things named so: ask (written by
  # hand; main refused the first five, acted on both phrases of the next three and poured both of the last)
  - {scene: drinks, instruction: "pour the short glass, the juice I mean, into the yellow mug", category: correction, expect: {kind: task, source: glass_short, target: mug_empty, pour: true}}
  - {scene: drinks, instruction: "the blue jug, the water, could you tip it into the yellow mug", category: correction, expect: {kind: task, source: jug_water, target: mug_empty, pour: true}}
  - {scene: kitchen, instruction: "pour the pitcher, the milk, into the big bowl", category: correction, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}}
  - {scene: bar, instruction: "pour the green mug - the tea I mean - into the red bowl", category: correction, expect: {kind: task, source: mug_tea, target: bowl_red, pour: true}}
  - {scene: default, instruction: "my juice, the bottle, could you pour it into the green bowl", category: correction, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: drinks, instruction: "pour the tall glass, the juice I mean, into the yellow mug", category: correction, expect: {kind: task, source: glass_short, target: mug_empty, pour: true}}
  - {scene: kitchen, instruction: "tip the red mug, the milk sorry, into the measuring cup", category: correction, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: fruit, instruction: "put the orange, the apple I mean, in the bowl", category: correction, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {scene: drinks, instruction: "pour the tall glass, the green teacup, into the yellow mug", category: correction, expect: {kind: clarify, candidates: [glass_tall, cup_tea]}}
  # Issue 23, round 8: "X, Y I mean" where the pour goes (the later one, when the two cannot be one object) and a topic
  # said twice before its pronoun (written by hand; main refused "one target per task" or asked about the source)
  - {scene: kitchen, instruction: "pour the pitcher into the big bowl, the measuring cup I mean", category: correction, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: kitchen, instruction: "pour the pitcher into the big bowl, the small one I mean", category: correction, expect: {kind: task, source: pitcher_1, target: bowl_small, pour: true}}
  - {scene: bar, instruction: "put the lemon in the white bowl, the red one I mean", category: correction, expect: {kind: task, source: lemon_1, target: bowl_red, pour: false}}
  - {scene: drinks, instruction: "tip the tall glass into the white cup, the yellow mug I mean", category: correction, expect: {kind: task, source: glass_tall, target: mug_empty, pour: true}}
  - {scene: picnic, instruction: "pour the jug into the white bowl, the blue one I mean", category: correction, expect: {kind: task, source: jug_milk, target: bowl_blue, pour: true}}
  - {scene: default, instruction: "the bottle, the juice I mean, pour it into the green bowl", category: topic_first, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: picnic, instruction: "the jug, the milk I mean, tip it into the blue bowl", category: topic_first, expect: {kind: task, source: jug_milk, target: bowl_blue, pour: true}}
  - {scene: kitchen, instruction: "the white mug, the pitcher I mean, pour it into the measuring cup", category: topic_first, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: bar, instruction: "the pitcher, the water I mean, tip it into the red bowl", category: topic_first, expect: {kind: task, source: pitcher_water, target: bowl_red, pour: true}}
  - {scene: kitchen, instruction: "pour the red mug, the one with coffee, into the big bowl", category: correction, expect: {kind: task, source: mug_red, target: bowl_big, pour: true}}
  - {scene: kitchen, instruction: "the pitcher, the red mug, pour them into the big bowl", category: topic_first, expect: {kind: task, sources: [pitcher_1, mug_red], target: bowl_big, pour: true}}
  # Round 9: a marker at the end, after what a correction before it named, is an apology (main: breaks off)
  - {scene: default, instruction: "pour the water into the red cup, no, the green bowl, my mistake", category: correction, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {scene: default, instruction: "pour the juice into the green bowl - sorry, the red cup, my bad", category: correction, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the small bowl, no wait, the mixing bowl, my mistake", category: correction, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}}
  - {scene: drinks, instruction: "pour the tea into the yellow mug, actually no, the white cup, my mistake", category: correction, expect: {kind: task, source: cup_tea, target: cup_empty, pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the small bowl, my mistake", category: correction, expect: {kind: unsupported}}
