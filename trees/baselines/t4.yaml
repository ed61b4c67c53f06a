# Scripted baseline for scene t4: a fixed sequence with the object ids written in; no slots, no retry, no safe pose.
name: baseline_t4
description: Scripted FSM-style baseline for t4.
root:
  sequence:
    - {skill: pick, args: {object: cup_A}}
    - {skill: move_to_pour, args: {target: cup_B}}
    - {skill: pour, args: {target: cup_B, tilt_deg: 100, duration_s: 2}}
    - {skill: place, args: {}}
  name: scripted t4
