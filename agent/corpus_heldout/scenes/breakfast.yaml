# Held-out scene: a breakfast table.
name: breakfast
description: Breakfast table with a cereal bowl, milk, orange juice, coffee, an empty mug, a sugar pot, a banana, a cereal box.
objects:
  - {id: bowl_cereal, class: bowl, label: cereal bowl, position: [0.50, -0.20], radius: 0.08, height: 0.07, color: white}
  - {id: jug_milk, class: jug, label: milk jug, position: [0.35, -0.30], radius: 0.036, height: 0.18, material: milk, fill: 0.7, color: white}
  - {id: glass_oj, class: glass, label: glass, position: [0.40, 0.20], radius: 0.033, height: 0.13, material: juice, fill: 0.8, color: orange}
  - {id: mug_coffee, class: mug, label: mug, position: [0.55, 0.22], radius: 0.036, height: 0.095, material: coffee, fill: 0.6, color: black}
  - {id: mug_blue, class: mug, label: mug, position: [0.60, -0.01], radius: 0.036, height: 0.095, color: blue}
  - {id: pot_sugar, class: cup, label: sugar pot, position: [0.30, 0.06], radius: 0.035, height: 0.08, material: sugar, fill: 0.4, color: white}
  - {id: banana_1, class: fruit, label: banana, position: [0.70, 0.28], radius: 0.02, height: 0.04, color: yellow}
  - {id: box_cereal, class: box, label: cereal box, position: [0.72, -0.22], size: [0.06, 0.20, 0.25], color: red}
