# Scripted FSM for the fruit task, authored for the nominal scene: the red fruit into the bowl. No retry, no safe pose.
name: fsm_fruit
description: Put the red fruit into the bowl.
bind:
  source: {object_class: fruit, color: red}
  target: {object_class: bowl}
initial: pick
states:
  pick:  {skill: pick, args: {object: $source}, next: place}
  place: {skill: place, args: {target: $target}, next: done}
