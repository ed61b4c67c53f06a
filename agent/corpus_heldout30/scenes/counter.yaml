# Tuned-corpus scene (issue 23, round 2): vessels called by their own names (teapot, carafe, tumbler, jar, cereal
# bowl) on top of the proxy classes, a small empty cup, two empty bowls of different sizes and a banana.
name: counter
description: Kitchen counter with a teapot, a carafe of water, a tumbler of juice, a jar of rice, two bowls, a cup and a banana.
objects:
  - {id: teapot_1, class: pitcher, label: teapot, position: [0.32, 0.24], radius: 0.036, height: 0.14, material: tea, fill: 0.6, color: white}
  - {id: carafe_1, class: jug, label: carafe, position: [0.50, 0.28], radius: 0.033, height: 0.22, material: water, fill: 0.7, color: clear}
  - {id: tumbler_1, class: glass, label: tumbler, position: [0.62, 0.14], radius: 0.033, height: 0.10, material: juice, fill: 0.5, color: clear}
  - {id: jar_rice, class: cup, label: jar, position: [0.40, -0.02], radius: 0.035, height: 0.12, material: rice, fill: 0.6, color: clear}
  - {id: bowl_big, class: bowl, label: bowl, position: [0.52, -0.20], radius: 0.075, height: 0.07, color: white}
  - {id: bowl_cereal, class: bowl, label: cereal bowl, position: [0.70, -0.06], radius: 0.055, height: 0.06, color: yellow}
  - {id: cup_small, class: cup, label: cup, position: [0.34, -0.28], radius: 0.03, height: 0.07, color: black}
  - {id: banana_1, class: fruit, label: banana, position: [0.74, 0.30], radius: 0.02, height: 0.04, color: yellow}
