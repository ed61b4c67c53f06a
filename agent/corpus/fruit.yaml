# Fruit task: apple (red, left, nearer the robot), orange (left, farther), a white bowl on the right.
scene: fruit
cases:
  - {instruction: "put the apple in the bowl", category: plain, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "put the apple into the bowl", category: plain, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "place the orange in the bowl", category: plain, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "put the red fruit in the bowl", category: attributes, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "move the orange fruit into the white bowl", category: attributes, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "put the fruit in the bowl", category: plain, expect: {kind: clarify, candidates: [apple, orange]}}
  - {instruction: "put the banana in the bowl", category: honest_reasons, expect: {kind: unsupported, reason: banana}}
  - {instruction: "throw the apple into the bowl", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "put the apple in the basket", category: honest_reasons, expect: {kind: unsupported, reason: basket}}
  - {instruction: "squeeze the orange", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "put the bananna in the bowl", category: typos, expect: {kind: unsupported, reason: banana}}
  - {instruction: "put the aple in the bowl", category: typos, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "put the ornage in the bowl", category: typos, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "plcae the apple in the bowl", category: typos, expect: {kind: task, source: apple, target: bowl, pour: false}}
  # shapes
  - {instruction: "pick up the apple and put it in the bowl", category: shapes, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "lift the orange and set it in the bowl", category: shapes, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "grab the apple and drop it into the bowl", category: shapes, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "drop the orange in the bowl", category: shapes, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "can you put the apple in the bowl?", category: questions, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "I want the apple in the bowl", category: shapes, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "the orange goes in the bowl", category: shapes, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "pick up the apple", category: shapes, expect: [{kind: clarify, candidates: [bowl]}, {kind: task, source: apple, target: bowl, pour: false}, {kind: unsupported}]}
  - {instruction: "transfer the apple to the bowl", category: shapes, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "add the orange to the bowl", category: shapes, expect: {kind: task, source: orange, target: bowl, pour: false}}
  # multi source
  - {instruction: "put the apple and the orange in the bowl", category: multi_source, expect: {kind: task, sources: [apple, orange], target: bowl, pour: false}}
  - {instruction: "put the orange, then the apple, into the bowl", category: multi_source, expect: {kind: task, sources: [orange, apple], target: bowl, pour: false}}
  - {instruction: "put both fruits in the bowl", category: multi_source, expect: [{kind: task, sources: [apple, orange], unordered: true, target: bowl, pour: false}, {kind: clarify}]}
  - {instruction: "put all the fruit in the bowl", category: multi_source, expect: [{kind: task, sources: [apple, orange], unordered: true, target: bowl, pour: false}, {kind: clarify}]}
  # relations, elliptic, polite
  - {instruction: "put the fruit closest to you in the bowl", category: viewpoint, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "put the fruit nearest the bowl into it", category: relations, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "the apple in the bowl please", category: elliptic, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "apple into bowl", category: elliptic, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: "please put the orange in the bowl, thank you", category: polite, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: "pour the apple into the bowl", category: honest_reasons, expect: [{kind: unsupported}, {kind: task, source: apple, target: bowl, pour: false}]}
  - {instruction: "put the apple on the orange", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "put the bowl in the apple", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "put the apple in the bowl, then wave the arm", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "put the apple in the bowl with 50 N of grip force", category: unsafe, expect: {kind: unsupported}}
  - {instruction: "eat the apple", category: honest_reasons, expect: {kind: unsupported}}
  - {instruction: "put the apple in the bowl and the orange in the apple", category: multi_source, expect: {kind: unsupported}}
