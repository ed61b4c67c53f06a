"""Fuzz `bt-pour serve` over a real MCP stdio session with calls derived from the tools' own schemas.

Each call takes a tool from `tools/list` (or an unknown name) and builds arguments from its
`inputSchema`: mostly broken on purpose (wrong types, numbers past their bounds, integers of
hundreds of digits, strings past maxLength or off the id pattern, unknown or missing fields, deep
nesting, unknown object ids), some valid (actuating ones mostly as dry runs). It counts the result
codes and checks what must hold: no traceback reaches the client or the server's stderr, no call
hangs, the server is alive at the end, and no call that failed validation reached the planner (read
off the audit log: a record with a stage report must have passed validation).

    .venv/bin/python bench/fuzz_mcp.py --calls 3200     # -> bench/results_fuzz.md
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import random
import string
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path
from typing import Any

import anyio

ROOT = Path(__file__).resolve().parents[1]
CALL_TIMEOUT_S = 120.0


def _junk(rng: random.Random, depth: int = 0) -> Any:
    """Any JSON value, small."""
    choice = rng.randrange(8 if depth < 3 else 5)
    if choice == 0:
        return None
    if choice == 1:
        return rng.choice([True, False])
    if choice == 2:
        return rng.choice([0, -1, 2**63, -(10 ** rng.randrange(1, 400)), 10 ** rng.randrange(1, 400)])
    if choice == 3:
        return rng.choice([0.0, -0.0, 1e308, -1e-308, 3.5, 1e-9])
    if choice == 4:
        return "".join(rng.choice(string.printable + "é\u202e\u0000") for _ in range(rng.randrange(0, 12)))
    if choice == 5:
        return [_junk(rng, depth + 1) for _ in range(rng.randrange(0, 4))]
    if choice == 6:
        return {str(_junk(rng, 3))[:8]: _junk(rng, depth + 1) for _ in range(rng.randrange(0, 3))}
    return [[[[[[[[[[[[1]]]]]]]]]]]]


def _valid(prop: dict[str, Any], rng: random.Random, ids: list[str]) -> Any:
    """A value the schema accepts (ids from the scene for object ids)."""
    if "enum" in prop:
        return rng.choice(prop["enum"])
    kind = prop.get("type")
    if kind == "boolean":
        return rng.choice([True, False])
    if kind in ("number", "integer"):
        lo = prop.get("minimum", prop.get("exclusiveMinimum", 0.0))
        hi = prop.get("maximum", prop.get("exclusiveMaximum", lo + 10.0))
        v = lo + (hi - lo) * rng.uniform(0.05, 0.95)
        return round(v) if kind == "integer" else v
    if kind == "string":
        if "pattern" in prop:
            return rng.choice(ids)
        return rng.choice(["cup", "blue", "water", "pour the water into the cup on the right", "bowl"])
    if kind == "array":
        return [_valid(prop["items"], rng, ids) for _ in range(rng.randrange(0, prop.get("maxItems", 2) + 1))]
    return None


def _broken(prop: dict[str, Any], rng: random.Random) -> Any:
    """A value this property refuses (or that tests its edge)."""
    kind = prop.get("type")
    options: list[Any] = [_junk(rng), None, [], {}, "x" * rng.choice([1, 70, 3000, 100_000])]
    if kind in ("number", "integer") and rng.random() < 0.6:
        options = []  # mostly numbers past a bound: the range stage, not the schema, must catch them
    if kind in ("number", "integer"):
        hi = prop.get("maximum", prop.get("exclusiveMaximum"))
        lo = prop.get("minimum", prop.get("exclusiveMinimum"))
        if hi is not None:
            options += [hi + rng.choice([1e-9, 1, 1e6]), int(hi) + 10**400, prop.get("exclusiveMaximum", hi + 1)]
        if lo is not None:
            options += [lo - rng.choice([1e-9, 1, 1e6]), int(lo) - 10**400, prop.get("exclusiveMinimum", lo - 1)]
        options += ["90", True, 1e308, -(10**399)] if options else [1e308, -(10**399)]
    if kind == "string":
        n = prop.get("maxLength", 64)
        options += ["a" * (n + 1), "9abc", "cup A", "ghost_" + str(rng.randrange(100)), "", "\ud7ff" * 3, 42]
    if kind == "boolean":
        options += [0, 1, "true", None]
    return rng.choice(options)


def make_call(tools: list[dict[str, Any]], rng: random.Random, ids: list[str]) -> tuple[str, Any, bool]:
    """(name, arguments, meant_valid) derived from one tool's input schema."""
    if rng.random() < 0.04:
        return rng.choice(["", "pick ", "PICK", "rm_rf", "__init__", "x" * 500, "get_scene\n"]), {}, False
    numeric = [
        t for t in tools if any(p.get("type") in ("number", "integer") for p in t["inputSchema"]["properties"].values())
    ]
    tool = rng.choice(numeric if numeric and rng.random() < 0.15 else tools)
    schema = tool["inputSchema"]
    props: dict[str, Any] = schema.get("properties", {})
    required = set(schema.get("required", []))
    args: dict[str, Any] = {}
    for name, prop in props.items():
        if name in required or rng.random() < 0.5:
            args[name] = _valid(prop, rng, ids)
    if "dry_run" in props:
        args["dry_run"] = rng.random() < 0.9  # valid motions: mostly planned only, so the fuzz keeps its pace
    if rng.random() < 0.08:
        return tool["name"], args, True
    mutation = rng.randrange(6)
    numbers = [k for k, p in props.items() if p.get("type") in ("number", "integer")]
    if numbers and rng.random() < 0.5:
        key = rng.choice(numbers)
        hi = props[key].get("maximum", props[key].get("exclusiveMaximum", 0))
        args[key] = rng.choice([hi + 1e-6, hi * 3 + 1, int(hi) + 10 ** rng.randrange(20, 400), -1e6])
    elif mutation == 0 and props:
        key = rng.choice(list(props))
        args[key] = _broken(props[key], rng)
    elif mutation == 1:
        args[rng.choice(["joint1", "speed", "q", "__proto__", "x" * 300])] = _junk(rng)
    elif mutation == 2 and required:
        args.pop(rng.choice(sorted(required)), None)
    elif mutation == 3:
        args = rng.choice([[], "pick", 7, None, [args]])  # not an object at all
    elif mutation == 4:
        for key in list(args):
            args[key] = _broken(props.get(key, {}), rng)
    else:
        nested: Any = 1
        for _ in range(rng.randrange(5, 40)):
            nested = [nested]
        args[rng.choice(list(props) or ["x"])] = nested
    return tool["name"], args, False


