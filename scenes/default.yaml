# Default demo scene: a cup of water on the robot's left, an empty cup on its right, a bowl and a bottle.
name: default
description: Demo. "pour the water into the cup on the right".
objects:
  - {id: cup_water, class: cup, position: [0.42, 0.22], radius: 0.035, height: 0.10, material: water, fill: 0.6, color: blue}
  - {id: cup_red, class: cup, position: [0.45, -0.20], radius: 0.035, height: 0.10, color: red}
  - {id: bowl_green, class: bowl, position: [0.62, 0.02], radius: 0.07, height: 0.06, color: green}
  - {id: bottle_juice, class: bottle, position: [0.30, 0.36], radius: 0.03, height: 0.20, material: juice, fill: 0.8, color: orange}
