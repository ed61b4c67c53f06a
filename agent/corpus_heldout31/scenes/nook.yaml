# Held-out scene (issue 23, heldout31): a breakfast nook. A teapot of tea and a jug of milk, each with an alike white
# bowl beside it (bowl_a beside the teapot, bowl_b beside the milk jug; the ids do not say which), a bottle of juice in the middle,
# an empty pink cup, a white cup with some water, an empty glass and a pear.
name: nook
description: A breakfast nook with tea, milk, juice, two alike white bowls, two cups, a glass and a pear.
objects:
  - {id: teapot_1, class: pitcher, label: teapot, position: [0.36, 0.26], radius: 0.037, height: 0.14, material: tea, fill: 0.6, color: brown}
  - {id: jug_milk, class: jug, label: jug, position: [0.62, 0.24], radius: 0.035, height: 0.15, material: milk, fill: 0.5, color: white}
  - {id: bowl_a, class: bowl, label: bowl, position: [0.36, 0.10], radius: 0.06, height: 0.06, color: white}
  - {id: bowl_b, class: bowl, label: bowl, position: [0.62, 0.08], radius: 0.06, height: 0.06, color: white}
  - {id: bottle_juice, class: bottle, label: bottle, position: [0.50, -0.06], radius: 0.03, height: 0.20, material: juice, fill: 0.6, color: orange}
  - {id: cup_pink, class: cup, label: cup, position: [0.40, -0.24], radius: 0.034, height: 0.09, color: pink}
  - {id: cup_white, class: cup, label: cup, position: [0.62, -0.22], radius: 0.034, height: 0.09, material: water, fill: 0.4, color: white}
  - {id: glass_empty, class: glass, label: glass, position: [0.28, -0.06], radius: 0.032, height: 0.12, color: clear}
  - {id: pear_1, class: fruit, label: pear, position: [0.74, -0.04], radius: 0.032, height: 0.09, color: green}
