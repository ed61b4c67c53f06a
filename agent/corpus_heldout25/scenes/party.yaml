# Held-out scene (heldout25): a party table. A jug of juice and a green bottle of water on the left, a big bottle
# of water too wide for the gripper (92 mm > 75 mm), four glasses in two rows (front: the tallest, empty, on the
# left and a short empty one on the right; back: juice (30 %) on the left, tea (50 %, fuller) on the right, the shortest), a punch bowl,
# a small black bowl at the back, a red paper cup (empty) and a white paper cup of sweets, an orange.
name: party
description: Party table. Juice jug, two water bottles (one too wide), four glasses in two rows, a punch bowl, a small bowl, two paper cups, an orange.
objects:
  - {id: jug_juice, class: jug, label: jug, position: [0.32, 0.20], radius: 0.036, height: 0.20, material: juice, fill: 0.7, color: clear}
  - {id: bottle_water, class: bottle, label: bottle, position: [0.44, 0.32], radius: 0.030, height: 0.24, material: water, fill: 0.9, color: green}
  - {id: bottle_big, class: bottle, label: bottle, position: [0.56, 0.36], radius: 0.046, height: 0.30, material: water, fill: 0.8, color: clear}
  - {id: glass_1, class: glass, label: glass, position: [0.40, 0.06], radius: 0.032, height: 0.14, color: clear}
  - {id: glass_2, class: glass, label: glass, position: [0.40, -0.08], radius: 0.033, height: 0.10, color: clear}
  - {id: glass_3, class: glass, label: glass, position: [0.62, 0.08], radius: 0.033, height: 0.12, material: juice, fill: 0.3, color: clear}
  - {id: glass_4, class: glass, label: glass, position: [0.62, -0.08], radius: 0.034, height: 0.09, material: tea, fill: 0.5, color: clear}
  - {id: bowl_punch, class: bowl, label: punch bowl, position: [0.52, -0.28], radius: 0.10, height: 0.09, color: clear}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.74, 0.20], radius: 0.05, height: 0.05, color: black}
  - {id: cup_red, class: cup, label: paper cup, position: [0.30, -0.14], radius: 0.030, height: 0.09, color: red}
  - {id: cup_sweets, class: cup, label: paper cup, position: [0.30, -0.32], radius: 0.030, height: 0.09, material: candy, fill: 0.5, color: white}
  - {id: orange_1, class: fruit, label: orange, position: [0.76, 0.00], radius: 0.037, height: 0.074, color: orange}
