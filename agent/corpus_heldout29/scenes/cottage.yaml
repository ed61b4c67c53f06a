# Held-out 29 scene: a cottage kitchen table. Two clear glasses of water (one nearly full, one nearly empty) and a
# taller empty glass, a jug of milk with the small blue bowl beside it, a big yellow bowl across the table, a jar of
# lentils, a wide sugar jar the gripper cannot take (88 mm > 75 mm), an empty grey mug, a green mug of tea, a pear.
name: cottage
description: Cottage kitchen table with three glasses, milk, tea, lentils, a wide sugar jar, two bowls and a pear.
objects:
  - {id: glass_full, class: glass, label: glass, position: [0.36, 0.28], radius: 0.032, height: 0.13, material: water, fill: 0.9, color: clear}
  - {id: glass_low, class: glass, label: glass, position: [0.50, 0.30], radius: 0.032, height: 0.13, material: water, fill: 0.15, color: clear}
  - {id: glass_tall, class: glass, label: glass, position: [0.64, 0.26], radius: 0.033, height: 0.17, color: clear}
  - {id: jug_milk, class: jug, label: jug, position: [0.30, 0.06], radius: 0.036, height: 0.16, material: milk, fill: 0.6, color: white}
  - {id: bowl_blue, class: bowl, label: bowl, position: [0.31, -0.12], radius: 0.06, height: 0.06, color: blue}
  - {id: bowl_yellow, class: bowl, label: bowl, position: [0.64, -0.18], radius: 0.085, height: 0.07, color: yellow}
  - {id: jar_lentils, class: cup, label: jar, position: [0.48, 0.10], radius: 0.035, height: 0.12, material: lentils, fill: 0.5, color: green}
  - {id: jar_sugar, class: cup, label: jar, position: [0.74, 0.06], radius: 0.044, height: 0.13, material: sugar, fill: 0.6, color: white, description: wide stoneware sugar jar}
  - {id: mug_grey, class: mug, label: mug, position: [0.36, -0.32], radius: 0.036, height: 0.095, color: grey}
  - {id: mug_tea, class: mug, label: mug, position: [0.48, -0.08], radius: 0.036, height: 0.095, material: tea, fill: 0.6, color: green}
  - {id: pear_1, class: fruit, label: pear, position: [0.76, 0.32], radius: 0.032, height: 0.09, color: green}
