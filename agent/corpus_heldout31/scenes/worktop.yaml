# Held-out scene (issue 23, heldout31): a baking worktop. Two jars (rice nearly full-ish, lentils nearly empty), a
# sugar tin too wide for the gripper (90 mm > 75 mm), a jug of milk, a mug of coffee and an empty green mug, three
# empty bowls of three sizes (mixing bowl > blue > white) and a lemon.
name: worktop
description: A baking worktop with jars, a wide sugar tin, milk, coffee, an empty mug, three bowls and a lemon.
objects:
  - {id: jar_rice, class: cup, label: jar, position: [0.36, 0.26], radius: 0.036, height: 0.12, material: rice, fill: 0.7, color: clear}
  - {id: jar_lentils, class: cup, label: jar, position: [0.50, 0.28], radius: 0.034, height: 0.11, material: lentils, fill: 0.15, color: clear}
  - {id: tin_sugar, class: cup, label: sugar tin, position: [0.64, 0.24], radius: 0.045, height: 0.10, material: sugar, fill: 0.6, color: silver}
  - {id: jug_milk, class: jug, label: jug, position: [0.32, 0.02], radius: 0.036, height: 0.16, material: milk, fill: 0.85, color: white}
  - {id: mug_coffee, class: mug, label: mug, position: [0.46, 0.06], radius: 0.036, height: 0.095, material: coffee, fill: 0.5, color: red}
  - {id: mug_green, class: mug, label: mug, position: [0.60, 0.04], radius: 0.036, height: 0.10, color: green}
  - {id: bowl_mixing, class: bowl, label: mixing bowl, position: [0.48, -0.22], radius: 0.10, height: 0.09, color: silver}
  - {id: bowl_blue, class: bowl, label: bowl, position: [0.70, -0.16], radius: 0.06, height: 0.06, color: blue}
  - {id: bowl_white, class: bowl, label: bowl, position: [0.32, -0.28], radius: 0.052, height: 0.05, color: white}
  - {id: lemon_1, class: fruit, label: lemon, position: [0.74, 0.10], radius: 0.03, height: 0.06, color: yellow}
