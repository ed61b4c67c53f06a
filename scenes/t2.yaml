# T2 multi-source pour: three cups, each poured in turn into one bowl.
name: t2
description: Multi-source pour. Pour cup_A, cup_C and cup_D into bowl_T.
objects:
  - {id: cup_A, class: cup, position: [0.38, 0.26], radius: 0.033, height: 0.10, material: water, fill: 0.5, color: blue}
  - {id: cup_C, class: cup, position: [0.55, 0.20], radius: 0.033, height: 0.10, material: juice, fill: 0.5, color: orange}
  - {id: cup_D, class: cup, position: [0.30, -0.30], radius: 0.033, height: 0.10, material: milk, fill: 0.4, color: white}
  - {id: bowl_T, class: bowl, position: [0.50, -0.12], radius: 0.08, height: 0.07, color: green}
