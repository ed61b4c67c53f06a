# Held-out 28 scene: a galley counter. Three mugs alike in size (blue: coffee nearly full, at the front; green:
# coffee nearly empty, and yellow: tea, both at the back), three glasses of different heights (the tallest is
# EMPTY; the middle one holds water, the shortest juice), a jug of milk with the big red bowl beside it, a small
# white bowl at the back, a rice jar too wide for the gripper (90 mm > 75 mm) and an apple.
name: galley
description: Galley counter with three mugs, three glasses, a milk jug, two bowls, a wide rice jar and an apple.
objects:
  - {id: mug_blue, class: mug, label: mug, position: [0.34, 0.30], radius: 0.036, height: 0.095, material: coffee, fill: 0.9, color: blue}
  - {id: mug_green, class: mug, label: mug, position: [0.66, 0.28], radius: 0.036, height: 0.095, material: coffee, fill: 0.12, color: green}
  - {id: mug_yellow, class: mug, label: mug, position: [0.68, 0.12], radius: 0.036, height: 0.095, material: tea, fill: 0.5, color: yellow}
  - {id: glass_tall, class: glass, label: glass, position: [0.42, 0.14], radius: 0.032, height: 0.17, color: clear}
  - {id: glass_mid, class: glass, label: glass, position: [0.54, 0.18], radius: 0.033, height: 0.12, material: water, fill: 0.6, color: clear}
  - {id: glass_short, class: glass, label: glass, position: [0.30, 0.06], radius: 0.034, height: 0.085, material: juice, fill: 0.7, color: clear}
  - {id: jug_milk, class: jug, label: jug, position: [0.44, -0.08], radius: 0.037, height: 0.15, material: milk, fill: 0.7, color: white}
  - {id: bowl_red, class: bowl, label: bowl, position: [0.44, -0.26], radius: 0.085, height: 0.07, color: red}
  - {id: bowl_white, class: bowl, label: bowl, position: [0.72, -0.14], radius: 0.055, height: 0.05, color: white}
  - {id: jar_rice, class: cup, label: jar, position: [0.28, -0.12], radius: 0.045, height: 0.13, material: rice, fill: 0.6, color: clear, description: wide rice jar}
  - {id: apple_1, class: fruit, label: apple, position: [0.74, 0.40], radius: 0.036, height: 0.075, color: green}
