# Scripted baseline for the fruit scene: fixed ids, no slots, no retry, no safe pose.
name: baseline_fruit
description: Scripted FSM-style baseline for fruit.
root:
  sequence:
    - {skill: pick, args: {object: apple}}
    - {skill: place, args: {target: bowl}}
  name: scripted fruit
