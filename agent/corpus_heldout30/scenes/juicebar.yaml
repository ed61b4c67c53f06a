# Held-out-30 scene: a juice bar. Two cups of juice (orange: nearly full; yellow: nearly empty), an empty white cup, a
# bottle of water, a pint glass of milk 84 mm across (too wide to grasp), an empty small glass, a pitcher of tea, a
# big white bowl and a small red bowl, a lime and an apple.
name: juicebar
description: Juice bar counter; two cups hold juice; the pint glass is too wide for the gripper.
objects:
  - {id: cup_orange, class: cup, label: cup, position: [0.36, 0.28], radius: 0.034, height: 0.10, material: juice, fill: 0.9, color: orange}
  - {id: cup_yellow, class: cup, label: cup, position: [0.50, 0.30], radius: 0.034, height: 0.10, material: juice, fill: 0.15, color: yellow}
  - {id: cup_white, class: cup, label: cup, position: [0.64, 0.24], radius: 0.034, height: 0.10, color: white}
  - {id: bottle_water, class: bottle, label: bottle, position: [0.30, 0.10], radius: 0.03, height: 0.22, material: water, fill: 0.35, color: blue}
  - {id: glass_pint, class: glass, label: pint glass, position: [0.46, 0.08], radius: 0.042, height: 0.15, material: milk, fill: 0.5, color: clear}
  - {id: glass_small, class: glass, label: glass, position: [0.60, 0.06], radius: 0.032, height: 0.11, color: clear}
  - {id: pitcher_tea, class: pitcher, label: pitcher, position: [0.34, -0.12], radius: 0.037, height: 0.18, material: tea, fill: 0.45, color: green}
  - {id: bowl_big, class: bowl, label: bowl, position: [0.50, -0.24], radius: 0.09, height: 0.08, color: white}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.70, -0.14], radius: 0.05, height: 0.05, color: red}
  - {id: lime_1, class: fruit, label: lime, position: [0.74, 0.20], radius: 0.025, height: 0.05, color: green}
  - {id: apple_1, class: fruit, label: apple, position: [0.30, -0.30], radius: 0.036, height: 0.075, color: red}
