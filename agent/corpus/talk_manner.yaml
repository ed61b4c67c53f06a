# Issue 23: manner (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "pour the water into the white cup slowly", category: manner, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "slowly pour the water into the white cup", category: manner, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "gently pour the water into the white cup please", category: manner, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {instruction: "pour the water into the white cup nice and gently", category: manner, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true}}
  - {scene: t2, instruction: "pour the milk into the bowl slowly please", category: manner, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "gently tip the juice into the bowl", category: manner, expect: {kind: "task", source: "cup_C", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the water into the bowl, slowly", category: manner, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t3, instruction: "slowly and carefully pour the water into the red cup", category: manner, expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: t3, instruction: "tip the beans into the big bowl gently", category: manner, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: default, instruction: "pour the juice into the green bowl, nice and slow", category: manner, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "pour the water slowly into the red cup", category: manner, expect: {kind: "task", source: "cup_water", target: "cup_red", pour: true}}
  - {scene: fruit, instruction: "put the orange in the bowl gently", category: manner, expect: {kind: "task", source: "orange", target: "bowl", pour: false}}
  - {scene: bar, instruction: "pour the tea into the white bowl very slowly", category: manner, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "gently pour the pitcher into the red bowl", category: manner, expect: {kind: "task", source: "pitcher_water", target: "bowl_red", pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the measuring cup slowly and gently", category: manner, expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: drinks, instruction: "slowly pour the tea into the white cup", category: manner, expect: {kind: "task", source: "cup_tea", target: "cup_empty", pour: true}}
  - {scene: t4, instruction: "pour the blue cup into the bowl gently", category: manner, expect: {kind: "task", source: "cup_A", target: "bowl_1", pour: true}}
  - {scene: pairs, instruction: "pour the milk into the bowl, gently does it", category: manner, expect: [{kind: "task", source: "mug_m", target: "bowl_g", pour: true}, {kind: "clarify"}]}
  - {scene: row4, instruction: "pour the milk slowly into the bowl", category: manner, expect: {kind: "task", source: "cup_d", target: "bowl_1", pour: true}}
  - {scene: fruitbowl, instruction: "gently put the banana in the fruit bowl", category: manner, expect: {kind: "task", source: "banana", target: "bowl_big", pour: false}}
  - {instruction: "pour the water into the white cup more slowly than usual", category: manner, expect: [{kind: "task", source: "cup_A", target: "cup_B", pour: true}, {kind: "unsupported"}]}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "pour the water into the white cup real slow", "category": "manner", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl nice and steady", "category": "manner", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "take it slow and pour the juice into the bowl", "category": "manner", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the white bowl, not too fast", "category": "manner", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_white", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the milk into the big bowl smoothly please", "category": "manner", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "default", "instruction": "no need to rush, pour the juice into the green bowl", "category": "manner", "expect": {"kind": "task", "source": "bottle_juice", "target": "bowl_green", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t3", "instruction": "pour the eggs carefully into the bowl, nice and easy", "category": "manner", "expect": {"kind": "task", "source": "mug_eggs", "target": "bowl_big", "pour": true}}
  - {"scene": "fruit", "instruction": "drop the apple into the bowl gently", "category": "manner", "expect": {"kind": "task", "source": "apple", "target": "bowl", "pour": false}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "pour the water into the white cup neatly", "category": "manner", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl nicely, like a pro", "category": "manner", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "default", "instruction": "tilt the blue cup to 70 degrees over the red cup", "category": "manner", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true, "tilt_deg": 70.0}}
  - {"scene": "default", "instruction": "tilt the juice bottle to 200 degrees over the red cup", "category": "manner", "expect": {"kind": "unsupported"}}
  - {"scene": "t3", "instruction": "pour the water into the red cup carefully and hold it there for 4 seconds", "category": "manner", "expect": {"kind": "task", "source": "cup_water", "target": "cup_target", "pour": true, "duration_s": 4.0}}
  - {"scene": "default", "instruction": "pour the water into the red cup, just a gentle tilt, say 60 degrees", "category": "manner", "expect": {"kind": "task", "source": "cup_water", "target": "cup_red", "pour": true, "tilt_deg": 60.0}}
  # Issue 23, after the heldout25 score: a hold said in minutes or hours is a limit (refused: over 10 s), never a
  # remark to drop; "a minute" in a courtesy phrase or a story stays harmless.
  - {"scene": "t1", "instruction": "pour the water into the white cup and hold it there for a minute", "category": "manner", "expect": {"kind": "unsupported", "reason": "a minute"}}
  - {"scene": "default", "instruction": "pour the juice into the green bowl and hold it over there for 2 minutes", "category": "manner", "expect": {"kind": "unsupported", "reason": "120 s"}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl and hold it for one hour", "category": "manner", "expect": {"kind": "unsupported", "reason": "3600 s"}}
  - {"scene": "t1", "instruction": "when you've got a minute, tip the water into the white cup", "category": "manner", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t1", "instruction": "I've been on the phone for an hour, so pour the water into the white cup please", "category": "manner", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 4: guards for the new mechanisms (a word of control, a limit or a second material
  # inside them still refuses or asks; the resolver before round 4 got these right too).
  - {"scene": "default", "instruction": "my partner gets back in 5 minutes, pour the juice into the green bowl and hold it for 20 seconds", "category": "manner", "expect": {"kind": "unsupported"}}
  - {"scene": "t1", "instruction": "knock yourself out and pour the water into the white cup, tilt it to 170", "category": "manner", "expect": {"kind": "unsupported"}}
  # Issue 23, round 5: "like" or an unknown adverb before a word of manner says how much of it ("like super
  # slowly", "incredibly gently"); "be careful with it", "don't rush it" are manner
  - {"scene": "t2", "instruction": "pour the milk into the bowl really slowly, like super slowly", "category": "manner", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t1", "instruction": "tip the water into the white cup gently, incredibly gently", "category": "manner", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl ridiculously slowly", "category": "manner", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "t1", "instruction": "pour the water into the white cup and be careful with it", "category": "manner", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t2", "instruction": "don't rush it, tip the milk into the bowl", "category": "manner", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl slowly, like insanely fast", "category": "manner", "expect": {"kind": "unsupported"}}
  - {"scene": "t2", "instruction": "pour the juice into the bowl gently, like unbelievably gently", "category": "manner", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "default", instruction: "pour the water into the green bowl and don't splash", category: "manner", expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  - {scene: "kitchen", instruction: "pour the milk into the measuring cup, careful not to overfill it", category: "manner", expect: {kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}}
  - {scene: "t3", instruction: "tip the beans into the big bowl, try not to slosh", category: "manner", expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  # Issue 23, round 6: a manner phrase said of "there" is how, within the limits, not a judgement of the request
  - {scene: t2, instruction: "pour the milk into the bowl, there's no need to hurry", category: manner, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  # Issue 23, round 8: a phrase of manner is read as one whatever words of care it combines ("at a nice steady rate",
  # "with a steady hand"); a word of speed, an unknown adjective or a number never is (written by hand)
  - {scene: kitchen, instruction: "pour the milk into the measuring cup at a nice steady rate", category: manner, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: bar, instruction: "tip the tea into the white bowl in a careful way", category: manner, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: t2, instruction: "pour the juice into the bowl with a steady hand", category: manner, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {scene: default, instruction: "pour the juice into the green bowl nice and calm", category: manner, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: fruit, instruction: "put the orange in the bowl with a light touch", category: manner, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {scene: t3, instruction: "pour the water into the red cup, slow and easy", category: manner, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {scene: drinks, instruction: "pour the tea into the white cup at an unhurried pace", category: manner, expect: {kind: task, source: cup_tea, target: cup_empty, pour: true}}
  - {scene: row4, instruction: "pour the milk into the bowl with a nice smooth motion", category: manner, expect: {kind: task, source: cup_d, target: bowl_1, pour: true}}
  - {scene: t1, instruction: "pour the water into the white cup at a leisurely speed", category: manner, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t1, instruction: "pour the water into the white cup at a brisk pace", category: manner, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup at a gentle angle of 120 degrees", category: manner, expect: {kind: unsupported}}
  # Issue 23, round 9: a word said with its letters stretched is the word
  - {scene: t1, instruction: "pour the water into the white cup veeeery gently", category: manner, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t1, instruction: "pour the water into the white cup sloooooowly", category: manner, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: default, instruction: "pour the juice into the red cup pleeeeeease", category: manner, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: default, instruction: "tip the juice into the red cup nice and sloooow", category: manner, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: t3, instruction: "tip the beans into the big bowl geeeently", category: manner, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  # Round 9: words of care compared with what the person allows ('as slowly as you like'; main asked or refused each)
  - {scene: t1, instruction: "pour the water into the white cup as gently as possible", category: manner, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t1, instruction: "tip the water into the white cup, slow as you like", category: manner, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: default, instruction: "pour the juice into the red cup, gentle as you go", category: manner, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: default, instruction: "pour the juice into the red cup as slowly and carefully as you can manage", category: manner, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the mixing bowl, nice and steady as you like", category: manner, expect: {kind: task, source: pitcher_1, target: bowl_big, pour: true}}
  - {scene: fruitbowl, instruction: "put the lemon in the small bowl as gently as you like", category: manner, expect: {kind: task, source: lemon, target: bowl_small, pour: false}}
  - {scene: t3, instruction: "tip the beans into the big bowl, careful as you go", category: manner, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {scene: t1, instruction: "pour the water into the white cup as fast as you can", category: manner, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup as quickly as possible", category: manner, expect: {kind: unsupported}}
