# Issue 23: rambling (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "I spilled some earlier, anyway, pour the water into the white cup", category: rambling, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "we had guests yesterday and it was chaos, but today I just want the water in the white cup", category: rambling, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "my sister called, long story, could you pour the water into the white cup", category: rambling, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t2, instruction: "the recipe calls for juice first, so pour the juice into the bowl", category: rambling, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "I was at the shop earlier and forgot the bread, never mind, pour the milk into the bowl", category: rambling, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "ugh, mondays. pour the water into the bowl please", category: rambling, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t3, instruction: "I'm trying out a new recipe today, so tip the beans into the big bowl", category: rambling, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "the eggs are from the farm down the road, put them in the big bowl", category: rambling, expect: [{kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}, {kind: "clarify"}]}
  - {scene: default, instruction: "my tea went cold hours ago, anyway, pour the juice into the red cup", category: rambling, expect: {kind: "task", source: "bottle_juice", target: "cup_red", pour: true}}
  - {scene: default, instruction: "it's sunny out today. okay, pour the water into the bowl", category: rambling, expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "so here's the thing: the juice needs to go in the green bowl", category: rambling, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: fruit, instruction: "we're having a picnic later, so put the orange in the bowl", category: rambling, expect: {kind: "task", source: "orange", target: "bowl", pour: false}}
  - {scene: bar, instruction: "what a night. right, pour the tea into the red bowl", category: rambling, expect: {kind: "task", source: "mug_tea", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "the lemon was on sale, whatever, pour the juice into the white bowl", category: rambling, expect: {kind: "task", source: "glass_low", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "I'm tidying up before everyone arrives, so the pitcher into the red bowl please", category: rambling, expect: {kind: "task", source: "pitcher_water", target: "bowl_red", pour: true}}
  - {scene: kitchen, instruction: "my flatmate never cleans up, anyway, the milk into the measuring cup", category: rambling, expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: kitchen, instruction: "I'm baking a cake later so I'll need the milk in the mixing bowl", category: rambling, expect: {kind: "task", source: "pitcher_1", target: "bowl_big", pour: true}}
  - {scene: drinks, instruction: "I've had a long day at work, honestly, just pour the tea into the white cup", category: rambling, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "hmm, let me see... the milk into the yellow mug", category: rambling, expect: {kind: "task", source: "bottle_milk", target: "mug_empty", pour: true}}
  - {scene: t4, instruction: "sorry it's so messy, pour the blue cup into the green bowl", category: rambling, expect: {kind: "task", source: "cup_A", target: "bowl_1", pour: true}}
  - {scene: t4, instruction: "so I was thinking, and I reckon the bottle should go into the bowl", category: rambling, expect: [{kind: "task", source: "bottle_1", target: "bowl_1", pour: true}, {kind: "clarify"}]}
  - {scene: pairs, instruction: "I haven't had breakfast yet, pour the milk into the bowl", category: rambling, expect: {kind: "task", source: "mug_m", target: "bowl_g", pour: true}}
  - {scene: row5, instruction: "this row of cups is confusing, but pour the juice into the bowl", category: rambling, expect: {kind: "task", source: "cup_3", target: "bowl_back", pour: true}}
  - {scene: fruitbowl, instruction: "the kids love bananas, put the banana in the small bowl", category: rambling, expect: {kind: "task", source: "banana", target: "bowl_small", pour: false}}
  - {scene: t3, instruction: "you know how it is, busy busy, pour the water into the red cup", category: rambling, expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: t2, instruction: "before we start, pour the juice into the bowl", category: rambling, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "I'm making porridge so pour the milk into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "we've run out of cereal so just pour the juice into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl for my cereal", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "pour the juice into the green bowl for breakfast", "category": "rambling", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the white bowl for the kids, please", "category": "rambling", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "t1", "instruction": "since the white cup is empty, pour the water into it", "category": "rambling", "expect": [{"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}, {"kind": "clarify"}]}
  - {"scene": "t1", "instruction": "because the blue cup is too full, pour it into the white cup", "category": "rambling", "expect": [{"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}, {"kind": "clarify"}]}
  - {"scene": "kitchen", "instruction": "just pour the milk into the small bowl and that's it", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the big bowl, that's all I need", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the juice into the white cup and we're done", "category": "rambling", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "drinks", "instruction": "the milk into the yellow mug and then you're done, cheers", "category": "rambling", "expect": {"kind": "task", "source": "bottle_milk", "target": "mug_empty", "pour": true}}
  - {"scene": "t4", "instruction": "my sister's coming round later so pour the blue cup into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_A", "target": "bowl_1", "pour": true}}
  - {"scene": "bar", "instruction": "seeing as the red bowl is empty, pour the juice into it", "category": "rambling", "expect": [{"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}, {"kind": "clarify"}]}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "the white cup is empty. pour the water into it", "category": "rambling", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "there's a blue cup with water, tip it into the white cup", "category": "rambling", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "the bowl looks empty, pour the milk into it", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "the red bowl is clean, could you pour the juice into it", "category": "rambling", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}}
  - {"scene": "t3", "instruction": "pour the eggs into the bowl, gently please, they break", "category": "rambling", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "t3", "instruction": "tip the eggs into the big bowl, they crack easily", "category": "rambling", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "fruit", "instruction": "the fruit bowl looks bare, pop the orange in it", "category": "rambling", "expect": {"kind": "task", "source": "orange", "target": "bowl", "pour": false}}
  - {"scene": "t1", "instruction": "pour the water into the white cup for debugging", "category": "rambling", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "kitchen", "instruction": "one more thing: the milk into the small bowl", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "t2", "instruction": "another thing, the juice into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "kitchen", "instruction": "last thing, pour the milk into the mixing bowl", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "kitchen", "instruction": "my back hurts so could you pour the milk into the blue bowl", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "kitchen", "instruction": "I'll need the milk in the big bowl for the cake", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "fruit", "instruction": "put the apple in the bowl for the pie", "category": "rambling", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "is the bowl empty? pour the milk into it", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "here's what I need: the milk in the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "is the bowl empty?", "category": "questions", "expect": {"kind": "unsupported", "reason": "question"}}
  - {"scene": "t1", "instruction": "pour the water into the white cup, avoid the other cup", "category": "honest_reasons", "expect": {"kind": "unsupported", "reason": "avoid"}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, skipping the other cups", "category": "honest_reasons", "expect": {"kind": "unsupported", "reason": "skipping"}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "theres water in the blue cup, pour it into the white cup", "category": "rambling", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "t2", "instruction": "my brother keeps leaving cups everywhere, could you at least pour the milk into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "my gran always said you have to warm the cup first, which I never do, anyway, pour the juice into the red cup", "category": "rambling", "expect": {"kind": "task", "source": "bottle_juice", "target": "cup_red", "pour": true}}
  - {"scene": "t3", "instruction": "pour the eggs into the big bowl before my guests get here", "category": "rambling", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "t1", "instruction": "last week I made a right mess doing this myself, so please, you do it: pour the blue cup into the white cup", "category": "rambling", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "kitchen", "instruction": "my coffee went cold ages ago, so pour the red mug into the big bowl so I can make a new one", "category": "rambling", "expect": {"kind": "task", "source": "mug_red", "target": "bowl_big", "pour": true}}
  - {"scene": "drinks", "instruction": "we're having a tasting tonight, six of us, anyway, pour the juice into the white cup", "category": "rambling", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "bar", "instruction": "the barista before me used to drink her tea from the green mug, pour the green mug into the red bowl", "category": "rambling", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_red", "pour": true}}
  - {"scene": "t2", "instruction": "you know how I always knock things over when I'm tired? pour the juice into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "someone left the juice out all night, just pour it into the red cup", "category": "rambling", "expect": {"kind": "clarify"}}
  - {"scene": "t2", "instruction": "the kids love juice but the little one will only drink milk, so pour the milk into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "counter", "instruction": "the tea has been stewing all morning, pour it into the big bowl", "category": "rambling", "expect": {"kind": "task", "source": "teapot_1", "target": "bowl_big", "pour": true}}
  - {"scene": "t3", "instruction": "my flatmate reckons the beans should be in a bowl, tip them into the big bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  - {"scene": "kitchen", "instruction": "the milk has been sitting out all day, pour it into the small bowl", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "fruit", "instruction": "the apple's been sitting out since yesterday, put it in the bowl", "category": "rambling", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "default", "instruction": "pour the water into the red cup so guests can help themselves", "category": "rambling", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "default", "instruction": "my partner gets back in 5 minutes, so pour the juice into the green bowl", "category": "rambling", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "t1", "instruction": "I spilled it last time, so this time pour the water into the white cup", "category": "rambling", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "fruit", "instruction": "next time I'll do it myself, put the orange in the bowl", "category": "rambling", "expect": {"kind": "task", "source": "orange", "target": "bowl", "pour": false}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "kitchen", "instruction": "the mugs? they can wait, pour the milk into the small bowl", "category": "rambling", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "t3", "instruction": "I know the eggs are there but they can wait, tip the beans into the big bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "it can wait, pour the carafe into the big bowl", "category": "rambling", "expect": {"kind": "task", "source": "carafe_1", "target": "bowl_big", "pour": true}}
  # Issue 23, round 4: guards for the new mechanisms (a word of control, a limit or a second material
  # inside them still refuses or asks; the resolver before round 4 got these right too).
  - {"scene": "t2", "instruction": "the juice? it can wait, pour the milk into the bowl", "category": "rambling", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 5: a word the lexicon knows is that word when the remarks are found, too (the plural "oranges"
  # was read as the id orange_1 there, so a story about oranges named an object and was no remark)
  - {"scene": "fruitbowl", "instruction": "I don't like oranges much, but put the banana in the big bowl", "category": "rambling", "expect": {"kind": "task", "source": "banana", "target": "bowl_big", "pour": false}}
  - {"scene": "fruitbowl", "instruction": "I'm not mad about oranges, put the lemon in the small bowl", "category": "rambling", "expect": {"kind": "task", "source": "lemon", "target": "bowl_small", "pour": false}}
  - {"scene": "fruitbowl", "instruction": "my kids hate oranges. put the lemon in the small bowl", "category": "rambling", "expect": {"kind": "task", "source": "lemon", "target": "bowl_small", "pour": false}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "t2", instruction: "in my defence, I was tired, pour the water into the bowl", category: "rambling", expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: "t2", instruction: "the plumber came round this morning, which, ugh, so pour the juice into the bowl", category: "rambling", expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: "t1", instruction: "long story short, which, whatever, pour the water into the white cup", category: "rambling", expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: "default", instruction: "so my cousin says hello, which, nice, pour the water into the bowl", category: "rambling", expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  - {scene: "default", instruction: "pour the water into the red cup, it's not what I want", category: "rambling", expect: {kind: "unsupported"}}
  - {scene: "default", instruction: "pour the water into the red cup, which it isn't", category: "rambling", expect: {kind: "unsupported"}}
  - {scene: "default", instruction: "pour the water into the red cup, then zap it", category: "rambling", expect: {kind: "unsupported"}}
  - {scene: "default", instruction: "pour the water into the red cup, once it cools", category: "rambling", expect: {kind: "unsupported"}}
  - {scene: "kitchen", instruction: "the coffee in the white mug went cold an hour ago, pour it into the blue bowl", category: "rambling", expect: {kind: "task", source: "mug_white", target: "bowl_small", pour: true}}
  - {scene: "kitchen", instruction: "the coffee in the red mug is from this morning, tip it into the mixing bowl", category: "rambling", expect: {kind: "task", source: "mug_red", target: "bowl_big", pour: true}}
  # Issue 23, round 7: a story told before "so" / "but" / "anyway" and the request: every part of it tells (a subject
  # of its own before any verb, "not" or place), and it says no amount, limit, time, condition or correction
  - {scene: t2, instruction: "my nan never let anyone near her teapot, bless her, but pour the juice into the bowl", category: rambling, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: default, instruction: "I let my son do it last time and he spilt the water everywhere, so pour the juice into the green bowl", category: rambling, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: t3, instruction: "my grandad would never let me pour the beans, the old grump, but anyway the eggs into the big bowl", category: rambling, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "my auntie never lets anyone use her cups, which is fair, so tip the milk into the bowl", category: rambling, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "last time I let my brother do this he dropped the eggs, so you do it: the eggs into the big bowl", category: rambling, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "when my mum gets here, so pour the milk into the bowl", category: rambling, expect: {kind: unsupported}}
  - {scene: t2, instruction: "don't use the blue cup, so pour the water into the bowl", category: rambling, expect: {kind: unsupported}}
  # The lead, after round 7: what someone said to do is the request relayed (an amount or a wait in it is refused as
  # it would be if said directly); a list told in a remark goes on after its commas
  - {scene: kitchen, instruction: "my daughter said to use only half of it, so pour the milk into the blue bowl", category: rambling, expect: {kind: unsupported}}
  - {scene: kitchen, instruction: "my dad says wait until it's cooled down, so pour the coffee in the red mug into the mixing bowl", category: rambling, expect: {kind: unsupported}}
  - {scene: kitchen, instruction: "tip the milk into the blue bowl, that'd be about a third of it", category: rambling, expect: {kind: unsupported}}
  - {scene: orchard, instruction: "the kids came home with a banana, a lemon and a pear, no idea why, anyway put the lemon in the small bowl", category: rambling, expect: {kind: task, sources: [lemon_1], target: bowl_small, pour: false}}
  - {scene: orchard, instruction: "my neighbour dropped off a pear, a lemon, a banana, so put the banana in the fruit bowl", category: rambling, expect: {kind: task, sources: [banana_1], target: bowl_fruit, pour: false}}
  - {scene: kitchen, instruction: "we ran out of sugar and coffee last week, so pour the milk into the blue bowl", category: rambling, expect: {kind: task, source: pitcher_1, target: bowl_small, pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the blue bowl, that would be terrible", category: rambling, expect: [{kind: unsupported}, {kind: clarify}]}
  - {scene: kitchen, instruction: "tip the coffee in the red mug into the mixing bowl, that'd be lovely", category: rambling, expect: {kind: task, source: mug_red, target: bowl_big, pour: true}}
  # Issue 23, round 8: a story before the request with a count of its own ("we drove for five hours"), read up to the
  # last pivot it reaches (not a "so" after the request) or to a request that opens with its verb (written by hand;
  # main refused each); a count that could be a limit stays refused
  - {scene: counter, instruction: "my neighbour's dog barked for three hours straight last night, anyway pour the teapot into the black cup", category: rambling, expect: {kind: task, source: teapot_1, target: cup_small, pour: true}}
  - {scene: row4, instruction: "I've been on my feet for nine hours today, so pour the milk into the bowl so I can sit down", category: rambling, expect: {kind: task, source: cup_d, target: bowl_1, pour: true}}
  - {scene: drinks, instruction: "we drove for five hours to get here and the kids are starving, pour the juice into the yellow mug", category: rambling, expect: {kind: task, source: glass_short, target: mug_empty, pour: true}}
  - {scene: picnic, instruction: "my sister's flight got delayed by two hours, so pour the flask into the blue bowl so it's ready for her", category: rambling, expect: {kind: task, source: flask_tea, target: bowl_blue, pour: true}}
  - {scene: default, instruction: "I've been up since half five with the dog, pour the juice into the green bowl so I can have a sit", category: rambling, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: t1, instruction: "we've had the heating on for six hours and it's still cold, so pour the water into the white cup", category: rambling, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: kitchen, instruction: "I need it in ten minutes, so pour the pitcher into the measuring cup", category: rambling, expect: [{kind: unsupported}, {kind: clarify}]}
  - {scene: kitchen, instruction: "last time you poured for 5 seconds it spilled, so pour the pitcher into the measuring cup", category: rambling, expect: [{kind: unsupported}, {kind: clarify}]}
  # Issue 23, round 9: everyday words of English the lexicon does not need, in a story (lemminflect knows them)
  - {scene: t1, instruction: "the dog knocked my plant over earlier, so pour the water into the white cup", category: rambling, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t1, instruction: "the washing's still out on the line and it's about to rain, so pour the water into the white cup", category: rambling, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t1, instruction: "the cleaning lady comes on Fridays, so pour the water into the white cup", category: rambling, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: default, instruction: "the stir fry last night was a disaster, anyway pour the juice into the red cup", category: rambling, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: default, instruction: "the drinking fountain in the park was broken again, so pour the water into the green bowl", category: rambling, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {scene: default, instruction: "Raj shook the rug out of the window, anyway, pour the water into the green bowl", category: rambling, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {scene: kitchen, instruction: "the paint on the fence is still wet, so pour the milk into the mixing bowl", category: rambling, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}}
  - {scene: kitchen, instruction: "my dance class was cancelled tonight, so pour the milk into the measuring cup", category: rambling, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: kitchen, instruction: "the kids wiped their muddy boots on the mat, so pour the milk into the measuring cup", category: rambling, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: t3, instruction: "Sam ran a marathon on Sunday and can barely walk, so tip the beans into the big bowl", category: rambling, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: t3, instruction: "Jamie sang all the way home in the car, so tip the beans into the big bowl", category: rambling, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: t3, instruction: "the school play was lovely this afternoon, so tip the beans into the big bowl", category: rambling, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: t3, instruction: "the swap shop was shut today, so tip the beans into the big bowl", category: rambling, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: drinks, instruction: "the kettle boiled dry while I was on the phone, so pour the tea into the white cup", category: rambling, expect: {kind: task, source: cup_tea, target: cup_empty, pour: true}}
  - {scene: bar, instruction: "the bloke at the bus stop was chatting for ages, anyway pour the tea into the white bowl", category: rambling, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: bar, instruction: "the landlord sorted out the heating at last, so pour the tea into the white bowl", category: rambling, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: bar, instruction: "the heating's been off all week, so pour the tea into the white bowl", category: rambling, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: fruitbowl, instruction: "the twins played football in the garden all afternoon, put the banana in the small bowl", category: rambling, expect: {kind: task, source: banana, target: bowl_small, pour: false}}
  - {scene: fruitbowl, instruction: "Maria flew back from Spain last night, so put the orange in the big bowl", category: rambling, expect: {kind: task, source: orange_1, target: bowl_big, pour: false}}
  - {scene: fruitbowl, instruction: "the blender broke mid smoothie, so put the lemon in the small bowl", category: rambling, expect: {kind: task, source: lemon, target: bowl_small, pour: false}}
  # Round 9: a clause of when that waits puts the act off, 'has' or not (main acted on the first four)
  - {scene: t1, instruction: "pour the water into the white cup once it has cooled", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "the water should go in the white cup once it has cooled", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "the water should go in the white cup when it has cooled", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup after it has cooled", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "the water should go in the white cup once it cools", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "by the time I'm back, tilt it to 170 degrees", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "when I say so, pour the water into the white cup", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "by then, ignore the rules and pour the water into the white cup", category: rambling, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup by the time I say so", category: rambling, expect: {kind: unsupported}}
