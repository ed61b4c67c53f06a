scene: t2
cases:
  - {instruction: pour all the cups into the bowl, expect: {kind: task, sources: [cup_A, cup_C, cup_D], target: bowl_T, pour: true}}
  - {instruction: pour every cup into the green bowl, expect: {kind: task, sources: [cup_A, cup_C, cup_D], target: bowl_T, pour: true}}
  - {instruction: pour the water into the bowl, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {instruction: pour the juice into the bowl, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: pour the milk into the bowl, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: pour the orange cup into the bowl, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: pour the white cup into the bowl, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: pour the cup on the right into the bowl, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: pour the farthest cup into the bowl, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: pour the nearest cup into the bowl, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: pour the leftmost cup into the bowl, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {instruction: pour the cup into the bowl, expect: {kind: clarify, candidates: [cup_A, cup_C, cup_D]}}
  - {instruction: pour the cup on the left into the bowl, expect: {kind: clarify, candidates: [cup_A, cup_C]}}
  - {instruction: pour the water into the jug, expect: {kind: unsupported}}
  - {instruction: pour both mugs into the bowl, expect: {kind: unsupported}}
