# Corpus scene: cafe (issue 23, round 5). Objects whose colours are words the lexicon knows otherwise: a cream bowl
# and a honey-coloured jug (cream and honey are materials no object here holds), a chocolate mug (a food word), a
# wine-red glass; plus a blue bowl and a mint cup.
name: cafe
description: A cafe counter.
objects:
  - {id: mug_choc, class: mug, label: mug, position: [0.38, 0.26], radius: 0.036, height: 0.095, material: tea, fill: 0.5, color: chocolate}
  - {id: jug_honey, class: jug, label: jug, position: [0.52, 0.24], radius: 0.036, height: 0.14, material: milk, fill: 0.6, color: honey}
  - {id: glass_wine, class: glass, label: glass, position: [0.66, 0.22], radius: 0.032, height: 0.12, material: water, fill: 0.5, color: wine}
  - {id: cup_mint, class: cup, label: cup, position: [0.34, -0.02], radius: 0.034, height: 0.09, color: mint}
  - {id: bowl_cream, class: bowl, label: bowl, position: [0.42, -0.24], radius: 0.06, height: 0.06, color: cream}
  - {id: bowl_blue, class: bowl, label: bowl, position: [0.62, -0.20], radius: 0.075, height: 0.07, color: blue}
