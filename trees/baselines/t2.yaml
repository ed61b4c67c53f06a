# Scripted baseline for scene t2: every source written out; no slots, no retry, no safe pose.
name: baseline_t2
description: Scripted FSM-style baseline for t2.
root:
  sequence:
    - {skill: pick, args: {object: cup_A}}
    - {skill: move_to_pour, args: {target: bowl_T}}
    - {skill: pour, args: {target: bowl_T, tilt_deg: 100, duration_s: 2}}
    - {skill: place, args: {}}
    - {skill: pick, args: {object: cup_C}}
    - {skill: move_to_pour, args: {target: bowl_T}}
    - {skill: pour, args: {target: bowl_T, tilt_deg: 100, duration_s: 2}}
    - {skill: place, args: {}}
    - {skill: pick, args: {object: cup_D}}
    - {skill: move_to_pour, args: {target: bowl_T}}
    - {skill: pour, args: {target: bowl_T, tilt_deg: 100, duration_s: 2}}
    - {skill: place, args: {}}
  name: scripted t2
