# Held-out 28 scene: a baking bench. Three glass jars in a row on the robot's left (sugar 12 cm, lentils 14 cm and
# nearly full, rice 10 cm and nearly empty), a bottle of milk, a brown cup of coffee beans, an empty red cup, a big
# mixing bowl and a small blue bowl, a tin of sweets too wide for the gripper (90 mm > 75 mm), a banana and a lemon.
name: bakehouse
description: Baking bench with three jars, milk, coffee beans, an empty cup, two bowls, a wide sweet tin and two fruit.
objects:
  - {id: jar_sugar, class: cup, label: jar, position: [0.56, 0.34], radius: 0.034, height: 0.12, material: sugar, fill: 0.5, color: clear}
  - {id: jar_lentils, class: cup, label: jar, position: [0.56, 0.24], radius: 0.034, height: 0.14, material: lentils, fill: 0.92, color: clear}
  - {id: jar_rice, class: cup, label: jar, position: [0.56, 0.14], radius: 0.034, height: 0.10, material: rice, fill: 0.08, color: clear}
  - {id: bottle_milk, class: bottle, label: milk bottle, position: [0.30, 0.22], radius: 0.03, height: 0.21, material: milk, fill: 0.8, color: white}
  - {id: cup_beans, class: cup, label: cup, position: [0.36, 0.04], radius: 0.034, height: 0.09, material: coffee_beans, fill: 0.5, color: brown}
  - {id: cup_red, class: cup, label: cup, position: [0.30, -0.30], radius: 0.035, height: 0.09, color: red}
  - {id: bowl_mixing, class: bowl, label: mixing bowl, position: [0.50, -0.18], radius: 0.10, height: 0.08, color: white}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.72, -0.04], radius: 0.055, height: 0.05, color: blue}
  - {id: tin_sweets, class: cup, label: tin, position: [0.70, -0.32], radius: 0.045, height: 0.10, material: candy, fill: 0.7, color: red, description: wide tin of sweets}
  - {id: banana_1, class: fruit, label: banana, position: [0.78, 0.16], radius: 0.02, height: 0.04, color: yellow}
  - {id: lemon_1, class: fruit, label: lemon, position: [0.80, 0.32], radius: 0.03, height: 0.06, color: yellow}
