# Corpus scene: four white cups in a row (an even row: "the middle one" is two cups) and a green bowl behind.
name: row4
description: Four white cups in a row; the outer two hold water and milk, the inner two are empty.
objects:
  - {id: cup_a, class: cup, position: [0.48, 0.24], radius: 0.034, height: 0.10, material: water, fill: 0.6, color: white}
  - {id: cup_b, class: cup, position: [0.48, 0.08], radius: 0.034, height: 0.10, color: white}
  - {id: cup_c, class: cup, position: [0.48, -0.08], radius: 0.034, height: 0.10, color: white}
  - {id: cup_d, class: cup, position: [0.48, -0.24], radius: 0.034, height: 0.10, material: milk, fill: 0.4, color: white}
  - {id: bowl_1, class: bowl, position: [0.70, 0.00], radius: 0.07, height: 0.06, color: green}
