"""CPU time to start the command line: `bt-pour --help`, `bt-pour resolve`, `bt-pour serve` until it answers.

CPU time (user + system of the child process, from /proc), not wall time: the machine is shared.
Writes bench/results_cli.md.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
from pathlib import Path

from benchlib import machine_line, write_results  # bench/ is on sys.path

ROOT = Path(__file__).resolve().parents[1]
BT = [sys.executable, "-m", "bt_pour.cli.main"]
TICK = os.sysconf("SC_CLK_TCK")


def cpu_of_run(args: list[str]) -> float:
    """CPU seconds of one finished child (rusage of waited-for children)."""
    before = os.times()
    subprocess.run(args, cwd=ROOT, capture_output=True, check=False)
    after = os.times()
    return (after.children_user - before.children_user) + (after.children_system - before.children_system)


def cpu_of_proc(pid: int) -> float:
    """CPU seconds a running process has used so far."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICK


def serve_ready_cpu() -> float:
    """CPU seconds `bt-pour serve` (stdio) uses until it has answered initialize and tools/list."""
    import json

    p = subprocess.Popen([*BT, "serve", "--scene", "t1"], cwd=ROOT, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True)  # fmt: skip
    msgs = [
        {
            "jsonrpc": "2.0",
            "id": 1,
            "method": "initialize",
            "params": {
                "protocolVersion": "2025-06-18",
                "capabilities": {},
                "clientInfo": {"name": "bench", "version": "0"},
            },
        },  # fmt: skip
        {"jsonrpc": "2.0", "method": "notifications/initialized"},
        {"jsonrpc": "2.0", "id": 2, "method": "tools/list"},
    ]
    for m in msgs:
        p.stdin.write(json.dumps(m) + "\n")
    p.stdin.flush()
    answered = 0
    while answered < 2:
        line = p.stdout.readline()
        if not line:
            break
        if '"id":' in line:
            answered += 1
    cpu = cpu_of_proc(p.pid)
    p.kill()
    p.wait()
    return cpu


def main() -> None:
    """Five runs of each; medians into the results table."""
    rows = []
    cases = {
        "bt-pour --help": lambda: cpu_of_run([*BT, "--help"]),
        "bt-pour resolve (offline, default scene)": lambda: cpu_of_run(
            [*BT, "resolve", "pour the water into the cup on the right", "--json"]
        ),
        "bt-pour serve (stdio) until tools/list answers": serve_ready_cpu,
    }
    for name, fn in cases.items():
        samples = [fn() for _ in range(5)]
        rows.append((name, statistics.median(samples), max(samples)))
        print(f"{name}: median {rows[-1][1]:.2f} s CPU, max {rows[-1][2]:.2f} s", flush=True)
    lines = [
        machine_line(),
        "",
        "| command | CPU time, median of 5 | max |",
        "|---|---|---|",
        *[f"| {n} | {m:.2f} s | {x:.2f} s |" for n, m, x in rows],
    ]
    write_results(ROOT / "bench" / "results_cli.md", lines)


if __name__ == "__main__":
    main()
