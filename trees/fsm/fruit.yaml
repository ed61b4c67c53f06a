# Scripted FSM for the fruit task, authored for the nominal scene: the named fruit (parameter `fruit`) into the
# bowl. No retry, no safe pose.
name: fsm_fruit
description: Put the given fruit into the bowl.
params: {fruit: apple}
bind:
  source: {object_class: fruit, id: "${fruit}"}
  target: {object_class: bowl}
initial: pick
states:
  pick:  {skill: pick, args: {object: $source}, next: place}
  place: {skill: place, args: {target: $target}, next: done}
