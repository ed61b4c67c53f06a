# Corpus scene: loose fruit (two of them yellow), a melon too wide to grasp, a big and a small bowl, a tea box.
name: fruitbowl
description: Fruit to tidy into bowls; the melon is too wide for the gripper.
objects:
  - {id: apple, class: fruit, label: apple, position: [0.40, 0.25], radius: 0.036, height: 0.075, color: red}
  - {id: banana, class: fruit, label: banana, position: [0.52, 0.32], radius: 0.02, height: 0.04, color: yellow}
  - {id: lemon, class: fruit, label: lemon, position: [0.56, 0.12], radius: 0.03, height: 0.06, color: yellow}
  - {id: orange_1, class: fruit, label: orange, position: [0.36, 0.05], radius: 0.037, height: 0.074, color: orange}
  - {id: melon, class: fruit, label: melon, position: [0.70, 0.30], radius: 0.07, height: 0.13, color: green}
  - {id: bowl_big, class: bowl, label: fruit bowl, position: [0.50, -0.22], radius: 0.10, height: 0.08, color: blue}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.30, -0.25], radius: 0.065, height: 0.06, color: white}
  - {id: box_tea, class: box, label: tea box, position: [0.68, -0.02], size: [0.07, 0.07, 0.10], color: green}
