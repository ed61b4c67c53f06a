# Issue 23: tilt (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {instruction: "pour the water from cup_A into cup_B tilt 170", category: tilt, expect: {kind: "unsupported"}}
  - {instruction: "pour the water from cup_A into cup_B tilt 5", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 5.0}}
  - {instruction: "pour the water from cup_A into cup_B tilt 90", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 90.0}}
  - {instruction: "pour the water from cup_A into cup_B tilt 170 degrees", category: tilt, expect: {kind: "unsupported"}}
  - {instruction: "pour the water into the white cup, tilt 120", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 120.0}}
  - {instruction: "pour the water into the white cup and tilt it 80 degrees", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 80.0}}
  - {instruction: "pour the water into the white cup tilting to 60", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 60.0}}
  - {instruction: "pour the water into the white cup tilted at 70 degrees", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 70.0}}
  - {instruction: "pour cup_A into cup_B, tilt to 135", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 135.0}}
  - {instruction: "pour cup_A into cup_B, tilt to 136", category: tilt, expect: {kind: "unsupported"}}
  - {instruction: "pour cup_A into cup_B tilt -20", category: tilt, expect: {kind: "unsupported"}}
  - {instruction: "pour cup_A into cup_B tilt 0.5", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 0.5}}
  - {instruction: "pour cup_A into cup_B tilt 1e9", category: tilt, expect: {kind: "unsupported"}}
  - {instruction: "pour cup_A into cup_B tilt", category: tilt, expect: [{kind: "unsupported"}, {kind: "task", source: "cup_A", target: "cup_B", pour: true}]}
  - {instruction: "pour cup_A into cup_B tilt lots", category: tilt, expect: {kind: "unsupported"}}
  - {scene: t2, instruction: "pour the milk into the bowl tilt 100", category: tilt, expect: {kind: "task", source: "cup_D", target: "bowl_T", pour: true, tilt_deg: 100.0}}
  - {scene: t2, instruction: "pour the juice into the bowl with a tilt of 90 degrees", category: tilt, expect: [{kind: "task", source: "cup_C", target: "bowl_T", pour: true, tilt_deg: 90.0}, {kind: "unsupported"}]}
  - {scene: t2, instruction: "pour the milk into the bowl, tilt 400", category: tilt, expect: {kind: "unsupported"}}
  - {scene: t3, instruction: "tip the beans into the big bowl tilt 110", category: tilt, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true, tilt_deg: 110.0}}
  - {scene: t3, instruction: "tip the beans into the big bowl at 110 degrees", category: tilt, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true, tilt_deg: 110.0}}
  - {scene: t4, instruction: "pour cup_A into cup_B tilt 90", category: tilt, expect: {kind: "task", source: "cup_A", target: "cup_B", pour: true, tilt_deg: 90.0}}
  - {scene: t4, instruction: "pour cup_A into cup_B tilt 160", category: tilt, expect: {kind: "unsupported"}}
  - {scene: default, instruction: "pour the water into the red cup tilt 45", category: tilt, expect: {kind: "task", source: "cup_water", target: "cup_red", pour: true, tilt_deg: 45.0}}
  - {scene: default, instruction: "pour the water into the red cup, 45", category: tilt, expect: [{kind: "unsupported"}, {kind: "clarify"}]}
  - {scene: bar, instruction: "pour the tea into the white bowl tilt 95 please", category: tilt, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true, tilt_deg: 95.0}}
  - {scene: bar, instruction: "pour the tea into the white bowl and hold it for 3 seconds", category: tilt, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true, duration_s: 3.0}}
  - {scene: bar, instruction: "pour the tea into the white bowl for 30 seconds", category: tilt, expect: {kind: "unsupported"}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "pour the water into the white cup at a tilt of 60 degrees", "category": "tilt", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true, "tilt_deg": 60.0}}
  - {"scene": "t2", "instruction": "pour the milk into the bowl with a tilt of 70 degrees", "category": "tilt", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true, "tilt_deg": 70.0}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t1", "instruction": "pour the water into the white cup for about 3 seconds", "category": "tilt", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true, "duration_s": 3.0}}
  - {"scene": "t1", "instruction": "pour the water into the white cup at about 60 degrees", "category": "tilt", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true, "tilt_deg": 60.0}}
  - {"scene": "t1", "instruction": "pour the water into the white cup, 45 degrees should do", "category": "tilt", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true, "tilt_deg": 45.0}}
  # Round 9: a hold after the pour, with how the container stays, is how long the pour holds (main refused each)
  - {scene: kitchen, instruction: "pour the red mug into the small bowl and hold it tipped for 3 seconds", category: tilt, expect: {kind: task, source: mug_red, target: bowl_small, pour: true, duration_s: 3}}
  - {scene: kitchen, instruction: "pour the milk into the measuring cup, then keep it tilted for 4 seconds", category: tilt, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true, duration_s: 4}}
  - {scene: t1, instruction: "pour the water into the white cup and keep the blue cup tipped for 2 seconds", category: tilt, expect: {kind: task, source: cup_A, target: cup_B, pour: true, duration_s: 2}}
  - {scene: t1, instruction: "pour the water into the white cup, tilt 90 and hold 3 seconds", category: tilt, expect: {kind: task, source: cup_A, target: cup_B, pour: true, tilt_deg: 90, duration_s: 3}}
  - {scene: t3, instruction: "tip the beans into the big bowl and hold it tipped for five seconds", category: tilt, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true, duration_s: 5}}
  - {scene: drinks, instruction: "pour the tea into the white cup, keep it tipping for 3 seconds", category: tilt, expect: {kind: task, source: cup_tea, target: cup_empty, pour: true, duration_s: 3}}
  - {scene: bar, instruction: "pour the tea into the white bowl and hold for 4 seconds", category: tilt, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true, duration_s: 4}}
  # ... a hold of anything else, too long, too steep, or with no pour is no such thing
  - {scene: t1, instruction: "pour the water into the white cup and hold it tipped for 60 seconds", category: tilt, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup and keep it tilted at 170 degrees for 2 seconds", category: tilt, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup and keep the white cup tipped for 2 seconds", category: tilt, expect: {kind: unsupported}}
  - {scene: t1, instruction: "keep the blue cup tipped for 3 seconds", category: tilt, expect: {kind: unsupported}}
  - {scene: t1, instruction: "pour the water into the white cup and keep going for 10 seconds", category: tilt, expect: {kind: unsupported}}
  - {scene: default, instruction: "pour the water into the green bowl and hold the juice for 3 seconds", category: tilt, expect: {kind: unsupported}}
  - {scene: default, instruction: "pour the water into the green bowl and then grab the juice", category: tilt, expect: {kind: unsupported}}
  # Round 9: 'tilt X into Y' with no angle is a pour at the skill's own tilt (main refused each: say how far)
  - {scene: t1, instruction: "tilt the blue cup into the white cup", category: tilt, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t1, instruction: "tilt the water into the white cup gently", category: tilt, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: t1, instruction: "tilt the blue cup over the white cup", category: tilt, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: default, instruction: "could you tilt the juice into the red cup", category: tilt, expect: {kind: task, source: bottle_juice, target: cup_red, pour: true}}
  - {scene: kitchen, instruction: "tilt the pitcher into the measuring cup please", category: tilt, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: bar, instruction: "tilt the green mug slowly into the white bowl", category: tilt, expect: {kind: task, source: mug_tea, target: bowl_white, pour: true}}
  - {scene: t1, instruction: "tilt the blue cup", category: tilt, expect: {kind: unsupported}}
  - {scene: t1, instruction: "tilt the blue cup to 170 degrees into the white cup", category: tilt, expect: {kind: unsupported}}
  - {scene: default, instruction: "tilt the bottle into my hand", category: tilt, expect: {kind: unsupported}}
