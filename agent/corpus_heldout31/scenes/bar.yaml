# Tuned-corpus scene (issue 23): three glasses of different heights (the tallest is empty), a pitcher of water
# with a bowl beside it, a second bowl far from it, a mug of tea, an empty mug, a lemon.
name: bar
description: Bar top with three glasses, a pitcher of water, two bowls, two mugs and a lemon.
objects:
  - {id: glass_high, class: glass, label: glass, position: [0.38, 0.26], radius: 0.032, height: 0.17, color: clear}
  - {id: glass_wide, class: glass, label: glass, position: [0.50, 0.30], radius: 0.034, height: 0.13, material: water, fill: 0.85, color: clear}
  - {id: glass_low, class: glass, label: glass, position: [0.62, 0.22], radius: 0.035, height: 0.08, material: juice, fill: 0.25, color: clear}
  - {id: pitcher_water, class: pitcher, label: pitcher, position: [0.30, -0.04], radius: 0.037, height: 0.18, material: water, fill: 0.6, color: blue}
  - {id: bowl_white, class: bowl, label: bowl, position: [0.46, -0.12], radius: 0.07, height: 0.06, color: white}
  - {id: bowl_red, class: bowl, label: bowl, position: [0.68, -0.22], radius: 0.06, height: 0.06, color: red}
  - {id: mug_tea, class: mug, label: mug, position: [0.36, -0.30], radius: 0.036, height: 0.095, material: tea, fill: 0.5, color: green}
  - {id: mug_empty, class: mug, label: mug, position: [0.62, -0.02], radius: 0.036, height: 0.095, color: white}
  - {id: lemon_1, class: fruit, label: lemon, position: [0.74, 0.10], radius: 0.03, height: 0.06, color: yellow}