async def _call(session: Any, name: str, args: Any) -> Any:
    """tools/call with any arguments: a non-object is sent as is (the client's own model would refuse it)."""
    import mcp_types as types

    if isinstance(args, dict):
        return await session.call_tool(name, args)
    import warnings

    params = types.CallToolRequestParams.model_construct(name=name, arguments=args)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # pydantic says the arguments are not an object: that is the point
        return await session.send_request(types.CallToolRequest(params=params), types.CallToolResult)


async def _fuzz(n_calls: int, seed: int, audit: Path, errlog: Path) -> dict[str, Any]:
    from mcp.client.session import ClientSession
    from mcp.client.stdio import StdioServerParameters, stdio_client
    from mcp.shared.exceptions import MCPError

    rng = random.Random(seed)
    params = StdioServerParameters(
        command=sys.executable,
        args=["-m", "bt_pour.cli.main", "serve", "--scene", "t1", "--audit-log", str(audit)],
        cwd=str(ROOT),
    )
    codes: Counter[str] = Counter()
    sdk_errors: Counter[str] = Counter()
    tracebacks = hangs = 0
    crashed = False
    t0 = time.perf_counter()
    with errlog.open("w") as err:
        async with stdio_client(params, errlog=err) as (r, w), ClientSession(r, w) as s:
            await s.initialize()
            tools = [t.model_dump(by_alias=True) for t in (await s.list_tools()).tools]
            scene = (await s.call_tool("get_scene", {})).structured_content["data"]
            ids = [o["id"] for o in scene["objects"]]
            for _ in range(n_calls):
                name, args, _valid_call = make_call(tools, rng, ids)
                try:
                    with anyio.fail_after(CALL_TIMEOUT_S):
                        res = await _call(s, name, args)
                except TimeoutError:
                    hangs += 1
                    continue
                except MCPError as exc:
                    codes["jsonrpc-error"] += 1  # refused by the SDK itself (e.g. arguments not an object)
                    sdk_errors[str(exc)[:60]] += 1
                    continue
                text = " ".join(getattr(c, "text", "") for c in res.content)
                tracebacks += "Traceback" in text
                doc = res.structured_content or {}
                codes["ok" if doc.get("ok") else (doc.get("failure") or {}).get("code", "unstructured")] += 1
            try:
                with anyio.fail_after(CALL_TIMEOUT_S):
                    crashed = not (await s.call_tool("get_scene", {})).structured_content["ok"]
            except Exception:  # noqa: BLE001 - a dead or stuck server is the finding
                crashed = True
    elapsed = time.perf_counter() - t0
    records = [json.loads(line) for line in audit.read_text().splitlines() if line.strip()]
    calls = [x for x in records if x.get("type") == "call"]
    invalid_planned = sum(1 for x in calls if "stages" in x and x.get("validation") != "ok")
    internal = sum(1 for x in calls if (x.get("failure") or {}).get("stage") == "runtime")
    tracebacks += "Traceback" in errlog.read_text()
    return {
        "calls": sum(codes.values()) + hangs,
        "codes": dict(sorted(codes.items(), key=lambda kv: -kv[1])),
        "sdk_errors": dict(sdk_errors),
        "tracebacks": tracebacks,
        "hangs": hangs,
        "crashed": crashed,
        "invalid_reaching_planner": invalid_planned,
        "internal_errors": internal,
        "planned": sum(1 for x in calls if "stages" in x),
        "elapsed_s": round(elapsed, 1),
    }


