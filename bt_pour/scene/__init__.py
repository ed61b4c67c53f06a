"""Scene layer: scene files, the live planning scene with its revision, and collision checking."""
