name: get_scene
description: The current scene as grounded facts - object ids, classes, colours, materials, fill, positions relative to the robot, what the gripper holds, and the scene revision.
kind: read_only
handler: get_scene
parameters: {}
