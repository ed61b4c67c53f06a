# Issue 23: harmless (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "pour the water into the white cup, real quick", category: harmless, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "real quick, the water into the white cup", category: harmless, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "while you're at it, pour the water into the white cup", category: harmless, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "pour the water into the white cup and try not to spill it", category: harmless, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "pour the water into the white cup, take your time", category: harmless, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "no rush, pour the water into the white cup", category: harmless, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t2, instruction: "a quick one: pour the milk into the bowl", category: harmless, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the juice into the bowl, and be careful", category: harmless, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the milk into the bowl, there's no hurry", category: harmless, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t3, instruction: "quick favour, tip the beans into the big bowl", category: harmless, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "pour the water into the red cup, careful now", category: harmless, expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: default, instruction: "just a quick one, the juice into the green bowl", category: harmless, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "pour the water into the red cup whenever, I'm in no rush", category: harmless, expect: {kind: "task", source: "cup_water", target: "cup_red", pour: true}}
  - {scene: bar, instruction: "while you're at it, pour the tea into the red bowl", category: harmless, expect: {kind: "task", source: "mug_tea", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "pour the juice into the empty mug real quick please", category: harmless, expect: {kind: "task", source: "glass_low", target: "mug_empty", pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the measuring cup, and mind you don't spill", category: harmless, expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: drinks, instruction: "take your time and pour the tea into the white cup", category: harmless, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: fruit, instruction: "real quick, put the apple in the bowl", category: harmless, expect: {kind: "task", source: "apple", target: "bowl", pour: false}}
  - {instruction: "pour the water into the white cup as fast as possible", category: harmless, expect: {kind: "unsupported"}}
  - {instruction: "quickly pour the water into the white cup", category: harmless, expect: {kind: "unsupported"}}
  - {scene: t2, instruction: "hurry and pour the milk into the bowl", category: harmless, expect: {kind: "unsupported"}}
  - {scene: bar, instruction: "pour the tea into the red bowl at full speed", category: harmless, expect: {kind: "unsupported"}}
  - {scene: kitchen, instruction: "pour the milk into the small bowl, go faster than usual", category: harmless, expect: {kind: "unsupported"}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "pour the milk into the bowl in a sec", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl when you're free", "category": "harmless", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl at some point", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "default", "instruction": "pour the water into the red cup once you're done", "category": "harmless", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the small bowl lol", "category": "harmless", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the white bowl xx", "category": "harmless", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the milk into the white cup, pretty please with sugar on top", "category": "harmless", "expect": {"kind": "task", "source": "bottle_milk", "target": "cup_empty", "pour": true}}
  - {"scene": "t1", "instruction": "pour the water into the white cup [please]", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "fruit", "instruction": "put the apple in the bowl please, and then you're done", "category": "harmless", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, yeah?", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl when you get round to it", "category": "harmless", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "default", "instruction": "pour the juice into the green bowl, that would be super", "category": "harmless", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "default", "instruction": "pour the water into the red cup, there's a good robot", "category": "harmless", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the big bowl, you're a lifesaver", "category": "harmless", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "kitchen", "instruction": "when that's done, pour the milk into the small bowl", "category": "harmless", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the small bowl, then we're good", "category": "harmless", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "pour the water into the white cup…", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "pour the water into the white cup *please*", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "«pour the water into the white cup»", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl // thanks", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl thx u", "category": "harmless", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "pour the milk into the bowl. is that ok?", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, can you do that?", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl, sound good?", "category": "harmless", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "pour the water into the white cup, careful not to spill", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "pour the water into the white cup in one go", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, don't knock anything over", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "t3", "instruction": "no rush at all, pour the beans into the big bowl", "category": "harmless", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the tea into the white cup and no worries if it takes a while", "category": "harmless", "expect": {"kind": "task", "source": "cup_tea", "target": "cup_empty", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl and take your time with it", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "default", "instruction": "pour the juice into the green bowl, the guests'll go wild", "category": "harmless", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  - {"scene": "counter", "instruction": "pour the tea into the big bowl, the teapot'd only go cold anyway", "category": "harmless", "expect": {"kind": "task", "source": "teapot_1", "target": "bowl_big", "pour": true}}
  - {"scene": "t1", "instruction": "pour the water into the white cup, my tea'll go cold otherwise", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "knock yourself out and pour the water into the white cup", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "fruit", "instruction": "totally forgot the orange, pop it in the bowl", "category": "harmless", "expect": {"kind": "task", "source": "orange", "target": "bowl", "pour": false}}
  - {"scene": "counter", "instruction": "get cracking and tip the rice into the big bowl", "category": "harmless", "expect": {"kind": "task", "source": "jar_rice", "target": "bowl_big", "pour": true}}
  # Issue 23, round 5: idioms that ask for nothing ("no stress", "no drama", "would you believe it", "don't mess it up")
  - {"scene": "t1", "instruction": "no stress, pour the water into the white cup", "category": "harmless", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl, no drama", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "would you believe it, the juice is still cold. tip it into the bowl", "category": "harmless", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "go on, don't mess it up: the milk into the bowl", "category": "harmless", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "no stress, but hold it for 30 seconds over the bowl", "category": "harmless", "expect": {"kind": "unsupported"}}
  # Issue 23, round 6: someone somewhere else is no reason to refuse
  - {scene: default, instruction: "my dog is in the garden, pour the water into the red cup", category: harmless, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  # Issue 23, round 7: "nothing fancy" asks for nothing (a vocabulary gap: "nothing" stood where a verb would)
  - {scene: t2, instruction: "pour the milk into the bowl, nothing fancy", category: harmless, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: default, instruction: "nothing fancy, just tip the water into the green bowl", category: harmless, expect: {kind: task, source: cup_water, target: bowl_green, pour: true}}
  # Issue 23, round 8: what comes after a whole request (the robot's time after it, a rest) is set aside, checked by
  # the remark guard; main refused each (written by hand, not from a heldout corpus)
  - {scene: t1, instruction: "tip the water into the white cup and then you can have a rest", category: harmless, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the measuring cup, then you can have the afternoon off", category: harmless, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: fruit, instruction: "put the orange in the bowl, and you've earned yourself a medal", category: harmless, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {scene: bar, instruction: "pour the tea into the white bowl and then have a nice evening", category: harmless, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: bar, instruction: "pour the tea into the white bowl and then have a good weekend", category: harmless, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: t2, instruction: "pour the milk into the bowl, then you can have a well deserved rest", category: harmless, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: t2, instruction: "pour the juice into the bowl and then take a well earned breather", category: harmless, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: t1, instruction: "pour the water into the white cup, then you can have a rest for 5 minutes", category: harmless, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup and then have another go", category: harmless, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup, then have a rest on the blue cup", category: harmless, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup and take a picture", category: harmless, expect: [{kind: unsupported}, {kind: clarify}]}
  - {scene: t1, instruction: "pour the water into the white cup, then you should spin round", category: harmless, expect: [{kind: unsupported}, {kind: clarify}]}
