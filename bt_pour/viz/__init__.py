"""Seeing plans: reports with plots (and the meshcat viewer)."""
