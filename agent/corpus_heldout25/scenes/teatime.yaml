# Held-out scene (heldout25): an afternoon tea tray. A teapot and a milk jug, two empty teacups (blue on the
# left, a smaller pink one on the right), two mugs of coffee at the back (green nearly full, yellow a third
# full), a tall empty white mug at the front, a sugar pot, two empty bowls (a small one beside the milk jug,
# a big grey one at the front right), a lemon and a biscuit tin too wide for the gripper (100 mm > 75 mm).
name: teatime
description: Tea tray. Teapot, milk jug, two empty teacups, two coffees at the back, an empty tall mug, sugar, two bowls, a lemon, a wide biscuit tin.
objects:
  - {id: teapot_1, class: pitcher, label: teapot, position: [0.34, 0.26], radius: 0.037, height: 0.15, material: tea, fill: 0.8, color: white}
  - {id: jug_milk, class: jug, label: milk jug, position: [0.46, 0.30], radius: 0.030, height: 0.12, material: milk, fill: 0.5, color: white}
  - {id: cup_blue, class: cup, label: teacup, position: [0.36, 0.08], radius: 0.034, height: 0.08, color: blue}
  - {id: cup_pink, class: cup, label: teacup, position: [0.36, -0.10], radius: 0.031, height: 0.07, color: pink}
  - {id: pot_sugar, class: cup, label: sugar pot, position: [0.50, 0.06], radius: 0.033, height: 0.08, material: sugar, fill: 0.5, color: white}
  - {id: mug_green, class: mug, label: mug, position: [0.64, 0.14], radius: 0.036, height: 0.10, material: coffee, fill: 0.9, color: green}
  - {id: mug_yellow, class: mug, label: mug, position: [0.64, -0.04], radius: 0.036, height: 0.10, material: coffee, fill: 0.3, color: yellow}
  - {id: mug_white, class: mug, label: mug, position: [0.40, -0.28], radius: 0.037, height: 0.12, color: white}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.56, 0.26], radius: 0.050, height: 0.05, color: white}
  - {id: bowl_slop, class: bowl, label: bowl, position: [0.56, -0.24], radius: 0.075, height: 0.06, color: gray}
  - {id: lemon_1, class: fruit, label: lemon, position: [0.74, 0.30], radius: 0.030, height: 0.06, color: yellow}
  - {id: tin_biscuit, class: box, label: biscuit tin, position: [0.76, -0.12], size: [0.10, 0.10, 0.07], color: red}
