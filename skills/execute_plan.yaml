name: execute_plan
description: Execute a plan made by an actuating tool called with dry_run=true; refused if the scene changed or the plan expired.
kind: actuating
handler: execute_plan
parameters:
  plan_id:
    type: string
    description: the plan ticket returned by a dry run
    max_length: 32
