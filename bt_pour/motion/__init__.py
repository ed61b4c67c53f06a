"""Motion layer: MTC-style stages (generators, propagators, connectors), containers, templates and timing."""
