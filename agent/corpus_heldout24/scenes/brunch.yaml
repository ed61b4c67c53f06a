# Held-out scene (heldout24): a brunch table. Three glasses of different heights (the tallest is empty, the middle
# one holds juice, the shortest water), a bottle of water (less than half full), a pitcher of milk too wide for the gripper (90 mm), a big
# and a little bowl, a big red cup and a small yellow cup (both empty), an orange and a laptop.
name: brunch
description: Brunch table with three glasses, a water bottle, a wide milk pitcher, two bowls, two cups, an orange and a laptop.
objects:
  - {id: glass_tall, class: glass, label: glass, position: [0.36, 0.30], radius: 0.032, height: 0.17, color: clear}
  - {id: glass_mid, class: glass, label: glass, position: [0.50, 0.32], radius: 0.033, height: 0.13, material: juice, fill: 0.45, color: clear}
  - {id: glass_short, class: glass, label: glass, position: [0.64, 0.26], radius: 0.035, height: 0.09, material: water, fill: 0.5, color: clear}
  - {id: bottle_water, class: bottle, label: bottle, position: [0.46, 0.12], radius: 0.03, height: 0.22, material: water, fill: 0.4, color: blue}
  - {id: pitcher_milk, class: pitcher, label: pitcher, position: [0.30, 0.06], radius: 0.045, height: 0.20, material: milk, fill: 0.7, color: white}
  - {id: bowl_large, class: bowl, label: bowl, position: [0.54, -0.14], radius: 0.10, height: 0.08, color: white}
  - {id: bowl_little, class: bowl, label: bowl, position: [0.72, -0.02], radius: 0.055, height: 0.05, color: green}
  - {id: cup_big, class: cup, label: cup, position: [0.30, -0.34], radius: 0.036, height: 0.11, color: red}
  - {id: cup_small, class: cup, label: cup, position: [0.36, -0.18], radius: 0.032, height: 0.085, color: yellow}
  - {id: orange, class: fruit, label: orange, position: [0.76, 0.14], radius: 0.035, height: 0.074, color: orange}
  - {id: laptop, class: obstacle, label: laptop, position: [0.76, -0.40], size: [0.22, 0.30, 0.02], color: gray}
