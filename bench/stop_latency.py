"""How long `stop` takes to answer over HTTP, idle and while another client sends the worst input it can.

The other client runs in its own process, niced (an attacker's CPU is not the server's to spend),
and keeps calls in flight: the resolver's slowest accepted instructions (2,000 characters of the
adversarial shapes of `bench_resolver.py`: nested brackets, many "and") and bodies the schema
refuses after the server has read them (42 kB, 250 kB). Wall time on a shared machine: read the
idle and loaded numbers of the same run together.

    .venv/bin/python bench/stop_latency.py          # -> bench/results_stop.md
"""

from __future__ import annotations

import os
import platform
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import anyio

ROOT = Path(__file__).resolve().parents[1]
# (adversarial shape of bench_resolver.py, characters): two the schema accepts, two it refuses after parsing
LOAD = [
    ("nested brackets", 2000),
    ('many "and"', 2000),
    ('many "fill", no "with"', 42_000),
    ("nested brackets", 250_000),
]


def hammer(url: str, load: list[tuple[str, int]], seconds: float) -> subprocess.Popen:
    """Another client (its own niced process): concurrent resolve_instruction calls, one per (shape, size)."""
    code = f"""
import anyio, httpx2, sys
sys.path.insert(0, {str(ROOT)!r})
from bench.bench_resolver import ADVERSARIAL
from mcp.client.session import ClientSession
from mcp.client.streamable_http import streamable_http_client
texts = [ADVERSARIAL[shape](n)[:n] for shape, n in {load!r}]
async def main():
    async with httpx2.AsyncClient(timeout=120) as c:
        async with streamable_http_client({url!r}, http_client=c) as (r, w), ClientSession(r, w) as s:
            await s.initialize()
            print("ready", flush=True)
            async def loop(text):
                while True:
                    await s.call_tool("resolve_instruction", {{"instruction": text}})
            with anyio.move_on_after({seconds}):
                async with anyio.create_task_group() as tg:
                    for text in texts:
                        tg.start_soon(loop, text)
anyio.run(main)
"""
    return subprocess.Popen(
        [sys.executable, "-c", code], cwd=ROOT, stdout=subprocess.PIPE, text=True, preexec_fn=lambda: os.nice(19)
    )


async def stop_latencies(session: Any, n: int) -> list[float]:
    """Seconds each of n `stop` calls took to answer (50 ms apart)."""
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        res = await session.call_tool("stop", {})
        out.append(time.perf_counter() - t0)
        if not res.structured_content["ok"]:
            raise RuntimeError(f"stop failed: {res.structured_content}")
        await anyio.sleep(0.05)
    return out


async def idle_and_loaded(session: Any, url: str, n: int = 15) -> tuple[list[float], list[float]]:
    """Stop latencies with nothing else running, then while `hammer` runs."""
    await stop_latencies(session, 3)  # warm up
    idle = await stop_latencies(session, n)
    other = hammer(url, LOAD, 60 + n)
    try:
        if other.stdout.readline().strip() != "ready":
            raise RuntimeError("the loading client did not start")
        await anyio.sleep(1.0)
        loaded = await stop_latencies(session, n)
    finally:
        other.kill()
        other.wait(10)
    return idle, loaded


def main() -> None:
    """Serve on a free port, measure, write bench/results_stop.md."""
    import httpx2
    from mcp.client.session import ClientSession
    from mcp.client.streamable_http import streamable_http_client

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    log = Path(tempfile.mkdtemp(prefix="bt_pour-stop-")) / "audit.jsonl"
    server = subprocess.Popen(
        [sys.executable, "-m", "bt_pour.cli.main", "serve", "--transport", "http", "--port", str(port),
         "--scene", "t1", "--audit-log", str(log)],
        cwd=ROOT, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    url = f"http://127.0.0.1:{port}/mcp"

    async def run() -> tuple[list[float], list[float]]:
        for _ in range(600):
            try:
                socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
                break
            except OSError:
                await anyio.sleep(0.1)
        async with httpx2.AsyncClient(timeout=120) as c:
            async with streamable_http_client(url, http_client=c) as (r, w), ClientSession(r, w) as s:
                await s.initialize()
                return await idle_and_loaded(s, url, 40)

    try:
        idle, loaded = anyio.run(run)
    finally:
        server.terminate()
        server.wait(10)
    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo") if ln.startswith("model name")), "?")

    def row(name: str, v: list[float]) -> str:
        ms = [1000 * x for x in sorted(v)]
        return f"| {name} | {statistics.median(ms):.1f} | {ms[int(0.9 * len(ms))]:.1f} | {ms[-1]:.1f} |"

    text = (
        f"# stop latency over HTTP (`bench/stop_latency.py`)\n\nMachine: {cpu}, {os.cpu_count()} cores, Python "
        f"{platform.python_version()}; {time.strftime('%Y-%m-%d')}; load average {os.getloadavg()[0]:.1f}.\n\n"
        f"| condition | median ms | p90 ms | max ms |\n|---|---|---|---|\n{row('idle', idle)}\n"
        f"{row('another client: worst accepted instructions + 42 kB / 250 kB bodies', loaded)}\n"
    )
    (ROOT / "bench" / "results_stop.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
