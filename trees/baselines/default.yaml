# Scripted baseline for scene default: a fixed sequence with the object ids written in; no slots, no retry, no safe pose.
name: baseline_default
description: Scripted FSM-style baseline for default.
root:
  sequence:
    - {skill: pick, args: {object: cup_water}}
    - {skill: move_to_pour, args: {target: cup_red}}
    - {skill: pour, args: {target: cup_red, tilt_deg: 100, duration_s: 2}}
    - {skill: place, args: {}}
  name: scripted default
