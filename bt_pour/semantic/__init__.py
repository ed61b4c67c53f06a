"""Semantic layer: instruction -> TaskState | Clarify | Unsupported; never a pose, a joint value or a motion."""
