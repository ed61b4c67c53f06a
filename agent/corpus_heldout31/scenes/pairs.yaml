# Corpus scene: two alike empty white cups told apart only by where they stand (next to the bowl / between
# the bowl and the bottle), a bottle of water, a mug of milk and a box at the back.
name: pairs
description: Two identical white cups; relations tell them apart.
objects:
  - {id: bowl_g, class: bowl, position: [0.56, 0.22], radius: 0.07, height: 0.06, color: green}
  - {id: cup_1, class: cup, position: [0.40, 0.22], radius: 0.034, height: 0.10, color: white}
  - {id: cup_2, class: cup, position: [0.56, -0.01], radius: 0.034, height: 0.10, color: white}
  - {id: bottle_b, class: bottle, position: [0.56, -0.24], radius: 0.03, height: 0.20, material: water, fill: 0.7, color: blue}
  - {id: mug_m, class: mug, position: [0.36, -0.22], radius: 0.036, height: 0.095, material: milk, fill: 0.5, color: red}
  - {id: box_1, class: box, position: [0.74, 0.06], size: [0.06, 0.06, 0.10], color: yellow}
