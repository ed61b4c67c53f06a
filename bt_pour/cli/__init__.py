"""Command-line interface: `bt-pour plan | run | serve | resolve | trees | audit | report`."""
