# Corpus scene: a kitchen counter. Two mugs of coffee, a milk pitcher, a measuring cup, a sugar jar that is
# too wide for the gripper (80 mm > 75 mm), a big mixing bowl and a small bowl. Labels are what a detector reports.
name: kitchen
description: Kitchen counter with two coffees, milk, a measuring cup, a wide sugar jar and two bowls.
objects:
  - {id: mug_red, class: mug, label: mug, position: [0.38, 0.30], radius: 0.036, height: 0.095, material: coffee, fill: 0.7, color: red}
  - {id: mug_white, class: mug, label: mug, position: [0.52, 0.22], radius: 0.036, height: 0.095, material: coffee, fill: 0.5, color: white}
  - {id: pitcher_1, class: pitcher, label: pitcher, position: [0.30, -0.32], radius: 0.037, height: 0.18, material: milk, fill: 0.6, color: white}
  - {id: cup_measure, class: cup, label: measuring cup, position: [0.45, -0.02], radius: 0.035, height: 0.09, color: clear}
  - {id: jar_sugar, class: cup, label: jar, position: [0.62, 0.06], radius: 0.040, height: 0.12, material: sugar, fill: 0.5, color: clear, description: wide glass sugar jar}
  - {id: bowl_big, class: bowl, label: mixing bowl, position: [0.50, -0.22], radius: 0.10, height: 0.08, color: white}
  - {id: bowl_small, class: bowl, label: bowl, position: [0.68, -0.08], radius: 0.06, height: 0.05, color: blue}
