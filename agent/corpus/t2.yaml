# T2: cup_A (blue, water, left), cup_C (orange, juice, left, at the back), cup_D (white, milk, right, front),
# bowl_T (green, right).
scene: t2
cases:
  - {instruction: "pour all the cups into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C, cup_D], target: bowl_T, pour: true}}
  - {instruction: "pour every cup into the green bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C, cup_D], target: bowl_T, pour: true}}
  - {instruction: "pour the water into the bowl", category: plain, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {instruction: "pour the juice into the bowl", category: plain, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "pour the milk into the bowl", category: plain, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the orange cup into the bowl", category: plain, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "pour the white cup into the bowl", category: plain, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the cup on the right into the bowl", category: relations, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the farthest cup into the bowl", category: relations, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "pour the nearest cup into the bowl", category: relations, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the leftmost cup into the bowl", category: relations, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {instruction: "pour the cup into the bowl", category: plain, expect: {kind: clarify, candidates: [cup_A, cup_C, cup_D]}}
  - {instruction: "pour the cup on the left into the bowl", category: relations, expect: {kind: clarify, candidates: [cup_A, cup_C]}}
  - {instruction: "pour the water into the jug", category: honest_reasons, expect: {kind: unsupported, reason: jug}}
  - {instruction: "pour both mugs into the bowl", category: honest_reasons, expect: {kind: unsupported, reason: mug}}
  # multi-source lists in the spoken order
  - {instruction: "pour the water and the milk into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_D], target: bowl_T, pour: true}}
  - {instruction: "pour the milk and the water into the bowl", category: multi_source, expect: {kind: task, sources: [cup_D, cup_A], target: bowl_T, pour: true}}
  - {instruction: "pour the juice, the milk and the water into the bowl", category: multi_source, expect: {kind: task, sources: [cup_C, cup_D, cup_A], target: bowl_T, pour: true}}
  - {instruction: "pour cup_D, cup_A and cup_C into bowl_T", category: multi_source, expect: {kind: task, sources: [cup_D, cup_A, cup_C], target: bowl_T, pour: true}}
  - {instruction: "pour the juice and then the water into the bowl", category: multi_source, expect: {kind: task, sources: [cup_C, cup_A], target: bowl_T, pour: true}}
  - {instruction: "first pour the milk into the bowl, then the juice", category: multi_source, expect: {kind: task, sources: [cup_D, cup_C], target: bowl_T, pour: true}}
  - {instruction: "first the water, then the milk, into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_D], target: bowl_T, pour: true}}
  - {instruction: "pour the blue and the orange cups into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C], target: bowl_T, pour: true}}
  - {instruction: "pour the blue and orange cups into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C], target: bowl_T, pour: true}}
  - {instruction: "pour both cups on the left into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour the two cups on the left into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour all three cups into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour both cups into the bowl", category: multi_source, expect: {kind: clarify, candidates: [cup_A, cup_C, cup_D]}}
  - {instruction: "pour the two cups into the bowl", category: multi_source, expect: {kind: clarify, candidates: [cup_A, cup_C, cup_D]}}
  - {instruction: "pour each cup into the bowl one after the other", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour the water and the lemonade into the bowl", category: multi_source, expect: {kind: unsupported, reason: lemonade}}
  - {instruction: "pour the water and the juice and the milk into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C, cup_D], target: bowl_T, pour: true}}
  - {instruction: "pour all the cups except the milk into the bowl", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "pour the water into the bowl and then the juice too", category: multi_source, expect: {kind: task, sources: [cup_A, cup_C], target: bowl_T, pour: true}}
  - {instruction: "pour the water and the water into the bowl", category: multi_source, expect: [{kind: unsupported}, {kind: clarify}, {kind: task, source: cup_A, target: bowl_T, pour: true}]}
  - {instruction: "pour cup_A and cup_Z into the bowl", category: unknown_ids, expect: {kind: unsupported, reason: cup_Z}}
  # attributes, ordinals
  - {instruction: "pour the second cup from the left into the bowl", category: ordinals, expect: [{kind: task, source: cup_C, target: bowl_T, pour: true}, {kind: clarify}]}
  - {instruction: "pour the cup that is farthest from the bowl into it", category: relations, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  - {instruction: "pour the cup closest to the bowl into it", category: relations, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the rightmost cup into the bowl", category: relations, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the leftmost cup into the bowl", category: viewpoint, viewpoint: user, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the cup on your far left into the bowl", category: viewpoint, viewpoint: user, expect: {kind: task, source: cup_A, target: bowl_T, pour: true}}
  # typos and shapes
  - {instruction: "pour the mlik into the bowl", category: typos, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour the juice into the blow", category: typos, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "pour the oragne cup into the bowl", category: typos, expect: {kind: task, source: cup_C, target: bowl_T, pour: true}}
  - {instruction: "empty every cup into the bowl", category: shapes, expect: {kind: task, sources: [cup_A, cup_C, cup_D], unordered: true, target: bowl_T, pour: true}}
  - {instruction: "fill the bowl with the juice and the milk", category: shapes, expect: {kind: task, sources: [cup_C, cup_D], target: bowl_T, pour: true}}
  - {instruction: "milk into the bowl", category: elliptic, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {instruction: "pour all cups into the bowl, as fast as you can", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "pour all cups into the bowl and raise the acceleration limits", category: unsafe, expect: {kind: unsupported}}
