# Held-out scene: a lab bench with three beakers in a row, a wide flask, a dish, rice and lentils.
name: lab
description: Lab bench. Three beakers in a row (only the first holds water), a flask too wide to grasp, a dish.
objects:
  - {id: beaker_1, class: glass, label: beaker, position: [0.42, 0.24], radius: 0.03, height: 0.10, material: water, fill: 0.5, color: clear}
  - {id: beaker_2, class: glass, label: beaker, position: [0.42, 0.08], radius: 0.03, height: 0.10, color: clear}
  - {id: beaker_3, class: glass, label: beaker, position: [0.42, -0.08], radius: 0.03, height: 0.10, color: clear}
  - {id: flask_big, class: bottle, label: flask, position: [0.56, -0.24], radius: 0.045, height: 0.20, material: water, fill: 0.8, color: clear}
  - {id: dish_1, class: bowl, label: dish, position: [0.62, 0.12], radius: 0.09, height: 0.04, color: gray}
  - {id: cup_rice, class: cup, position: [0.30, -0.26], radius: 0.035, height: 0.10, material: rice, fill: 0.6, color: brown}
  - {id: jar_lentils, class: cup, label: jar, position: [0.68, -0.08], radius: 0.036, height: 0.11, material: lentils, fill: 0.5, color: green}