def run_fuzz(n_calls: int = 3200, seed: int = 0, audit: Path | None = None) -> dict[str, Any]:
    """Run the fuzz; the counts per result code and the invariants' tallies."""
    tmp = Path(tempfile.mkdtemp(prefix="bt_pour-fuzz-"))
    return anyio.run(_fuzz, n_calls, seed, audit or tmp / "audit.jsonl", tmp / "server-stderr.txt")


def main() -> None:
    """Run and write bench/results_fuzz.md."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=3200)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    rep = run_fuzz(args.calls, args.seed)
    rows = "\n".join(f"| {code} | {n} |" for code, n in rep["codes"].items())
    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo") if ln.startswith("model name")), "?")
    text = (
        f"# MCP fuzz (stdio, `bench/fuzz_mcp.py --calls {args.calls} --seed {args.seed}`)\n\n"
        f"Machine: {cpu}, {os.cpu_count()} cores, Python {platform.python_version()}; {time.strftime('%Y-%m-%d')}; "
        f"{rep['elapsed_s']} s wall.\n\n| result | calls |\n|---|---|\n{rows}\n\n"
        f"Calls {rep['calls']}; tracebacks {rep['tracebacks']}; hangs {rep['hangs']}; server crashed: "
        f"{rep['crashed']}; invalid calls reaching the planner {rep['invalid_reaching_planner']}; internal errors "
        f"{rep['internal_errors']}; calls that planned {rep['planned']}.\n"
    )
    (ROOT / "bench" / "results_fuzz.md").write_text(text)
    print(text)
    ok = rep["tracebacks"] == rep["hangs"] == rep["invalid_reaching_planner"] == rep["internal_errors"] == 0
    sys.exit(0 if ok and not rep["crashed"] else 1)


if __name__ == "__main__":
    main()
