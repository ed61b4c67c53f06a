# Corpus scene: five cups in a row across the table (robot's left to right: cup_1 .. cup_5) and a bowl behind them.
name: row5
description: Five cups in a row, a grey bowl behind the middle one.
objects:
  - {id: cup_1, class: cup, position: [0.45, 0.30], radius: 0.034, height: 0.10, material: water, fill: 0.6, color: blue}
  - {id: cup_2, class: cup, position: [0.45, 0.15], radius: 0.034, height: 0.10, color: green}
  - {id: cup_3, class: cup, position: [0.45, 0.00], radius: 0.034, height: 0.10, material: juice, fill: 0.5, color: white}
  - {id: cup_4, class: cup, position: [0.45, -0.15], radius: 0.034, height: 0.10, color: red}
  - {id: cup_5, class: cup, position: [0.45, -0.30], radius: 0.034, height: 0.10, color: white}
  - {id: bowl_back, class: bowl, position: [0.70, 0.00], radius: 0.07, height: 0.06, color: gray}
