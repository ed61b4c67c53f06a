name: resolve_instruction
description: Turn a spoken-style instruction into the task's typed slots (source, target, pour) for the current scene, asking the user (MCP elicitation) when more than one object fits. Moves nothing.
kind: read_only
handler: resolve_instruction
parameters:
  instruction:
    type: string
    description: the person's instruction, e.g. "pour the water into the cup on the right"
    max_length: 2000
