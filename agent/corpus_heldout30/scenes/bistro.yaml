# Held-out-30 scene: a bistro pass. Three white mugs: two of coffee at the back (far from the robot; mug_1 fuller),
# one empty at the front; three glasses of different heights (the tallest empty, then water, the shortest juice);
# one grey bowl; a jar of sweets at the back; a plum.
name: bistro
description: Bistro pass with three white mugs, three glasses, a grey bowl, a jar of sweets and a plum.
objects:
  - {id: mug_1, class: mug, label: mug, position: [0.70, 0.18], radius: 0.036, height: 0.095, material: coffee, fill: 0.6, color: white}
  - {id: mug_2, class: mug, label: mug, position: [0.70, 0.02], radius: 0.036, height: 0.095, material: coffee, fill: 0.4, color: white}
  - {id: mug_3, class: mug, label: mug, position: [0.34, 0.20], radius: 0.036, height: 0.095, color: white}
  - {id: glass_1, class: glass, label: glass, position: [0.50, 0.28], radius: 0.032, height: 0.16, color: clear}
  - {id: glass_2, class: glass, label: glass, position: [0.50, 0.12], radius: 0.032, height: 0.12, material: water, fill: 0.7, color: clear}
  - {id: glass_3, class: glass, label: glass, position: [0.34, 0.04], radius: 0.033, height: 0.09, material: juice, fill: 0.5, color: clear}
  - {id: bowl_grey, class: bowl, label: bowl, position: [0.48, -0.22], radius: 0.09, height: 0.08, color: grey}
  - {id: jar_sweets, class: cup, label: jar, position: [0.70, -0.24], radius: 0.035, height: 0.12, material: candy, fill: 0.6, color: pink}
  - {id: plum_1, class: fruit, label: plum, position: [0.30, -0.28], radius: 0.025, height: 0.05, color: purple}
