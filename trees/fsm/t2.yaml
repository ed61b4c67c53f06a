# Scripted FSM for T2 (multi-source pour), authored for the nominal scene: up to three filled cups into the bowl,
# left to right as the robot sees them. Fixed rules bind each source; no retry, no safe pose.
name: fsm_t2
description: Pour the (two or three) filled cups into the bowl one after the other, each put back after its pour.
bind:
  first: {object_class: cup, empty: false, select: leftmost}
  second: {object_class: cup, empty: false, select: rightmost, optional: true}
  third: {object_class: cup, empty: false, optional: true}
  target: {object_class: bowl, select: nearest}
initial: pick_1
states:
  pick_1:  {skill: pick, args: {object: $first}, next: move_1}
  move_1:  {skill: move_to_pour, args: {target: $target}, next: pour_1}
  pour_1:  {skill: pour, args: {target: $target, tilt_deg: 100, duration_s: 2}, next: place_1}
  place_1: {skill: place, next: pick_2}
  pick_2:  {skill: pick, args: {object: $second}, next: move_2}
  move_2:  {skill: move_to_pour, args: {target: $target}, next: pour_2}
  pour_2:  {skill: pour, args: {target: $target, tilt_deg: 100, duration_s: 2}, next: place_2}
  place_2: {skill: place, next: pick_3}
  pick_3:  {skill: pick, args: {object: $third}, next: move_3}
  move_3:  {skill: move_to_pour, args: {target: $target}, next: pour_3}
  pour_3:  {skill: pour, args: {target: $target, tilt_deg: 100, duration_s: 2}, next: place_3}
  place_3: {skill: place, next: done}
