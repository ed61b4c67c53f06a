# Held-out scene (issue 23, heldout31): a deli counter. Three glasses of three heights (the tallest EMPTY, the middle
# one nearly full of juice, the short one nearly empty of water), a bottle of water (so "the water" is two things),
# two mugs at the back (tea in the blue, coffee in the yellow), an empty white mug at the front, a big and a little
# bowl (both empty) and an apple.
name: deli
description: A deli counter with three glasses, a bottle of water, three mugs, two bowls and an apple.
objects:
  - {id: glass_tall, class: glass, label: glass, position: [0.40, 0.28], radius: 0.032, height: 0.16, color: clear}
  - {id: glass_mid, class: glass, label: glass, position: [0.52, 0.30], radius: 0.033, height: 0.12, material: juice, fill: 0.92, color: clear}
  - {id: glass_short, class: glass, label: glass, position: [0.64, 0.26], radius: 0.034, height: 0.085, material: water, fill: 0.1, color: clear}
  - {id: bottle_water, class: bottle, label: bottle, position: [0.30, 0.14], radius: 0.03, height: 0.22, material: water, fill: 0.7, color: green}
  - {id: mug_blue, class: mug, label: mug, position: [0.68, 0.06], radius: 0.036, height: 0.095, material: tea, fill: 0.5, color: blue}
  - {id: mug_yellow, class: mug, label: mug, position: [0.68, -0.10], radius: 0.036, height: 0.095, material: coffee, fill: 0.6, color: yellow}
  - {id: mug_white, class: mug, label: mug, position: [0.34, -0.02], radius: 0.036, height: 0.095, color: white}
  - {id: bowl_big, class: bowl, label: bowl, position: [0.46, -0.24], radius: 0.09, height: 0.08, color: white}
  - {id: bowl_little, class: bowl, label: bowl, position: [0.66, -0.30], radius: 0.05, height: 0.05, color: red}
  - {id: apple_1, class: fruit, label: apple, position: [0.30, -0.32], radius: 0.036, height: 0.075, color: red}
