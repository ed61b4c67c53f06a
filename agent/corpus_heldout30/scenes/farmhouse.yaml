# Held-out-30 scene: a farmhouse table. A jug of milk, a blue mug of coffee and an empty green mug; a tall empty glass
# and a short glass of water filled nearly to the brim; a jar of lentils that is nearly empty; a big blue bowl and a
# small white bowl; a sugar tin 84 mm across (wider than the 75 mm the gripper closes on); a pear.
name: farmhouse
description: Farmhouse table with milk, coffee, water, lentils, a wide sugar tin, two bowls and a pear.
objects:
  - {id: jug_milk, class: jug, label: jug, position: [0.34, 0.26], radius: 0.036, height: 0.16, material: milk, fill: 0.5, color: white}
  - {id: mug_blue, class: mug, label: mug, position: [0.48, 0.28], radius: 0.036, height: 0.095, material: coffee, fill: 0.6, color: blue}
  - {id: mug_green, class: mug, label: mug, position: [0.62, 0.24], radius: 0.036, height: 0.095, color: green}
  - {id: glass_tall, class: glass, label: glass, position: [0.72, 0.10], radius: 0.032, height: 0.16, color: clear}
  - {id: glass_short, class: glass, label: glass, position: [0.46, 0.10], radius: 0.034, height: 0.09, material: water, fill: 0.95, color: clear}
  - {id: jar_lentils, class: cup, label: jar, position: [0.32, 0.04], radius: 0.035, height: 0.12, material: lentils, fill: 0.1, color: clear}
  - {id: bowl_blue, class: bowl, label: bowl, position: [0.40, -0.22], radius: 0.08, height: 0.07, color: blue}
  - {id: bowl_white, class: bowl, label: bowl, position: [0.62, -0.20], radius: 0.06, height: 0.06, color: white}
  - {id: tin_sugar, class: cup, label: sugar tin, position: [0.74, -0.04], radius: 0.042, height: 0.11, material: sugar, fill: 0.5, color: silver, description: wide sugar tin}
  - {id: pear_1, class: fruit, label: pear, position: [0.28, -0.06], radius: 0.032, height: 0.09, color: green}
