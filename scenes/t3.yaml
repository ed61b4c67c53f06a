# T3 multi-material pour: a liquid, a granular and a discrete material, each into its own target.
name: t3
description: Multi-material pour. Water, coffee beans and eggs in three containers; two empty targets.
objects:
  - {id: cup_water, class: cup, position: [0.36, 0.28], radius: 0.034, height: 0.10, material: water, fill: 0.6, color: blue}
  - {id: cup_beans, class: cup, position: [0.52, 0.24], radius: 0.034, height: 0.10, material: coffee_beans, fill: 0.7, color: brown}
  - {id: mug_eggs, class: mug, position: [0.62, 0.05], radius: 0.036, height: 0.095, material: eggs, fill: 0.5, color: yellow}
  - {id: bowl_big, class: bowl, position: [0.48, -0.20], radius: 0.085, height: 0.07, color: white}
  - {id: cup_target, class: cup, position: [0.30, -0.28], radius: 0.036, height: 0.10, color: red}
