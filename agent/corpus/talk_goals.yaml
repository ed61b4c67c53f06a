# Issue 23: goals (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "I want the water to end up in the white cup please", category: goals, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "the white cup needs filling with water", category: goals, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "the water should be in the white cup", category: goals, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "the white cup needs to be filled with water", category: goals, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t2, instruction: "the bowl needs the milk", category: goals, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "I'd like the juice to end up in the bowl", category: goals, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "the water has to go in the bowl", category: goals, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "the bowl needs filling with juice", category: goals, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t3, instruction: "I want the beans to go into the big bowl", category: goals, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "the red cup should end up with the water in it", category: goals, expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: t3, instruction: "the eggs need to be put in the big bowl", category: goals, expect: {kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}}
  - {scene: default, instruction: "the green bowl needs some juice", category: goals, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "I'd like the red cup to have the water in it", category: goals, expect: {kind: "task", source: "cup_water", target: "cup_red", pour: true}}
  - {scene: default, instruction: "the water needs pouring into the red cup", category: goals, expect: {kind: "task", source: "cup_water", target: "cup_red", pour: true}}
  - {scene: fruit, instruction: "the apple should go in the bowl", category: goals, expect: {kind: "task", source: "apple", target: "bowl", pour: false}}
  - {scene: fruit, instruction: "I want the orange to end up in the bowl", category: goals, expect: {kind: "task", source: "orange", target: "bowl", pour: false}}
  - {scene: bar, instruction: "the red bowl needs filling with tea", category: goals, expect: {kind: "task", source: "mug_tea", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "I'd like the water to end up in the tall glass", category: goals, expect: {kind: "clarify", candidates: [glass_wide, pitcher_water]}}
  - {scene: bar, instruction: "the juice should be poured into the empty mug", category: goals, expect: {kind: "task", source: "glass_low", target: "mug_empty", pour: true}}
  - {scene: kitchen, instruction: "the measuring cup needs some milk", category: goals, expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: kitchen, instruction: "what I want is the milk in the mixing bowl", category: goals, expect: {kind: "task", source: "pitcher_1", target: "bowl_big", pour: true}}
  - {scene: drinks, instruction: "the white cup needs filling with tea", category: goals, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "the milk needs to end up in the yellow mug", category: goals, expect: {kind: "task", source: "bottle_milk", target: "mug_empty", pour: true}}
  - {scene: t4, instruction: "the green bowl should get the water from the blue cup", category: goals, expect: {kind: "task", source: "cup_A", target: "bowl_1", pour: true}}
  - {scene: t4, instruction: "I want the green bottle emptied into the bowl", category: goals, expect: {kind: "task", source: "bottle_1", target: "bowl_1", pour: true}}
  - {scene: pairs, instruction: "the bowl needs the milk in it", category: goals, expect: {kind: "task", source: "mug_m", target: "bowl_g", pour: true}}
  - {scene: row4, instruction: "the bowl needs filling with milk", category: goals, expect: {kind: "task", source: "cup_d", target: "bowl_1", pour: true}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "make it so that the white cup has the water", "category": "goals", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "make sure the bowl has the milk in it", "category": "goals", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "what I'd like is for the juice to go in the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "let's have the milk in the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "I'm after the juice in the bowl, please", "category": "goals", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t4", "instruction": "I'd like the water from the green bottle to end up in the bowl", "category": "goals", "expect": {"kind": "task", "source": "bottle_1", "target": "bowl_1", "pour": true}}
  - {"scene": "t4", "instruction": "the water in the blue cup should go into the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_A", "target": "bowl_1", "pour": true}}
  - {"scene": "t4", "instruction": "the water from the bottle goes in the green bowl", "category": "goals", "expect": {"kind": "task", "source": "bottle_1", "target": "bowl_1", "pour": true}}
  - {"scene": "kitchen", "instruction": "the blue bowl, that's where the milk goes", "category": "goals", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "kitchen", "instruction": "the mixing bowl is where the milk should go", "category": "goals", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "bar", "instruction": "the white bowl — that's where the tea goes", "category": "goals", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "t2", "instruction": "I want the cup that has milk in the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "kitchen", "instruction": "the pitcher with milk goes into the mixing bowl", "category": "goals", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "t2", "instruction": "the aim is to get the juice into the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t3", "instruction": "the beans need to go in the red cup", "category": "goals", "expect": {"kind": "task", "source": "cup_beans", "target": "cup_target", "pour": true}}
  - {"scene": "t2", "instruction": "the milk and the juice need to go in the bowl", "category": "goals", "expect": {"kind": "task", "sources": ["cup_D", "cup_C"], "unordered": true, "target": "bowl_T", "pour": true}}
  - {"scene": "t1", "instruction": "I'd like the white cup filled up with the water", "category": "goals", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "can we have the water in the white cup?", "category": "goals", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "fruit", "instruction": "I'd like the orange in the bowl, ta", "category": "goals", "expect": {"kind": "task", "source": "orange", "target": "bowl", "pour": false}}
  - {"scene": "fruitbowl", "instruction": "the lemon ought to go in the fruit bowl", "category": "goals", "expect": {"kind": "task", "source": "lemon", "target": "bowl_big", "pour": false}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "default", "instruction": "the green bowl could do with some juice", "category": "goals", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "t2", "instruction": "I fancy the juice in the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "pour me the juice into the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "get me the milk in the bowl, please", "category": "goals", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "can the juice be tipped into the bowl please", "category": "goals", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "let the milk go into the bowl", "category": "goals", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "fruit", "instruction": "the orange should really be in the bowl", "category": "goals", "expect": {"kind": "task", "source": "orange", "target": "bowl", "pour": false}}
  - {"scene": "t2", "instruction": "I want the juice and the milk combined in the bowl", "category": "goals", "expect": {"kind": "task", "sources": ["cup_C", "cup_D"], "target": "bowl_T", "pour": true}}
  - {"scene": "fruitbowl", "instruction": "let's have the lemon sitting in the white bowl", "category": "goals", "expect": {"kind": "task", "source": "lemon", "target": "bowl_small", "pour": false}}
  - {"scene": "default", "instruction": "ideally the juice ends up in the red cup", "category": "goals", "expect": {"kind": "task", "source": "bottle_juice", "target": "cup_red", "pour": true}}
  - {"scene": "drinks", "instruction": "I'd like the tea in the yellow mug instead", "category": "goals", "expect": {"kind": "task", "source": "cup_tea", "target": "mug_empty", "pour": true}}
  - {"scene": "t1", "instruction": "the water should definitely go in the white cup", "category": "goals", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "default", "instruction": "the juice is supposed to go in the green bowl", "category": "goals", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "kitchen", "instruction": "the small bowl's meant to have the milk in it", "category": "goals", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "counter", "instruction": "the rice ought to end up in the big bowl", "category": "goals", "expect": {"kind": "task", "source": "jar_rice", "target": "bowl_big", "pour": true}}
  - {"scene": "bar", "instruction": "the lemon's supposed to be in the red bowl", "category": "goals", "expect": {"kind": "task", "source": "lemon_1", "target": "bowl_red", "pour": false}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "default", "instruction": "the thing is the juice goes in the green bowl", "category": "goals", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "t3", "instruction": "what has to happen is the eggs go into the big bowl", "category": "goals", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "kitchen", "instruction": "what we need is the milk in the small bowl", "category": "goals", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "t2", instruction: "the bowl gets the juice", category: "goals", expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: "kitchen", instruction: "ideally the measuring cup gets the milk", category: "goals", expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: "t3", instruction: "the red cup should be full of water", category: "goals", expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: "default", instruction: "the red cup ends up with the juice in it, please", category: "goals", expect: {kind: "task", source: "bottle_juice", target: "cup_red", pour: true}}
  - {scene: "kitchen", instruction: "the small bowl wants filling from the pitcher", category: "goals", expect: {kind: "task", source: "pitcher_1", target: "bowl_small", pour: true}}
  # Issue 23, round 6: what is wanted said first, then "is what I want" / "'s what I need"
  - {scene: t2, instruction: "the milk in the bowl is what I want", category: goals, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: default, instruction: "the juice in the red cup is what I'd like", category: goals, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: kitchen, instruction: "coffee in the measuring cup, that's what I need", category: goals, expect: {kind: clarify, candidates: [mug_red, mug_white]}}
  # Issue 23, round 7: a clause that opens by saying what is wanted ("my plan is", "step one is", "what I need right
  # now is") and then "is" says the request
  - {scene: t2, instruction: "what I need right now is the water in the bowl", category: goals, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "my plan is the milk into the bowl", category: goals, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "step one is the water into the bowl", category: goals, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {scene: default, instruction: "first thing is the juice into the green bowl, can you do that", category: goals, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: t3, instruction: "my main goal here is the eggs in the big bowl", category: goals, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "what I honestly want today is the juice in the bowl", category: goals, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "my plan is 2 cups into the bowl", category: goals, expect: {kind: unsupported}}
  # Issue 23, round 7: how good it would be, "if", a thing and where it would be: a wish that it be there
  - {scene: t2, instruction: "it'd be great if the milk ended up in the bowl", category: goals, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "it would be nice if the juice went into the bowl", category: goals, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "it would really help if the water was in the bowl", category: goals, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "I'd love it if the milk ended up in the bowl", category: goals, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "it'd be brilliant if the eggs were in the big bowl, thanks", category: goals, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "it'd be awful if the milk ended up in the bowl", category: goals, expect: {kind: unsupported}}
  - {scene: t2, instruction: "if you could pour the milk into the bowl that would be a disaster", category: filler, expect: {kind: unsupported}}
  # Issue 23, round 7: "is to be filled", "is to be in": as "should be" (a vocabulary gap)
  - {scene: t1, instruction: "the white cup is to be filled with water", category: goals, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t3, instruction: "the big bowl is to be filled with the eggs", category: goals, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "the milk is to be in the bowl", category: goals, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  # Issue 23, round 8: every "be" form of "go" with a word of where a thing stays ("should be sitting in", "is meant to
  # be going in"); a vessel "is for" contents is the vessel receiving them (written by hand; main refused or asked)
  - {scene: fruit, instruction: "the orange should be sitting in the bowl", category: goals, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {scene: kitchen, instruction: "the milk needs to be sitting in the measuring cup", category: goals, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: bar, instruction: "the lemon's supposed to be resting in the red bowl", category: goals, expect: {kind: task, source: lemon_1, target: bowl_red, pour: false}}
  - {scene: drinks, instruction: "the juice is meant to be going in the yellow mug", category: goals, expect: {kind: task, source: glass_short, target: mug_empty, pour: true}}
  - {scene: kitchen, instruction: "the measuring cup is for the milk", category: goals, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: default, instruction: "the green bowl is for the juice", category: goals, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: bar, instruction: "the white bowl's for the tea", category: goals, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: picnic, instruction: "the blue bowl is for the milk, ta", category: goals, expect: {kind: task, source: jug_milk, target: bowl_blue, pour: true}}
  - {scene: picnic, instruction: "the milk is for the blue bowl", category: goals, expect: [{kind: unsupported}, {kind: clarify}, {kind: task, source: jug_milk, target: bowl_blue, pour: true}]}
  # Round 9: a time by which it should be so is met by doing it now (main refused each)
  - {scene: t1, instruction: "the water should be in the white cup by the time I get back", category: goals, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: kitchen, instruction: "I want the milk in the measuring cup by lunchtime", category: goals, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: kitchen, instruction: "by now the milk should really be in the mixing bowl", category: goals, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}}
  - {scene: t3, instruction: "the beans need to be in the big bowl by tonight", category: goals, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: t3, instruction: "by the end of this the eggs should be in the big bowl", category: goals, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: drinks, instruction: "by the end of the day the tea should be in the white cup", category: goals, expect: {kind: task, source: cup_tea, target: cup_empty, pour: true}}
  - {scene: drinks, instruction: "the milk has to be in the yellow mug by the time the kids wake up", category: goals, expect: {kind: task, source: bottle_milk, target: mug_empty, pour: true}}
  - {scene: bar, instruction: "the tea needs to be in the white bowl by the time my mate gets here", category: goals, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: fruitbowl, instruction: "I'd like the banana in the small bowl by teatime", category: goals, expect: {kind: task, source: banana, target: bowl_small, pour: false}}
  # Round 9: a wish with nowhere of its own before a whole request is why it is asked (main asked or refused each)
  - {scene: drinks, instruction: "I'm parched, I need water. pour the jug into the yellow mug", category: goals, expect: {kind: task, source: jug_water, target: mug_empty, pour: true}}
  - {scene: drinks, instruction: "I need a drink, so pour the tea into the white cup", category: goals, expect: {kind: task, source: cup_tea, target: cup_empty, pour: true}}
  - {scene: t2, instruction: "the milk has to go, pour it into the bowl", category: goals, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: kitchen, instruction: "I want coffee. pour the red mug into the mixing bowl", category: goals, expect: {kind: task, source: mug_red, target: bowl_big, pour: true}}
  - {scene: default, instruction: "I need some juice, pour the bottle into the red cup", category: goals, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: t3, instruction: "the beans have got to go, tip them into the big bowl", category: goals, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: bar, instruction: "I fancy some tea, pour the green mug into the red bowl", category: goals, expect: {kind: task, source: mug_tea, target: bowl_red, pour: true}}
  - {scene: fruitbowl, instruction: "the banana has to go, put it in the small bowl", category: goals, expect: {kind: task, source: banana, target: bowl_small, pour: false}}
  # ... and a request that cannot give what was wished for is no such thing (main poured both on each)
  - {scene: drinks, instruction: "I want the juice. pour the milk into the yellow mug", category: goals, expect: {kind: unsupported}}
  - {scene: drinks, instruction: "I need the tea. pour the water from the jug into the yellow mug", category: goals, expect: {kind: unsupported}}
  - {scene: default, instruction: "I need water, pour the juice into the red cup", category: goals, expect: {kind: unsupported}}
  # Round 9: every passive 'to be poured' is one after 'is' / 'are' too (main refused each as two verbs)
  - {scene: t3, instruction: "the eggs are to be tipped into the big bowl", category: goals, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t3, instruction: "the beans are to be emptied into the big bowl", category: goals, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: t3, instruction: "the water is to be poured into the red cup", category: goals, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {scene: fruitbowl, instruction: "the banana is to be put in the small bowl", category: goals, expect: {kind: task, source: banana, target: bowl_small, pour: false}}
  - {scene: kitchen, instruction: "the milk is to be transferred into the measuring cup", category: goals, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: kitchen, instruction: "the milk is to be poured into the small bowl, slowly", category: goals, expect: {kind: task, source: pitcher_1, target: bowl_small, pour: true}}
  - {scene: kitchen, instruction: "the milk is to be poured onto my hand", category: goals, expect: {kind: unsupported}}
  - {scene: t1, instruction: "the water is to be poured into the white cup at 170 degrees", category: goals, expect: {kind: unsupported}}
