"""What the bench scripts share: the machine line of a results file, and writing the file."""

from __future__ import annotations

import os
import platform
import time
from pathlib import Path


def machine_line(extra: str = "") -> str:
    """`Machine: CPU, N cores, Python X; date` (plus `extra`), the first line of every results file."""
    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo") if ln.startswith("model name")), "?")
    day = time.strftime("%Y-%m-%d")
    return f"Machine: {cpu}, {os.cpu_count()} cores, Python {platform.python_version()}; {day}{extra}"


def write_results(path: Path, lines: list[str]) -> None:
    """Write a results file and print it."""
    path.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
