scene: t3
cases:
  - {instruction: pour the coffee beans into the bowl, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: pour the beans into the big bowl, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: pour the water into the red cup, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: pour the water into the empty cup, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: pour the eggs into the bowl, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: pour the mug into the bowl, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: pour the yellow mug into the white bowl, expect: {kind: task, source: mug_eggs, target: bowl_big, pour: true}}
  - {instruction: pour the brown cup into the bowl, expect: {kind: task, source: cup_beans, target: bowl_big, pour: true}}
  - {instruction: fill the red cup with water, expect: {kind: task, source: cup_water, target: cup_target, pour: true}}
  - {instruction: pour the water into the bowl, expect: {kind: task, source: cup_water, target: bowl_big, pour: true}}
  - {instruction: pour the beans into the container on the right, expect: {kind: clarify, candidates: [bowl_big, cup_target]}}
  - {instruction: pour the rice into the bowl, expect: {kind: clarify, candidates: [cup_water, cup_beans, mug_eggs, cup_target]}}
  - {instruction: pour the eggs into the glass, expect: {kind: unsupported}}
  - {instruction: crush the eggs, expect: {kind: unsupported}}
