# heldout24, shipped scene t2: cup_A (blue, water 0.5, left), cup_C (orange, juice 0.5, left, at the back),
# cup_D (white, milk 0.4, right, front), bowl_T (green). Three cups, each holding something; one bowl.
scene: t2
cases:
  - {instruction: "pour everything into the green bowl", category: everything, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "empty all the cups into the bowl", category: everything, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour all three cups into the bowl", category: counting, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour the two cups on the left into the bowl", category: counting, expect: {kind: task, sources: [cup_A, cup_C], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour both cups into the bowl", category: counting, expect: [{kind: clarify}, {kind: unsupported}]}
  - {instruction: "pour all four cups into the bowl", category: counting, expect: [{kind: clarify}, {kind: unsupported}]}
  - {instruction: "pour every cup except the milk into the bowl", category: negation, expect: {kind: task, sources: [cup_A, cup_C], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour all the cups but the orange one into the bowl", category: negation, expect: {kind: task, sources: [cup_A, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour the water and the juice into the bowl, not the milk though", category: negation, expect: {kind: task, sources: [cup_A, cup_C], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour the milk into the bowl — actually no, the juice", category: correction, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "pour the cup with the least in it into the bowl", category: contents, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour them all into the bowl", category: pronouns, expect: [{kind: clarify}, {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}]}
  - {instruction: "the orange juice, tip it into the green bowl for me", category: topic_first, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "I want all the drinks combined in the green bowl", category: goals, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "alrighty then, milk into the bowl, ta", category: filler, expect: [{kind: task, source: cup_D, target: bowl_T, pour: true}, {kind: clarify}]}
  - {instruction: "pour the cup beside the cup of water into the bowl", category: landmarks, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "my flatmate keeps leaving half-drunk cups of juice everywhere, it drives me mad, could you at least pour the juice into the bowl so I can rinse the cup", category: rambling, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "pour the milk into the bowl and while you're at it the water too", category: harmless, expect: {kind: task, sources: [cup_D, cup_A], unordered: true, target: bowl_T, pour: true}}
