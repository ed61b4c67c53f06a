# Fruit grasp-and-place: put the fruit into the bowl.
name: fruit
description: Fruit task. Put the apple (and the orange) into the bowl.
objects:
  - {id: apple, class: fruit, position: [0.40, 0.22], radius: 0.036, height: 0.075, color: red}
  - {id: orange, class: fruit, position: [0.52, 0.14], radius: 0.037, height: 0.074, color: orange}
  - {id: bowl, class: bowl, position: [0.46, -0.18], radius: 0.09, height: 0.07, color: white}
