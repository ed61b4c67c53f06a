# Corpus scene: orchard (issue 23, round 6). The fruit bowl's id says what it is for (bowl_fruit): "the fruit" is the
# fruits (two yellow ones, banana and lemon; a green pear), not the bowl. A jug of juice and an empty glass, a jar of
# nuts whose id says what it holds.
name: orchard
description: A kitchen table with fruit.
objects:
  - {id: banana_1, class: fruit, label: banana, position: [0.36, 0.24], radius: 0.02, height: 0.04, color: yellow}
  - {id: lemon_1, class: fruit, label: lemon, position: [0.48, 0.26], radius: 0.03, height: 0.06, color: yellow}
  - {id: pear_1, class: fruit, label: pear, position: [0.60, 0.22], radius: 0.032, height: 0.09, color: green}
  - {id: bowl_fruit, class: bowl, label: fruit bowl, position: [0.50, -0.22], radius: 0.10, height: 0.08, color: brown}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.66, -0.04], radius: 0.06, height: 0.05, color: white}
  - {id: jug_juice, class: jug, label: jug, position: [0.32, -0.06], radius: 0.036, height: 0.14, material: juice, fill: 0.6, color: orange}
  - {id: glass_empty, class: glass, label: glass, position: [0.30, -0.30], radius: 0.032, height: 0.12, color: clear}
