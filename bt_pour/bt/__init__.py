"""Behaviour-tree engine: YAML trees over py_trees, typed task blackboard, skill leaves, retry and safe-pose."""
