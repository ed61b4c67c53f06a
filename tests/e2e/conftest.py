"""Fixtures the end-to-end tests share."""

from __future__ import annotations

import pytest

from tests.helpers import Served


@pytest.fixture
def served(tmp_path):
    """Start `bt-pour serve` processes (`served(*args, host=...)` -> Served); every one is stopped at the end."""
    servers: list[Served] = []

    def start(*extra: str, host: str = "127.0.0.1") -> Served:
        servers.append(Served(*extra, host=host, tmp=tmp_path))
        return servers[-1]

    yield start
    for s in servers:
        s.stop()
