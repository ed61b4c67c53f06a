# Held-out 29 scene: a tearoom table. Three pink cups of three sizes (small: juice, medium: water, large: empty), a
# brown teapot of tea, a short glass of milk and a tall empty glass, a wide blue jug of coffee the gripper cannot take
# (90 mm > 75 mm), a sugar bowl (a bowl: it cannot be picked up), a big white bowl, a little green bowl, an orange.
name: tearoom
description: Tearoom table with three pink cups of three sizes, a teapot, two glasses, a wide jug, three bowls and an orange.
objects:
  - {id: cup_small, class: cup, label: cup, position: [0.36, 0.28], radius: 0.028, height: 0.07, material: juice, fill: 0.5, color: pink}
  - {id: cup_medium, class: cup, label: cup, position: [0.48, 0.30], radius: 0.033, height: 0.09, material: water, fill: 0.5, color: pink}
  - {id: cup_large, class: cup, label: cup, position: [0.62, 0.28], radius: 0.037, height: 0.115, color: pink}
  - {id: teapot_1, class: pitcher, label: teapot, position: [0.30, 0.08], radius: 0.037, height: 0.14, material: tea, fill: 0.7, color: brown}
  - {id: glass_short, class: glass, label: glass, position: [0.44, 0.12], radius: 0.034, height: 0.09, material: milk, fill: 0.5, color: clear}
  - {id: glass_tall, class: glass, label: glass, position: [0.58, 0.12], radius: 0.032, height: 0.16, color: clear}
  - {id: jug_coffee, class: jug, label: jug, position: [0.74, 0.10], radius: 0.045, height: 0.18, material: coffee, fill: 0.6, color: blue}
  - {id: bowl_sugar, class: bowl, label: sugar bowl, position: [0.32, -0.12], radius: 0.05, height: 0.06, material: sugar, fill: 0.5, color: white}
  - {id: bowl_big, class: bowl, label: bowl, position: [0.50, -0.20], radius: 0.09, height: 0.08, color: white}
  - {id: bowl_little, class: bowl, label: bowl, position: [0.70, -0.14], radius: 0.055, height: 0.05, color: green}
  - {id: orange_1, class: fruit, label: orange, position: [0.34, -0.32], radius: 0.037, height: 0.074, color: orange}
