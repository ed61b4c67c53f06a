# Corpus scene: drinks. A tall glass and a jug of water (two waters), a short glass of juice, a half-full cup
# of tea, a bottle of milk, an empty yellow mug and an empty white cup.
name: drinks
description: Drinks on a tray; two containers hold water.
objects:
  - {id: glass_tall, class: glass, label: glass, position: [0.40, 0.26], radius: 0.033, height: 0.15, material: water, fill: 0.6, color: clear}
  - {id: glass_short, class: glass, label: glass, position: [0.52, 0.20], radius: 0.035, height: 0.09, material: juice, fill: 0.7, color: clear}
  - {id: cup_tea, class: cup, label: teacup, position: [0.62, 0.02], radius: 0.035, height: 0.08, material: tea, fill: 0.5, color: green}
  - {id: jug_water, class: jug, label: jug, position: [0.34, -0.05], radius: 0.036, height: 0.20, material: water, fill: 0.9, color: blue}
  - {id: mug_empty, class: mug, label: mug, position: [0.46, -0.22], radius: 0.036, height: 0.095, color: yellow}
  - {id: cup_empty, class: cup, label: cup, position: [0.62, -0.18], radius: 0.035, height: 0.09, color: white}
  - {id: bottle_milk, class: bottle, label: milk bottle, position: [0.30, -0.32], radius: 0.03, height: 0.20, material: milk, fill: 0.8, color: white}
