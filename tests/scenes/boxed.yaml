name: boxed
description: The source stands inside a closed box of walls; it is within reach but nothing can get to it.
objects:
  - {id: cup_A, class: cup, position: [0.45, 0.20], radius: 0.035, height: 0.10, material: water, fill: 0.5}
  - {id: cup_B, class: cup, position: [0.45, -0.20], radius: 0.035, height: 0.10}
  - {id: wall_n, class: obstacle, position: [0.57, 0.20], size: [0.02, 0.26, 0.30]}
  - {id: wall_s, class: obstacle, position: [0.33, 0.20], size: [0.02, 0.26, 0.30]}
  - {id: wall_e, class: obstacle, position: [0.45, 0.32], size: [0.22, 0.02, 0.30]}
  - {id: wall_w, class: obstacle, position: [0.45, 0.08], size: [0.22, 0.02, 0.30]}
  - {id: lid, class: obstacle, position: [0.45, 0.20, 0.30], size: [0.26, 0.26, 0.02]}
