# Tuned-corpus scene (issue 23, round 8): objects close in size whose ids say which is which: two bowls about as
# small (the one called bowl_little is not the smaller), two cups about as tall, two jugs about as wide, a lemon;
# two glasses of water, one nearly full and one nearly empty.
name: sideboard
description: Sideboard with two small bowls, a big bowl, two cups, two jugs and a lemon.
objects:
  - {id: bowl_little, class: bowl, label: bowl, position: [0.62, -0.16], radius: 0.055, height: 0.05, color: green}
  - {id: bowl_sugar, class: bowl, label: sugar bowl, position: [0.34, -0.12], radius: 0.05, height: 0.06, material: sugar, fill: 0.5, color: white}
  - {id: bowl_big, class: bowl, label: bowl, position: [0.48, -0.30], radius: 0.09, height: 0.08, color: white}
  - {id: cup_tall, class: cup, label: cup, position: [0.36, 0.26], radius: 0.03, height: 0.115, material: juice, fill: 0.6, color: pink}
  - {id: cup_plain, class: cup, label: cup, position: [0.50, 0.28], radius: 0.03, height: 0.12, material: water, fill: 0.6, color: pink}
  - {id: jug_wide, class: jug, label: jug, position: [0.30, 0.06], radius: 0.036, height: 0.15, material: milk, fill: 0.6, color: white}
  - {id: jug_plain, class: jug, label: jug, position: [0.46, 0.08], radius: 0.037, height: 0.15, material: water, fill: 0.6, color: blue}
  - {id: lemon_1, class: fruit, label: lemon, position: [0.72, 0.12], radius: 0.03, height: 0.06, color: yellow}
  - {id: glass_a, class: glass, label: glass, position: [0.30, 0.34], radius: 0.032, height: 0.13, material: water, fill: 0.9, color: clear}
  - {id: glass_b, class: glass, label: glass, position: [0.62, 0.32], radius: 0.032, height: 0.13, material: water, fill: 0.2, color: clear}
