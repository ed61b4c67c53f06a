# Scripted FSM for T3 (multi-material pour), authored for the nominal scene: the container holding the trial's
# material (parameter `material`, default: coffee beans) into the big bowl. No retry, no safe pose.
name: fsm_t3
description: Pour the container holding the given material into the big bowl, then put it back.
params: {material: coffee_beans}
bind:
  source: {material: "${material}"}
  target: {object_class: bowl, select: nearest}
initial: pick
states:
  pick:  {skill: pick, args: {object: $source}, next: move}
  move:  {skill: move_to_pour, args: {target: $target}, next: pour}
  pour:  {skill: pour, args: {target: $target, tilt_deg: 100, duration_s: 2}, next: place}
  place: {skill: place, next: done}
