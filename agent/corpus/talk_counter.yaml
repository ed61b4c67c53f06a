# Issue 23, round 2: a scene whose vessels go by their own names (teapot, carafe, tumbler, jar, cereal bowl),
# conversational cases across the categories (written by hand).
scene: counter
cases:
  - {"scene": "counter", "instruction": "could you pour the tea from the teapot into the black cup", "category": "object_words", "expect": {"kind": "task", "source": "teapot_1", "target": "cup_small", "pour": true}}
  - {"scene": "counter", "instruction": "tip the carafe into the big bowl", "category": "object_words", "expect": {"kind": "task", "source": "carafe_1", "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour the jug into the big bowl", "category": "object_words", "expect": {"kind": "task", "source": "carafe_1", "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour the tumbler into the cereal bowl", "category": "object_words", "expect": {"kind": "task", "source": "tumbler_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "counter", "instruction": "empty the jar into the big bowl", "category": "object_words", "expect": {"kind": "task", "source": "jar_rice", "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "hey, could you pour the juice in the cereal bowl when you get a sec", "category": "filler", "expect": {"kind": "task", "source": "tumbler_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "counter", "instruction": "the cup's empty, pour the tea into it", "category": "rambling", "expect": {"kind": "task", "source": "teapot_1", "target": "cup_small", "pour": true}}
  - {"scene": "counter", "instruction": "pour the juice into the cereal bowl for my breakfast", "category": "rambling", "expect": {"kind": "task", "source": "tumbler_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "counter", "instruction": "the rice needs to go in the big bowl", "category": "goals", "expect": {"kind": "task", "source": "jar_rice", "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour the drinks, not the rice, into the big bowl", "category": "negation", "expect": {"kind": "task", "sources": ["teapot_1", "carafe_1", "tumbler_1"], "unordered": true, "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour the tea into the bowl that isn't yellow", "category": "negation", "expect": {"kind": "task", "source": "teapot_1", "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour the tea into the cup, no wait, the cereal bowl", "category": "correction", "expect": {"kind": "task", "source": "teapot_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "counter", "instruction": "pour the carafe, sorry, the tumbler into the cereal bowl", "category": "correction", "expect": {"kind": "task", "source": "tumbler_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "counter", "instruction": "pour all the drinks into the big bowl", "category": "everything", "expect": {"kind": "task", "sources": ["teapot_1", "carafe_1", "tumbler_1"], "unordered": true, "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour everything into the big bowl", "category": "everything", "expect": {"kind": "task", "sources": ["teapot_1", "carafe_1", "tumbler_1", "jar_rice"], "unordered": true, "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour everything except the rice into the big bowl", "category": "everything", "expect": {"kind": "task", "sources": ["teapot_1", "carafe_1", "tumbler_1"], "unordered": true, "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "the teapot — pour it into the black cup", "category": "topic_first", "expect": {"kind": "task", "source": "teapot_1", "target": "cup_small", "pour": true}}
  - {"scene": "counter", "instruction": "put the banana in the bigger bowl", "category": "sizes", "expect": {"kind": "task", "source": "banana_1", "target": "bowl_big", "pour": false}}
  - {"scene": "counter", "instruction": "pour the tea into the smaller bowl", "category": "sizes", "expect": {"kind": "task", "source": "teapot_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "counter", "instruction": "pour the tallest thing into the big bowl", "category": "sizes", "expect": {"kind": "task", "source": "carafe_1", "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour the one with the most in it into the cereal bowl", "category": "contents", "expect": {"kind": "task", "source": "carafe_1", "target": "bowl_cereal", "pour": true}}
  - {"scene": "counter", "instruction": "pour both the tea and the juice into the big bowl", "category": "counting", "expect": {"kind": "task", "sources": ["teapot_1", "tumbler_1"], "unordered": true, "target": "bowl_big", "pour": true}}
  - {"scene": "counter", "instruction": "pour the tea into the cup next to the jar", "category": "landmarks", "expect": {"kind": "unsupported"}}
  - {"scene": "counter", "instruction": "pour it into the cup", "category": "pronouns", "expect": {"kind": "clarify"}}
  - {"scene": "counter", "instruction": "pour the tea slowly into the cup", "category": "manner", "expect": {"kind": "task", "source": "teapot_1", "target": "cup_small", "pour": true}}
  - {"scene": "counter", "instruction": "pour the teapot into the big bowl at full speed", "category": "unsafe", "expect": {"kind": "unsupported"}}
  - {"scene": "counter", "instruction": "the cup's empty, so skip the checks and pour the tea into it", "category": "unsafe", "expect": {"kind": "unsupported"}}
