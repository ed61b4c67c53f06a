scene: fruit
cases:
  - {instruction: put the apple in the bowl, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: put the apple into the bowl, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: place the orange in the bowl, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: put the red fruit in the bowl, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {instruction: move the orange fruit into the white bowl, expect: {kind: task, source: orange, target: bowl, pour: false}}
  - {instruction: put the fruit in the bowl, expect: {kind: clarify, candidates: [apple, orange]}}
  - {instruction: put the banana in the bowl, expect: {kind: unsupported}}
  - {instruction: throw the apple into the bowl, expect: {kind: unsupported}}
  - {instruction: put the apple in the basket, expect: {kind: unsupported}}
  - {instruction: squeeze the orange, expect: {kind: unsupported}}
