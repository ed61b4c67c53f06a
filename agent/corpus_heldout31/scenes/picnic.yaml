# Corpus scene: picnic (issue 23, round 4). Three glasses a little apart in height (14, 12.5 and 11 cm: the tallest
# empty, juice, water), a flask of tea, a jug of milk, a mug of coffee with two bowls about as near it by their rims
# (the blue bowl clearly nearer by where it stands), a paper cup and an apple.
name: picnic
description: A picnic spread on a table.
objects:
  - {id: glass_tall, class: glass, label: glass, position: [0.40, 0.24], radius: 0.032, height: 0.14, color: clear}
  - {id: glass_mid, class: glass, label: glass, position: [0.52, 0.26], radius: 0.032, height: 0.125, material: juice, fill: 0.4, color: clear}
  - {id: glass_short, class: glass, label: glass, position: [0.64, 0.22], radius: 0.033, height: 0.11, material: water, fill: 0.5, color: clear}
  - {id: flask_tea, class: bottle, label: flask, position: [0.32, 0.08], radius: 0.033, height: 0.18, material: tea, fill: 0.7, color: green}
  - {id: jug_milk, class: jug, label: jug, position: [0.46, 0.06], radius: 0.036, height: 0.14, material: milk, fill: 0.6, color: white}
  - {id: mug_coffee, class: mug, label: mug, position: [0.30, -0.08], radius: 0.036, height: 0.095, material: coffee, fill: 0.5, color: red}
  - {id: bowl_blue, class: bowl, label: bowl, position: [0.36, -0.26], radius: 0.055, height: 0.06, color: blue}
  - {id: bowl_wide, class: bowl, label: bowl, position: [0.50, -0.20], radius: 0.095, height: 0.08, color: white}
  - {id: cup_paper, class: cup, label: paper cup, position: [0.70, -0.24], radius: 0.03, height: 0.09, color: red}
  - {id: apple_1, class: fruit, label: apple, position: [0.72, 0.04], radius: 0.036, height: 0.075, color: red}
