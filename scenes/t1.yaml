# T1 single pour: two cups far apart on an otherwise empty table (the seed experiment's set-up).
name: t1
description: Single pour. cup_A holds water; pour it into the empty cup_B.
table: {height: 0.0, size: [1.3, 1.6], center: [0.35, 0.0]}
objects:
  - {id: cup_A, class: cup, position: [0.42, 0.20], radius: 0.035, height: 0.10, material: water, fill: 0.6, color: blue}
  - {id: cup_B, class: cup, position: [0.45, -0.18], radius: 0.035, height: 0.10, color: white}
