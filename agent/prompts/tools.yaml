# Descriptions of the tools offered to the language model (schemas come from the TaskState model).
bind_task: Bind the task's typed slots. Only ids that appear in the scene summary are valid.
ask_user: Ask the person one short question when more than one object fits; list the candidate ids.
refuse: Refuse a request that is not a supported task or that asks for motion values; give the reason.
get_scene: Read the current scene (read-only).
find_objects: Find objects by class, colour, material or emptiness (read-only).
