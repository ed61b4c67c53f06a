# Held-out scene (heldout24): a cafe counter. Two mugs of coffee at the back (black nearly full, grey nearly
# empty), a mug of tea and an empty white mug at the front, a jug of milk with a small red bowl beside it, a big
# blue bowl far from the jug, a glass of water beside the black mug and an empty glass near the jug.
name: cafe
description: Cafe counter with four mugs, a milk jug, two bowls and two glasses.
objects:
  - {id: mug_black, class: mug, label: mug, position: [0.70, 0.24], radius: 0.036, height: 0.095, material: coffee, fill: 0.9, color: black}
  - {id: mug_grey, class: mug, label: mug, position: [0.70, 0.04], radius: 0.036, height: 0.095, material: coffee, fill: 0.15, color: gray}
  - {id: mug_green, class: mug, label: mug, position: [0.34, 0.30], radius: 0.036, height: 0.095, material: tea, fill: 0.5, color: green}
  - {id: mug_white, class: mug, label: mug, position: [0.34, 0.12], radius: 0.036, height: 0.095, color: white}
  - {id: jug_milk, class: jug, label: jug, position: [0.48, -0.06], radius: 0.036, height: 0.18, material: milk, fill: 0.5, color: white}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.48, -0.21], radius: 0.06, height: 0.05, color: red}
  - {id: bowl_big, class: bowl, label: bowl, position: [0.70, -0.30], radius: 0.09, height: 0.07, color: blue}
  - {id: glass_water, class: glass, label: glass, position: [0.58, 0.30], radius: 0.032, height: 0.13, material: water, fill: 0.7, color: clear}
  - {id: glass_empty, class: glass, label: glass, position: [0.32, -0.12], radius: 0.032, height: 0.13, color: clear}
