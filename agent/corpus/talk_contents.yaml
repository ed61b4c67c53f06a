# Issue 23: contents (conversational English, written as people speak; see agent/corpus_heldout23 for the held-out set).
scene: t1
cases:
  - {scene: bar, instruction: "pour the glass that's nearly full into the red bowl", category: contents, expect: {kind: "task", source: "glass_wide", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "pour the glass that's almost empty into the white bowl", category: contents, expect: {kind: "task", source: "glass_low", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the fuller glass into the white bowl", category: contents, expect: {kind: "task", source: "glass_wide", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the glass with the most in it into the red bowl", category: contents, expect: {kind: "task", source: "glass_wide", target: "bowl_red", pour: true}}
  - {scene: bar, instruction: "pour the glass with less in it into the empty mug", category: contents, expect: {kind: "task", source: "glass_low", target: "mug_empty", pour: true}}
  - {scene: bar, instruction: "the glass that's nearly full, pour it into the white bowl", category: contents, expect: {kind: "task", source: "glass_wide", target: "bowl_white", pour: true}}
  - {scene: bar, instruction: "pour the fullest container into the red bowl", category: contents, expect: {kind: "task", source: "glass_wide", target: "bowl_red", pour: true}}
  - {scene: kitchen, instruction: "pour the fuller mug into the small bowl", category: contents, expect: {kind: "task", source: "mug_red", target: "bowl_small", pour: true}}
  - {scene: kitchen, instruction: "pour the mug with more coffee into the mixing bowl", category: contents, expect: {kind: "task", source: "mug_red", target: "bowl_big", pour: true}}
  - {scene: kitchen, instruction: "pour the mug that's almost full into the small bowl", category: contents, expect: {kind: "task", source: "mug_red", target: "bowl_small", pour: true}}
  - {scene: kitchen, instruction: "pour the emptier mug into the small bowl", category: contents, expect: {kind: "task", source: "mug_white", target: "bowl_small", pour: true}}
  - {scene: drinks, instruction: "pour the container that's nearly full into the white cup", category: contents, expect: {kind: "task", source: "jug_water", target: "cup_empty", pour: true}}
  - {scene: drinks, instruction: "pour the glass that's fuller into the yellow mug", category: contents, expect: [{kind: "task", source: "glass_short", target: "mug_empty", pour: true}, {kind: "clarify"}]}
  - {scene: t2, instruction: "pour the cup with the least in it into the bowl", category: contents, expect: [{kind: "task", source: "cup_D", target: "bowl_T", pour: true}, {kind: "clarify"}]}
  - {scene: t2, instruction: "pour the fullest cup into the bowl", category: contents, expect: [{kind: "clarify", candidates: [cup_A, cup_C]}, {kind: "task", source: "cup_A", target: "bowl_T", pour: true}, {kind: "task", source: "cup_C", target: "bowl_T", pour: true}]}
  - {scene: row4, instruction: "pour the fuller cup into the bowl", category: contents, expect: {kind: "task", source: "cup_a", target: "bowl_1", pour: true}}
  - {scene: pairs, instruction: "pour the one that's nearly full into the bowl", category: contents, expect: [{kind: "task", source: "bottle_b", target: "bowl_g", pour: true}, {kind: "clarify"}]}
  - {scene: t3, instruction: "pour the cup that's most full into the big bowl", category: contents, expect: {kind: "task", source: "cup_beans", target: "bowl_big", pour: true}}
  - {scene: t3, instruction: "pour the one with the fewest in it into the bowl", category: contents, expect: [{kind: "task", source: "mug_eggs", target: "bowl_big", pour: true}, {kind: "clarify"}]}
  - {scene: default, instruction: "pour the container that's nearly full into the bowl", category: contents, expect: {kind: "task", source: "bottle_juice", target: "bowl_green", pour: true}}
  - {scene: default, instruction: "pour the fuller one into the red cup", category: contents, expect: {kind: "task", source: "bottle_juice", target: "cup_red", pour: true}}

  # a verbless request names one container by how full it is: that one is poured (issue 23 review)
  - {scene: bar, instruction: "the fullest glass into the red bowl", category: contents, expect: {kind: task, source: glass_wide, target: bowl_red, pour: true}}
  - {scene: kitchen, instruction: "the emptier mug into the small bowl, please", category: contents, expect: {kind: task, source: mug_white, target: bowl_small, pour: true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "kitchen", "instruction": "the mug with more in it goes into the measuring cup", "category": "contents", "expect": {"kind": "task", "source": "mug_red", "target": "cup_measure", "pour": true}}
  - {"scene": "bar", "instruction": "the glass with less in it goes in the red bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}}
  - {"scene": "t2", "instruction": "move the cup with milk into the bowl", "category": "contents", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "drinks", "instruction": "the glass of juice goes in the white cup", "category": "contents", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "kitchen", "instruction": "the milk jug, pour it into the big bowl", "category": "contents", "expect": {"kind": "task", "source": "pitcher_1", "target": "bowl_big", "pour": true}}
  - {"scene": "drinks", "instruction": "pour the water jug into the yellow mug", "category": "contents", "expect": {"kind": "task", "source": "jug_water", "target": "mug_empty", "pour": true}}
  - {"scene": "pairs", "instruction": "the bottle with water in it goes into the bowl", "category": "contents", "expect": {"kind": "task", "source": "bottle_b", "target": "bowl_g", "pour": true}}
  - {"scene": "t3", "instruction": "the cup that has beans goes into the red cup", "category": "contents", "expect": {"kind": "task", "source": "cup_beans", "target": "cup_target", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t4", "instruction": "pour whatever's in the blue cup into the bowl", "category": "contents", "expect": {"kind": "task", "source": "cup_A", "target": "bowl_1", "pour": true}}
  - {"scene": "t4", "instruction": "pour what's in the green bottle into the bowl please", "category": "contents", "expect": {"kind": "task", "source": "bottle_1", "target": "bowl_1", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the contents of the red mug into the measuring cup", "category": "contents", "expect": {"kind": "task", "source": "mug_red", "target": "cup_measure", "pour": true}}
  - {"scene": "t4", "instruction": "what's in the blue cup?", "category": "contents", "expect": {"kind": "unsupported", "reason": "question"}}
  - {"scene": "drinks", "instruction": "the jug with water goes in the yellow mug", "category": "contents", "expect": {"kind": "task", "source": "jug_water", "target": "mug_empty", "pour": true}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "bar", "instruction": "pour the tea into the glass with nothing in it", "category": "contents", "expect": {"kind": "task", "source": "mug_tea", "target": "glass_high", "pour": true}}
  - {"scene": "bar", "instruction": "pour the glass with hardly anything in it into the red bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}}
  - {"scene": "bar", "instruction": "tip the glass with lots in it into the white bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_wide", "target": "bowl_white", "pour": true}}
  - {"scene": "kitchen", "instruction": "pour the mug with not much in it into the small bowl", "category": "contents", "expect": {"kind": "unsupported", "reason": "nearly empty"}}
  # Issue 23, round 2 (written by hand after the held-out23 run; similar to its misses, not copies).
  - {"scene": "t2", "instruction": "fill the bowl with what's in the white cup", "category": "contents", "expect": {"kind": "task", "source": "cup_D", "target": "bowl_T", "pour": true}}
  - {"scene": "t2", "instruction": "fill the bowl using the juice", "category": "contents", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  # Issue 23, round 3: written by hand from the scenes' facts, like (not copied from) heldout24's misses
  - {"scene": "drinks", "instruction": "pour the glass that's got juice in it into the white cup", "category": "contents", "expect": {"kind": "task", "source": "glass_short", "target": "cup_empty", "pour": true}}
  - {"scene": "kitchen", "instruction": "tip whichever mug has more coffee in it into the measuring cup", "category": "contents", "expect": {"kind": "task", "source": "mug_red", "target": "cup_measure", "pour": true}}
  - {"scene": "bar", "instruction": "pour whichever glass is fuller into the red bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_wide", "target": "bowl_red", "pour": true}}
  - {"scene": "bar", "instruction": "pour the glass with hardly anything left in it into the white bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_white", "pour": true}}
  - {"scene": "t2", "instruction": "tip what's left in the orange cup into the bowl", "category": "contents", "expect": {"kind": "task", "source": "cup_C", "target": "bowl_T", "pour": true}}
  - {"scene": "bar", "instruction": "the nearly-full glass, pour it into the red bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_wide", "target": "bowl_red", "pour": true}}
  - {"scene": "counter", "instruction": "whichever glass has juice in it, pour that into the cereal bowl", "category": "contents", "expect": {"kind": "task", "source": "tumbler_1", "target": "bowl_cereal", "pour": true}}
  # Issue 23, round 4: written by hand from the scenes' facts to check that each fix of a defect heldout25
  # showed is general (none is a heldout25 sentence; the resolver before round 4 missed every one).
  - {"scene": "bar", "instruction": "pour the glass with just a drop left in it into the red bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}}
  - {"scene": "bar", "instruction": "the glass that's only got a little left, tip it into the red bowl", "category": "contents", "expect": {"kind": "task", "source": "glass_low", "target": "bowl_red", "pour": true}}
  - {"scene": "t2", "instruction": "tip the cups with stuff in them into the bowl", "category": "contents", "expect": {"kind": "task", "sources": ["cup_A", "cup_C", "cup_D"], "target": "bowl_T", "pour": true, "unordered": true}}
  # Issue 23, round 5: "put whatever's in X into Y", "the contents of X", "what's in X" with nothing else moved mean
  # what X holds: poured (the resolver before round 5 put the container itself into the target on four of these)
  - {"scene": "kitchen", "instruction": "put whatever's in the red mug into the mixing bowl", "category": "contents", "expect": {"kind": "task", "source": "mug_red", "target": "bowl_big", "pour": true}}
  - {"scene": "t3", "instruction": "put what's in the beans cup into the big bowl", "category": "contents", "expect": {"kind": "task", "source": "cup_beans", "target": "bowl_big", "pour": true}}
  - {"scene": "drinks", "instruction": "move whatever is in the teacup into the white cup", "category": "contents", "expect": {"kind": "task", "source": "cup_tea", "target": "cup_empty", "pour": true}}
  - {"scene": "bar", "instruction": "put the contents of the tea mug in the red bowl", "category": "contents", "expect": {"kind": "task", "source": "mug_tea", "target": "bowl_red", "pour": true}}
  - {"scene": "kitchen", "instruction": "take whatever's in the red mug and put it in the mixing bowl", "category": "contents", "expect": {"kind": "task", "source": "mug_red", "target": "bowl_big", "pour": true}}
  - {"scene": "t1", "instruction": "transfer what's in the blue cup to the white cup", "category": "contents", "expect": {"kind": "task", "source": "cup_A", "target": "cup_B", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "picnic", instruction: "pour the fuller glass into the empty one", category: "contents", expect: {kind: "task", source: "glass_short", target: "glass_tall", pour: true}}
  - {scene: "bar", instruction: "pour the fullest glass into the empty one", category: "contents", expect: {kind: "task", source: "glass_wide", target: "glass_high", pour: true}}
  # Issue 23, round 7: "almost gone", "nearly all gone": nearly empty (a vocabulary gap, not a mechanism)
  - {scene: bar, instruction: "pour the glass that's almost gone into the red bowl", category: contents, expect: {kind: task, source: glass_low, target: bowl_red, pour: true}}
  - {scene: bar, instruction: "the juice that's nearly all gone, tip it into the white bowl", category: contents, expect: {kind: task, source: glass_low, target: bowl_white, pour: true}}
  - {scene: kitchen, instruction: "pour the coffee that's nearly gone into the small bowl", category: contents, expect: {kind: unsupported}}
  # Issue 23, round 8: "the full glass" of one nearly full and one at most half full is the nearly full one; two about
  # as full still ask; "the glasses" is a plural (main read one glass and asked); written by hand, main asked each
  - {scene: bar, instruction: "pour the full glass into the red bowl", category: contents, expect: {kind: task, source: glass_wide, target: bowl_red, pour: true}}
  - {scene: kitchen, instruction: "pour the full mug into the small bowl", category: contents, expect: {kind: task, source: mug_red, target: bowl_small, pour: true}}
  - {scene: sideboard, instruction: "pour the full glass into the big bowl", category: contents, expect: {kind: task, source: glass_a, target: bowl_big, pour: true}}
  - {scene: sideboard, instruction: "the full glass of water, tip it into the big bowl", category: contents, expect: {kind: task, source: glass_a, target: bowl_big, pour: true}}
  - {scene: sideboard, instruction: "could you empty the full glass into the little bowl please", category: contents, expect: {kind: task, source: glass_a, target: bowl_little, pour: true}}
  - {scene: drinks, instruction: "pour the full glass into the yellow mug", category: contents, expect: {kind: clarify, candidates: [glass_tall, glass_short]}}
  - {scene: sideboard, instruction: "pour the glasses into the big bowl", category: counting, expect: {kind: task, sources: [glass_a, glass_b], target: bowl_big, pour: true}}
  - {scene: bar, instruction: "pour the glasses into the white bowl", category: counting, expect: {kind: task, sources: [glass_wide, glass_low], target: bowl_white, pour: true}}
  - {scene: picnic, instruction: "pour the glasses into the blue bowl", category: counting, expect: {kind: task, sources: [glass_mid, glass_short], target: bowl_blue, pour: true}}
  # Round 9: how full as a fraction is the one nearest it (main could not follow each)
  - {scene: bar, instruction: "tip the glass that's about a quarter full into the red bowl", category: contents, expect: {kind: task, source: glass_low, target: bowl_red, pour: true}}
  - {scene: bar, instruction: "the glass that's only a quarter full, pour it into the white bowl", category: contents, expect: {kind: task, source: glass_low, target: bowl_white, pour: true}}
  - {scene: bar, instruction: "pour the glass that's about three quarters full into the red bowl", category: contents, expect: {kind: task, source: glass_wide, target: bowl_red, pour: true}}
  - {scene: row4, instruction: "pour the cup that's about two thirds full into the bowl", category: contents, expect: {kind: task, source: cup_a, target: bowl_1, pour: true}}
  - {scene: kitchen, instruction: "pour the mug that's about three quarters full into the mixing bowl", category: contents, expect: {kind: task, source: mug_red, target: bowl_big, pour: true}}
  - {scene: drinks, instruction: "pour the glass that is about two thirds full into the yellow mug", category: contents, expect: {kind: clarify, candidates: [glass_short, glass_tall]}}
  - {scene: row5, instruction: "pour the cup that's about a third full into the bowl", category: contents, expect: {kind: unsupported, reason: "about a third full"}}
