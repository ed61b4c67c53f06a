name: far
description: The source stands 1.5 m from the robot, beyond its reach.
table: {size: [3.5, 3.5], center: [0.8, 0.0]}
objects:
  - {id: cup_far, class: cup, position: [1.5, 0.0], radius: 0.035, height: 0.10, material: water, fill: 0.5}
  - {id: cup_B, class: cup, position: [0.45, -0.18], radius: 0.035, height: 0.10}
