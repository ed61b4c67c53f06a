# T2: each source in turn into one target, each by the canonical pour subtree.
name: multi_pour
description: Pour every object of task.sources into task.target, one after the other.
root:
  for_each: task.sources
  as: task.source
  do: {include: pour.yaml}
  name: every source
