# T4 complex cluttered scene: distractors, tight clearances, a tall obstacle between source and target.
name: t4
description: Cluttered pour. Pour cup_A (water) into cup_B past the tall box between them.
objects:
  - {id: cup_A, class: cup, position: [0.45, 0.20], radius: 0.035, height: 0.10, material: water, fill: 0.6, color: blue}
  - {id: cup_B, class: cup, position: [0.45, -0.20], radius: 0.035, height: 0.10, color: white}
  - {id: tall_box, class: obstacle, position: [0.47, 0.0], size: [0.08, 0.08, 0.40], color: gray, description: tall cereal box}
  - {id: bottle_1, class: bottle, position: [0.60, 0.26], radius: 0.03, height: 0.22, material: water, fill: 0.9, color: green}
  - {id: mug_1, class: mug, position: [0.33, 0.30], radius: 0.04, height: 0.09, color: red}
  - {id: box_1, class: box, position: [0.60, -0.12], size: [0.08, 0.12, 0.08], color: yellow}
  - {id: cup_C, class: cup, position: [0.31, -0.26], radius: 0.035, height: 0.10, color: white}
  - {id: bowl_1, class: bowl, position: [0.64, 0.08], radius: 0.06, height: 0.06, color: green}
