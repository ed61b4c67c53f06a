name: find_objects
description: Objects matching every given filter (class, colour, material, empty/full), with their side of the table as seen by the robot.
kind: read_only
handler: find_objects
parameters:
  object_class:
    type: string
    description: object class, e.g. cup, bowl, fruit
    max_length: 32
    optional: true
  color:
    type: string
    description: colour name, e.g. red
    max_length: 32
    optional: true
  material:
    type: string
    description: material held, e.g. water, coffee_beans
    max_length: 32
    optional: true
  empty:
    type: boolean
    description: only empty (true) or only non-empty (false) containers
    optional: true
