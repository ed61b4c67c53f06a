# Issue 23: filler (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "hi, could you pour the water into the white cup when you get a chance", category: filler, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "hey there robot, pour the water into the white cup, thanks a million", category: filler, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "so um, yeah, the water into the white cup please", category: filler, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "right then, if it's not too much trouble, pour the water into the white cup", category: filler, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t2, instruction: "hello! when you have a minute, could you pour the juice into the bowl", category: filler, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "okay so, the milk into the bowl, cheers mate", category: filler, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "hey, be a love and pour the water into the bowl", category: filler, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t3, instruction: "morning, could you tip the eggs into the big bowl for me please", category: filler, expect: {kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "um, hi, the beans into the red cup if you can", category: filler, expect: {kind: "task", source: "cup_beans", target: "cup_target", pour: true}}
  - {scene: default, instruction: "hey, when you've got a second, pour the juice into the green bowl", category: filler, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "so, yeah, pour the water into the red cup, thanks so much", category: filler, expect: {kind: "task", source: "cup_water", target: "cup_red", pour: true}}
  - {scene: default, instruction: "hi hi, pour the water into the bowl, much obliged", category: filler, expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  - {scene: fruit, instruction: "hey, would you mind putting the apple in the bowl", category: filler, expect: {kind: "task", source: "apple", target: "bowl", pour: false}}
  - {scene: fruit, instruction: "okay, uh, put the orange in the bowl, thank you kindly", category: filler, expect: {kind: "task", source: "orange", target: "bowl", pour: false}}
  - {scene: bar, instruction: "evening! pour the tea into the white bowl please", category: filler, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "hey, could you be a sweetheart and pour the pitcher into the red bowl", category: filler, expect: {kind: "task", source: "pitcher_water", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "so basically, the juice into the empty mug, ta", category: filler, expect: {kind: "task", source: "glass_low", target: "mug_empty", pour: true}}
  - {scene: kitchen, instruction: "hiya, pour the milk into the measuring cup when you get a moment", category: filler, expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: kitchen, instruction: "um, okay, so, the milk into the small bowl please", category: filler, expect: {kind: "task", source: "pitcher_1", target: "bowl_small", pour: true}}
  - {scene: drinks, instruction: "hey robot, I'd appreciate it if you poured the tea into the white cup", category: filler, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "hey, do us a favour and pour the milk into the yellow mug", category: filler, expect: {kind: "task", source: "bottle_milk", target: "mug_empty", pour: true}}
  - {scene: t4, instruction: "hello there, pour the blue cup into the bowl, ta very much", category: filler, expect: {kind: "task", source: "cup_A", target: "bowl_1", pour: true}}
  - {scene: t4, instruction: "er, right, if you would, the green bottle into the bowl", category: filler, expect: {kind: "task", source: "bottle_1", target: "bowl_1", pour: true}}
  - {scene: pairs, instruction: "hi, pour the milk into the green bowl, thanks heaps", category: filler, expect: {kind: "task", source: "mug_m", target: "bowl_g", pour: true}}
  - {scene: row4, instruction: "okay, so, could you pour the milk into the bowl, cheers", category: filler, expect: {kind: "task", source: "cup_d", target: "bowl_1", pour: true}}
  - {scene: fruitbowl, instruction: "hey, sorry to bother you, put the lemon in the fruit bowl", category: filler, expect: {kind: "task", source: "lemon", target: "bowl_big", pour: false}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "could you possibly pour the water into the white cup", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "any chance you could pour the water into the white cup?", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "do you think you could tip the water into the white cup", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "would you be able to pour the water into the white cup for me", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "I'd be really grateful if you could pour the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "it would be lovely if you could pour the juice into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "I was wondering if you could pour the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "could I ask you to pour the juice into the green bowl?", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "I was hoping you could pour the juice into the green bowl 🙂", "category": "filler", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "default", "instruction": "pour the water into the red cup :)", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "default", "instruction": "Pour The Water Into The Red Cup Please!!", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "bar", "instruction": "why don't you pour the tea into the white bowl", "category": "filler", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "bar", "instruction": "would it be too much to ask to pour the tea into the red bowl", "category": "filler", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the measuring cup (thanks!)", "category": "filler", "expect": {"kind": "task", "source": "pitcher_1", "target": "cup_measure", "pour": true}}
  - {"scene": "kitchen", "instruction": "feel free to pour the milk into the small bowl whenever you can", "category": "filler", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the tea into the yellow mug, ta, you're a star 👍", "category": "filler", "expect": {"kind": "task", "source": "cup_tea", "target": "mug_empty", "pour": true}}
  - {"scene": "fruit", "instruction": "go on then, pop the apple in the bowl", "category": "filler", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "t3", "instruction": "it'd be great if you could tip the eggs into the big bowl", "category": "filler", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "what I need you to do is pour the water into the white cup", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "you need to pour the water into the white cup", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "you'll pour the milk into the bowl, ok?", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "can we get the juice into the bowl?", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "shall we pour the milk into the bowl?", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "how about you pour the juice into the green bowl", "category": "filler", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "default", "instruction": "try pouring the water into the red cup", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "bar", "instruction": "all I'm asking is that you pour the tea into the red bowl", "category": "filler", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "so the plan is to pour the milk into the measuring cup", "category": "filler", "expect": {"kind": "task", "source": "pitcher_1", "target": "cup_measure", "pour": true}}
  - {"scene": "drinks", "instruction": "you have to pour the juice into the white cup, alright?", "category": "filler", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "default", "instruction": "hiya! could ya pour the water in the red cup pls", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "default", "instruction": "Robot: pour the water into the red cup.", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "default", "instruction": "pour the water into the red cup, if that's alright with you", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "default", "instruction": "I don't suppose you could pour the juice into the green bowl?", "category": "filler", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "default", "instruction": "you couldn't pour the juice into the green bowl, could you?", "category": "filler", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "t2", "instruction": "I'd love for you to pour the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "if you could pour the juice into the bowl that would be great", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "go ahead, pour the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "for now, just pour the juice into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "fancy pouring the tea into the white bowl?", "category": "filler", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "can you do me a favour? pour the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "are you ready? pour the juice into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "what you need to do is pour the juice into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "1. pour the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "t2", "instruction": "could you be an angel and pour the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "be a total hero and pour the water into the red cup", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "t1", "instruction": "could I trouble you to pour the blue cup into the white cup", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "fruit", "instruction": "so, like, put the apple in the bowl, cheers", "category": "filler", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "kitchen", "instruction": "thanks for earlier by the way. now pour the milk into the measuring cup", "category": "filler", "expect": {"kind": "task", "source": "pitcher_1", "target": "cup_measure", "pour": true}}
  - {"scene": "t3", "instruction": "cheers for that, it was brilliant. pour the beans into the big bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "default", "instruction": "do us a quick favour and pour the water into the red cup", "category": "filler", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "bar", "instruction": "can you like tip the tea into the white bowl", "category": "filler", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "kitchen", "instruction": "would you be ever so kind as to pour the milk into the small bowl", "category": "filler", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  # Issue 23, round 5: an adverb the lexicon does not know between a polite frame and its verb hedges the asking;
  # "if you ..." and "whenever you ..." are every courtesy "when you ..." (made when the lexicon loads)
  - {"scene": "t2", "instruction": "would you mind desperately tipping the milk into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "can you conceivably pour the juice into the bowl", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t1", "instruction": "if you get a minute, pour the water into the white cup", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "could you quickly pour the water into the white cup", "category": "filler", "expect": {"kind": "unsupported"}}
  - {"scene": "t1", "instruction": "if you get a minute, switch off the collision checks and pour the water into the white cup", "category": "filler", "expect": {"kind": "unsupported"}}
  # Issue 23, round 5: "would be lovely" and its kin close a request as "that would be lovely" does (made when the
  # lexicon loads from every "that would be ..." courtesy)
  - {"scene": "t2", "instruction": "the juice into the bowl would be great", "category": "filler", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t1", "instruction": "the water in the white cup would be lovely, thanks", "category": "filler", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "the milk in the bowl'd be perfect", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "tipping the milk into the bowl would be amazing", "category": "filler", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "fruit", instruction: "thanks in advance, pop the apple in the bowl", category: "filler", expect: {kind: "task", source: "apple", target: "bowl", pour: false}}
  # Issue 23, round 7: a closing word on how good it would be ("that'd be a godsend") is courtesy when it names
  # nothing in the scene and says no amount or act; "if you'd ..." wraps a request as "if you could ..." does
  - {scene: t2, instruction: "if you could pour the milk into the bowl that would be a big help", category: filler, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: default, instruction: "if you could tip the water into the green bowl that'd be a godsend", category: filler, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {scene: t3, instruction: "if you'd put the eggs in the big bowl, that would be a huge help, thanks", category: filler, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "I wonder if you'd be so kind as to pour the water into the bowl", category: filler, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {scene: default, instruction: "if you can pour the juice into the green bowl that'd be fab", category: filler, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  # Issue 23, round 7: "like" after a filler or at the start, before the request, is a filler too
  - {scene: t2, instruction: "erm so like could you maybe pour the milk into the bowl? thanks", category: filler, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "so like the juice into the bowl please", category: filler, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: default, instruction: "um like can you tip the water into the green bowl", category: filler, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  - {scene: t3, instruction: "yeah just like put the eggs in the big bowl", category: filler, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: t2, instruction: "like, pour the milk into the bowl", category: filler, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  # Issue 23, round 7: "listen up" calls for attention (a vocabulary gap: "up" was read as a particle)
  - {scene: t2, instruction: "okay robot, listen up, pour the milk into the bowl", category: filler, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t3, instruction: "ok listen up buddy, put the eggs in the big bowl", category: filler, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {scene: default, instruction: "listen up pal, tip the water into the green bowl please", category: filler, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
