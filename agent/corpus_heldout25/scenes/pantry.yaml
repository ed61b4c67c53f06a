# Held-out scene (heldout25): a pantry shelf brought to the counter. Four clear jars along the back-left: rice
# (70 %), lentils (nearly empty, 15 %, the shortest jar), sugar (nearly full, 95 %: the most by volume too) and the tallest jar, which is empty; a canister
# of coffee beans too wide for the gripper (90 mm > 75 mm); a measuring jug of water; three empty bowls (a big
# white mixing bowl, a blue bowl at the front right, the smallest a red one at the back right); an onion.
name: pantry
description: Pantry. Jars of rice, lentils and sugar, a tall empty jar, a wide canister of beans, a measuring jug of water, three bowls, an onion.
objects:
  - {id: jar_rice, class: cup, label: jar, position: [0.34, 0.24], radius: 0.034, height: 0.13, material: rice, fill: 0.7, color: clear}
  - {id: jar_lentils, class: cup, label: jar, position: [0.46, 0.28], radius: 0.034, height: 0.11, material: lentils, fill: 0.15, color: clear}
  - {id: jar_sugar, class: cup, label: jar, position: [0.58, 0.24], radius: 0.034, height: 0.12, material: sugar, fill: 0.95, color: clear}
  - {id: jar_tall, class: cup, label: jar, position: [0.70, 0.18], radius: 0.035, height: 0.16, color: clear}
  - {id: canister_beans, class: cup, label: canister, position: [0.30, -0.10], radius: 0.045, height: 0.14, material: coffee_beans, fill: 0.6, color: black}
  - {id: jug_measure, class: jug, label: measuring jug, position: [0.30, 0.02], radius: 0.036, height: 0.12, material: water, fill: 0.5, color: clear}
  - {id: bowl_mixing, class: bowl, label: mixing bowl, position: [0.52, -0.18], radius: 0.10, height: 0.09, color: white}
  - {id: bowl_blue, class: bowl, label: bowl, position: [0.34, -0.28], radius: 0.06, height: 0.06, color: blue}
  - {id: bowl_red, class: bowl, label: bowl, position: [0.72, -0.20], radius: 0.045, height: 0.05, color: red}
  - {id: onion_1, class: fruit, label: onion, position: [0.62, 0.04], radius: 0.035, height: 0.07, color: brown}
