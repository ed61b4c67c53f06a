# Issue 23, round 5: an object's colour is a colour in its scene, also when the lexicon knows the word otherwise (a
# material no object holds: "cream", "honey"; a food word: "chocolate"); said alone ("pour the honey") it is still
# the material, and honestly not there. Scene: agent/corpus/scenes/cafe.yaml.
scene: cafe
cases:
  - {"instruction": "pour the tea into the cream bowl", "category": "attributes", "expect": {"kind": "task", "source": "mug_choc", "target": "bowl_cream", "pour": true}}
  - {"instruction": "tip the honey jug into the blue bowl", "category": "attributes", "expect": {"kind": "task", "source": "jug_honey", "target": "bowl_blue", "pour": true}}
  - {"instruction": "the chocolate mug into the cream bowl please", "category": "attributes", "expect": {"kind": "task", "source": "mug_choc", "target": "bowl_cream", "pour": true}}
  - {"instruction": "put whatever's in the chocolate mug into the cream bowl", "category": "attributes", "expect": {"kind": "task", "source": "mug_choc", "target": "bowl_cream", "pour": true}}
  - {"instruction": "tip the milk into a bowl, just not the cream one", "category": "attributes", "expect": {"kind": "task", "source": "jug_honey", "target": "bowl_blue", "pour": true}}
  - {"instruction": "pour the honey into the blue bowl", "category": "attributes", "expect": {"kind": "unsupported", "reason": "no honey"}}
  - {"instruction": "pour the cream into the blue bowl", "category": "attributes", "expect": {"kind": "unsupported"}}
  - {"instruction": "pour the milk into the mint cup", "category": "attributes", "expect": {"kind": "task", "source": "jug_honey", "target": "cup_mint", "pour": true}}
  # Issue 23, round 6: sentences written for the clause-level reading (asides the grammar cannot follow,
  # topics of contents in a vessel, corrections that say why, goal frames by fit, ...); main's code misses
  # most of them (see docs/resolver.md, round 6)
  - {scene: "orchard", instruction: "put the green fruit in the fruit bowl", category: "attributes", expect: {kind: "task", source: "pear_1", target: "bowl_fruit", pour: false}}
  - {scene: "orchard", instruction: "put the yellow fruit in the fruit bowl", category: "attributes", expect: {kind: "clarify", candidates: ["banana_1", "lemon_1"]}}
