# Scripted baseline for scene t3: a fixed sequence with the object ids written in; no slots, no retry, no safe pose.
name: baseline_t3
description: Scripted FSM-style baseline for t3.
root:
  sequence:
    - {skill: pick, args: {object: cup_beans}}
    - {skill: move_to_pour, args: {target: bowl_big}}
    - {skill: pour, args: {target: bowl_big, tilt_deg: 100, duration_s: 2}}
    - {skill: place, args: {}}
  name: scripted t3
