# The clarification subtree: read-only tools and questions to the user until the slots are bound.
# If it stays unresolved the task halts here and nothing moves.
name: clarify
description: Ask until task.source and task.target are settled.
root:
  sequence:
    - {clarify: {}, max_questions: 2, name: ask until the task is clear}
    - {condition: slot_set, slot: task.source}
    - {condition: slot_set, slot: task.target}
  name: clarification
