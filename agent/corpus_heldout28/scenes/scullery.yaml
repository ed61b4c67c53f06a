# Held-out 28 scene: a scullery shelf. Two green bowls alike, told apart by what stands beside them: one beside the
# jug of milk (robot's left), one beside the jug of water (robot's right); the milk jug is shorter (15 cm) than the
# water jug (20 cm). A bottle of water (so "the water" is two containers), a teapot of tea, two alike empty white
# cups at the back (left and right), a glass of orange juice and an orange.
name: scullery
description: Scullery shelf with two jugs, two green bowls, a bottle of water, a teapot, two white cups, juice and an orange.
objects:
  - {id: jug_milk, class: jug, label: jug, position: [0.36, 0.22], radius: 0.036, height: 0.15, material: milk, fill: 0.6, color: white}
  - {id: jug_water, class: jug, label: jug, position: [0.36, -0.22], radius: 0.036, height: 0.20, material: water, fill: 0.7, color: blue}
  - {id: bowl_left, class: bowl, label: bowl, position: [0.50, 0.26], radius: 0.065, height: 0.06, color: green}
  - {id: bowl_right, class: bowl, label: bowl, position: [0.50, -0.26], radius: 0.065, height: 0.06, color: green}
  - {id: bottle_water, class: bottle, label: bottle, position: [0.24, -0.42], radius: 0.03, height: 0.22, material: water, fill: 0.9, color: clear}
  - {id: teapot_1, class: pitcher, label: teapot, position: [0.28, 0.0], radius: 0.037, height: 0.14, material: tea, fill: 0.5, color: brown}
  - {id: cup_left, class: cup, label: cup, position: [0.68, 0.10], radius: 0.034, height: 0.09, color: white}
  - {id: cup_right, class: cup, label: cup, position: [0.68, -0.10], radius: 0.034, height: 0.09, color: white}
  - {id: glass_oj, class: glass, label: glass, position: [0.78, 0.34], radius: 0.033, height: 0.12, material: juice, fill: 0.5, color: clear}
  - {id: orange_1, class: fruit, label: orange, position: [0.80, -0.34], radius: 0.037, height: 0.074, color: orange}
