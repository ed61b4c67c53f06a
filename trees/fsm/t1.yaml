# Scripted FSM for T1 (single pour), authored for the nominal scene: the cup of water into the empty cup on the
# right. References are bound once by fixed rules (never by the resolver); no retry, no safe pose.
name: fsm_t1
description: Pour the water-filled cup into the empty cup on the robot's right, then put it back.
bind:
  source: {material: water, select: nearest}
  target: {object_class: cup, empty: true, side: right, select: nearest}
initial: pick
states:
  pick:  {skill: pick, args: {object: $source}, next: move}
  move:  {skill: move_to_pour, args: {target: $target}, next: pour}
  pour:  {skill: pour, args: {target: $target, tilt_deg: 100, duration_s: 2}, next: place}
  place: {skill: place, next: done}
