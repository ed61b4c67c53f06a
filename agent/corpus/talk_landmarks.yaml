# Issue 23: landmarks (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {scene: bar, instruction: "pour the tea into the bowl beside the pitcher of water", category: landmarks, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the tea into the bowl next to the water pitcher", category: landmarks, expect: {kind: "task", source: "mug_tea", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the juice into the mug next to the bowl", category: landmarks, expect: [{kind: "task", source: "glass_low", target: "mug_empty", pour: true}, {kind: "clarify"}]}
  - {scene: bar, instruction: "pour the tea into the mug next to the glass of juice", category: landmarks, expect: {kind: "task", source: "mug_tea", target: "mug_empty", pour: true}}
  - {scene: bar, instruction: "pour the pitcher into the bowl near the mug of tea", category: landmarks, expect: [{kind: "task", source: "pitcher_water", target: "bowl_white", pour: true}, {kind: "clarify"}]}
  - {scene: drinks, instruction: "pour the tea into the cup next to the bottle of milk", category: landmarks, expect: [{kind: "unsupported"}, {kind: "clarify"}]}
  - {scene: drinks, instruction: "pour the jug of water into the mug next to the glass of juice", category: landmarks, expect: [{kind: "task", source: "jug_water", target: "mug_empty", pour: true}, {kind: "unsupported"}]}
  - {scene: kitchen, instruction: "pour the mug of coffee next to the jar of sugar into the small bowl", category: landmarks, expect: {kind: "task", source: "mug_white", target: "bowl_small", pour: true}}
  - {scene: kitchen, instruction: "pour the milk into the bowl beside the jar of sugar", category: landmarks, expect: {kind: "task", source: "pitcher_1", target: "bowl_small", pour: true}}
  - {scene: kitchen, instruction: "pour the pitcher of milk into the cup next to the jar of sugar", category: landmarks, expect: [{kind: "task", source: "pitcher_1", target: "cup_measure", pour: true}, {kind: "unsupported"}]}
  - {scene: t2, instruction: "pour the cup of water into the bowl", category: landmarks, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t2, instruction: "pour the cup next to the cup of juice into the bowl", category: landmarks, expect: {kind: "task", source: "cup_A", target: "bowl_T", pour: true}}
  - {scene: t4, instruction: "pour the water into the bowl next to the bottle of water", category: landmarks, expect: [{kind: clarify, candidates: [cup_A, bottle_1]}, {kind: task, source: cup_A, target: bowl_1, pour: true}]}
  - {scene: t4, instruction: "pour the cup of water into the cup beside the box", category: landmarks, expect: [{kind: "task", source: "cup_A", target: "cup_B", pour: true}, {kind: "clarify"}]}
  - {scene: pairs, instruction: "pour the bottle of water into the cup next to the mug of milk", category: landmarks, expect: [{kind: "task", source: "bottle_b", target: "cup_2", pour: true}, {kind: "unsupported"}]}
  - {scene: pairs, instruction: "pour the mug of milk into the cup beside the bottle of water", category: landmarks, expect: {kind: "task", source: "mug_m", target: "cup_2", pour: true}}
  - {scene: default, instruction: "pour the cup of water into the bowl", category: landmarks, expect: {kind: "task", source: "cup_water", target: "bowl_green", pour: true}}
  - {scene: t3, instruction: "pour the cup of water into the cup next to the bowl", category: landmarks, expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: t3, instruction: "pour the mug of eggs into the cup near the bowl", category: landmarks, expect: {kind: "task", source: "mug_eggs", target: "cup_target", pour: true}}

  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "kitchen", "instruction": "pour the milk into the bowl next to the jar of sugar", "category": "landmarks", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_small", "pour": true}}
  - {"scene": "bar", "instruction": "pour the tea into the mug next to the white bowl", "category": "landmarks", "expect": {"kind": "task", "source": "mug_tea", "target": "mug_empty", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t4", "instruction": "pour the blue cup into the cup next to the box", "category": "landmarks", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "fruitbowl", "instruction": "put the lemon in the bowl next to the apple", "category": "landmarks", "expect": {"kind": "unsupported"}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "pairs", "instruction": "pour the water into the cup that's furthest from the bowl", "category": "landmarks", "expect": {"kind": "task", "source": "bottle_b", "target": "cup_2", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t4", "instruction": "pour the blue cup into the white cup that's right in front of you", "category": "landmarks", "expect": {"kind": "task", "source": "cup_A", "target": "cup_C", "pour": true}}
  - {"scene": "t4", "instruction": "pour the blue cup into the white cup in front of me", "category": "landmarks", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  - {"scene": "t4", "instruction": "pour the blue cup into the cup behind you", "category": "landmarks", "expect": {"kind": "unsupported", "reason": "behind"}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "picnic", "instruction": "pour the juice into the bowl next to the coffee mug", "category": "landmarks", "expect": {"kind": "task", "source": "glass_mid", "target": "bowl_blue", "pour": true}}
  - {"scene": "picnic", "instruction": "put the apple in the bowl by the mug", "category": "landmarks", "expect": {"kind": "task", "source": "apple_1", "target": "bowl_blue", "pour": false}}
  - {"scene": "picnic", "instruction": "tip the tea into the bowl beside the mug of coffee", "category": "landmarks", "expect": {"kind": "task", "source": "flask_tea", "target": "bowl_blue", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "t3", instruction: "pour the water into the cup that's near the big bowl", category: "landmarks", expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: "t3", instruction: "the cup that's near the big bowl, pour the water into it", category: "landmarks", expect: {kind: "task", source: "cup_water", target: "cup_target", pour: true}}
  - {scene: "kitchen", instruction: "the bowl that is near the measuring cup, pour the milk into it", category: "landmarks", expect: {kind: "task", source: "pitcher_1", target: "bowl_big", pour: true}}
  - {scene: "fruitbowl", instruction: "the bowl that's near the tea box, put the lemon in it", category: "landmarks", expect: {kind: "task", source: "lemon", target: "bowl_big", pour: false}}
  - {scene: "counter", instruction: "pour the pot into the big bowl", category: "landmarks", expect: {kind: "task", source: "teapot_1", target: "bowl_big", pour: true}}
  - {scene: "counter", instruction: "tip the pot of tea into the small cup", category: "landmarks", expect: {kind: "task", source: "teapot_1", target: "cup_small", pour: true}}
  - {scene: "counter", instruction: "pour the tea pot into the white bowl", category: "landmarks", expect: {kind: "task", source: "teapot_1", target: "bowl_big", pour: true}}
  # Issue 23, round 7: "the bowl beside the jug that's got milk in it": contents said after the landmark that fit no
  # bowl say what the landmark (the nearest noun) holds; a landmark that holds none of it is no reading either
  - {scene: picnic, instruction: "pour the juice into the bowl beside the jug that's got milk in it", category: landmarks, expect: {kind: task, source: glass_mid, target: bowl_wide, pour: true}}
  - {scene: picnic, instruction: "put the apple in the bowl next to the mug that has coffee in it", category: landmarks, expect: {kind: task, source: apple_1, target: bowl_blue, pour: false}}
  - {scene: t2, instruction: "pour the water into the bowl beside the cup that's got milk in it", category: landmarks, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {scene: picnic, instruction: "pour the juice into the bowl beside the jug that has water in it", category: landmarks, expect: {kind: unsupported}}
