# Held-out 29 scene: a canteen tray. Four mugs in two rows: at the front (near the robot) a red mug of coffee on the
# robot's left and an empty white mug on its right; at the back a blue mug of tea (left) and a green mug of milk
# (right). A bottle of juice with the big white bowl beside it, a small orange bowl far from it, a jar of rice, an
# empty paper cup, an apple.
name: canteen
description: Canteen tray with four mugs in two rows, a bottle of juice, two bowls, a jar of rice, a paper cup and an apple.
objects:
  - {id: mug_red, class: mug, label: mug, position: [0.34, 0.16], radius: 0.036, height: 0.095, material: coffee, fill: 0.6, color: red}
  - {id: mug_white, class: mug, label: mug, position: [0.34, 0.02], radius: 0.036, height: 0.095, color: white}
  - {id: mug_blue, class: mug, label: mug, position: [0.56, 0.16], radius: 0.036, height: 0.095, material: tea, fill: 0.5, color: blue}
  - {id: mug_green, class: mug, label: mug, position: [0.56, 0.02], radius: 0.036, height: 0.095, material: milk, fill: 0.4, color: green}
  - {id: bottle_juice, class: bottle, label: bottle, position: [0.30, -0.14], radius: 0.03, height: 0.22, material: juice, fill: 0.7, color: orange}
  - {id: bowl_big, class: bowl, label: bowl, position: [0.44, -0.24], radius: 0.09, height: 0.08, color: white}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.70, -0.20], radius: 0.05, height: 0.05, color: orange}
  - {id: jar_rice, class: cup, label: jar, position: [0.46, 0.32], radius: 0.035, height: 0.11, material: rice, fill: 0.5, color: clear}
  - {id: cup_paper, class: cup, label: paper cup, position: [0.72, 0.08], radius: 0.03, height: 0.08, color: white}
  - {id: apple_1, class: fruit, label: apple, position: [0.74, 0.30], radius: 0.036, height: 0.075, color: red}
