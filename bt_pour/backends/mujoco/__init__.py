"""The MuJoCo physics backend: generated world model, physical execution, material models, rendering."""
