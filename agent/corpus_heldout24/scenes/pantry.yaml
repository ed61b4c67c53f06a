# Held-out scene (heldout24): a pantry shelf. Three dry goods that pour (rice, lentils, sugar), an empty measuring
# cup, three empty bowls of different sizes (blue big, yellow medium, white small) and two fruit.
name: pantry
description: Pantry counter with jars of rice and lentils, a cup of sugar, a measuring cup, three bowls, an apple and a pear.
objects:
  - {id: jar_rice, class: cup, label: jar, position: [0.36, 0.28], radius: 0.035, height: 0.12, material: rice, fill: 0.7, color: clear}
  - {id: jar_lentils, class: cup, label: jar, position: [0.52, 0.30], radius: 0.034, height: 0.11, material: lentils, fill: 0.5, color: clear}
  - {id: cup_sugar, class: cup, label: cup, position: [0.66, 0.20], radius: 0.033, height: 0.08, material: sugar, fill: 0.4, color: white}
  - {id: cup_measure, class: cup, label: measuring cup, position: [0.30, 0.02], radius: 0.035, height: 0.09, color: clear}
  - {id: bowl_blue, class: bowl, label: bowl, position: [0.52, -0.06], radius: 0.09, height: 0.08, color: blue}
  - {id: bowl_yellow, class: bowl, label: bowl, position: [0.34, -0.28], radius: 0.075, height: 0.065, color: yellow}
  - {id: bowl_white, class: bowl, label: bowl, position: [0.68, -0.26], radius: 0.06, height: 0.05, color: white}
  - {id: apple, class: fruit, label: apple, position: [0.76, 0.04], radius: 0.036, height: 0.075, color: red}
  - {id: pear, class: fruit, label: pear, position: [0.72, -0.10], radius: 0.033, height: 0.08, color: green}
