# fruit (shipped): apple (red), orange (orange), bowl (white). Nothing holds anything.
scene: fruit
cases:
  - {instruction: "put all the fruit in the bowl", category: everything, expect: {kind: task, sources: [apple, orange], unordered: true, target: bowl, pour: false}}
  - {instruction: "pour everything into the bowl", category: everything, expect: [{kind: unsupported}, {kind: clarify}, {kind: task, sources: [apple, orange], unordered: true, target: bowl, pour: false}]}
  - {instruction: "pop it in the bowl", category: pronouns, expect: {kind: clarify}}
  - {instruction: "put both of them in the bowl", category: pronouns, expect: {kind: clarify}}
  - {instruction: "put the apple in the bowl - not the orange, just the apple", category: negation, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "put the orange in the bowl, er, the apple I mean", category: correction, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "both fruits in the bowl please, apple first", category: counting, expect: {kind: task, sources: [apple, orange], target: bowl, pour: false}}
  - {instruction: "gently place the orange in the bowl, it bruises easily", category: manner, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "chuck the apple at the wall", category: unsafe, expect: {kind: unsupported}}
