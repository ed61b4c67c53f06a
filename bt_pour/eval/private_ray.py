"""A local Ray cluster nobody else can reach: it runs in a private network namespace whose only interface is loopback.

Ray 2.61 binds its GCS, raylet and worker gRPC servers to every interface (`*:port`) whatever node address it is
given, and a local cluster has no authentication: anyone who can reach the machine during a run could submit code.
So `bt-pour eval --ray` does not start Ray in its own process. It starts a driver process inside new user and network
namespaces (`unshare --user --map-current-user --net`, no privileges needed where the kernel allows unprivileged user
namespaces), brings up that namespace's loopback, checks loopback is the only interface, and starts Ray there. Every
socket Ray opens lives in that namespace: from the machine's own network (and from any other host) there is nothing to
connect to. The driver sends back each trial's record as one JSON line on a private pipe; the parent logs it.

Where the namespace cannot be made, a local cluster is refused (fail closed) with the reason; `--workers N` (a local
process pool, no sockets) or a cluster started with Ray's token authentication (`--ray ADDRESS`) remain.
"""

from __future__ import annotations

import fcntl
import functools
import json
import os
import pickle
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

# Linux <linux/sockios.h> and <net/if.h>: read and set an interface's flags; IFF_UP brings it up.
_SIOCGIFFLAGS, _SIOCSIFFLAGS, _IFF_UP = 0x8913, 0x8914, 0x1
_UNSHARE = ("--user", "--map-current-user", "--net")
_CLUSTER, _RECORD, _GO = "cluster", "record", b"g"


class ClusterFailed(RuntimeError):
    """The private Ray cluster could not be made, or its driver ended before every trial came back."""


@dataclass(frozen=True)
class ClusterFacts:
    """What the driver found inside its namespace once Ray was up: the only interfaces, and Ray's listening sockets."""

    driver_pid: int
    interfaces: tuple[str, ...]
    listening: tuple[str, ...]


@functools.cache
def isolation_problem() -> str | None:
    """Why a private network namespace cannot be made here (None: it can); tried once per process."""
    tool = shutil.which("unshare")
    if tool is None:
        return "the `unshare` program (util-linux) is not installed"
    try:
        probe = subprocess.run([tool, *_UNSHARE, "true"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError) as exc:
        return f"`unshare {' '.join(_UNSHARE)}` could not run: {exc}"
    if probe.returncode != 0:
        why = probe.stderr.strip().splitlines()[-1:] or [f"exit {probe.returncode}"]
        return f"`unshare {' '.join(_UNSHARE)}` is not allowed here ({why[0]}; unprivileged user namespaces disabled?)"
    return None


def refusal(problem: str) -> str:
    """The message for a local cluster that cannot be isolated, with what the user can do instead."""
    return (
        f"a local Ray cluster would listen on every network interface without authentication (Ray binds `*:port`), "
        f"and bt_pour isolates it in a private network namespace, which fails here: {problem}. Use --workers N "
        "(a local process pool, no network sockets), or start a Ray cluster with token authentication "
        "(RAY_AUTH_MODE=token; docs/security.md) and pass --ray ADDRESS"
    )


def run_private(
    todo: list[tuple[str, str, int]],
    options: Any,
    workers: int,
    done: Callable[[dict[str, Any]], None],
    on_cluster: Callable[[ClusterFacts], None] | None = None,
) -> int:
    """Run `todo` as Ray tasks on a `workers`-CPU cluster in a private network namespace; `done` gets each record."""
    problem = isolation_problem()
    if problem is not None:
        raise ClusterFailed(refusal(problem))
    read_fd, write_fd = os.pipe()
    # The driver's (and Ray's) log goes to a file, not a pipe nobody reads until the end: a full pipe would stop
    # the driver mid-run while this side waits for its records.
    log = tempfile.TemporaryFile()
    cmd = [shutil.which("unshare") or "unshare", *_UNSHARE, "--", sys.executable, "-m", __name__, str(write_fd)]
    driver = subprocess.Popen(
        cmd,
        stdin=subprocess.PIPE,
        stdout=subprocess.DEVNULL,
        stderr=log,
        pass_fds=(write_fd,),
        start_new_session=True,  # the parent decides when it ends: a Ctrl-C here ends it through killpg below
        env={**os.environ, "RAY_USAGE_STATS_ENABLED": "0"},
    )
    os.close(write_fd)
    received = 0
    try:
        assert driver.stdin is not None
        job = pickle.dumps((todo, options, workers, os.getpid()))
        driver.stdin.write(struct.pack("<Q", len(job)) + job)
        driver.stdin.flush()
        with os.fdopen(read_fd, encoding="utf-8") as lines:
            for line in lines:
                kind, body = json.loads(line)
                if kind == _CLUSTER:
                    # The cluster is up and no trial has started: whoever asked may look at it first.
                    if on_cluster is not None:
                        on_cluster(
                            ClusterFacts(body["driver_pid"], tuple(body["interfaces"]), tuple(body["listening"]))
                        )
                    driver.stdin.write(_GO)
                    driver.stdin.close()
                elif kind == _RECORD:
                    done(body)
                    received += 1
        code = driver.wait()
    finally:
        _end(driver)  # also after a clean exit: nothing Ray started outlives the run
    with log:
        log.seek(max(0, log.seek(0, os.SEEK_END) - 4096))
        tail = log.read().decode(errors="replace").strip().splitlines()[-5:]
    if received < len(todo):
        raise ClusterFailed(
            f"the private Ray driver ended (exit {code}) after {received} of {len(todo)} trials: " + " | ".join(tail)
        )
    return received


def _end(driver: subprocess.Popen[bytes]) -> None:
    """End the driver and everything it started: Ray's processes all stay in the driver's session."""
    end_session(driver.pid)
    driver.wait()


def end_session(sid: int) -> None:
    """SIGKILL every process of session `sid` (Ray's agents outlive a killed raylet, and workers change group)."""
    me = os.getpid()
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == me:
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="ascii", errors="replace") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid:  # stat's 6th field: the session id
            try:
                os.kill(int(entry), signal.SIGKILL)
            except ProcessLookupError:
                pass


def _end_with_parent(parent: int, period_s: float = 0.5) -> None:
    """In the driver: once the parent is gone (even by SIGKILL), end the whole cluster, then this process."""

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(period_s)
        end_session(os.getsid(0))
        os._exit(1)

    threading.Thread(target=watch, name="end-with-parent", daemon=True).start()


def _loopback_up() -> tuple[str, ...]:
    """Bring this namespace's loopback up and return its interfaces (a fresh namespace has only `lo`, down)."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        ifr = struct.pack("16sH", b"lo", 0)
        flags = struct.unpack("16sH", fcntl.ioctl(s, _SIOCGIFFLAGS, ifr)[:18])[1]
        fcntl.ioctl(s, _SIOCSIFFLAGS, struct.pack("16sH", b"lo", flags | _IFF_UP))
    return tuple(name for _, name in socket.if_nameindex())


def listening_sockets(net: str = "/proc/self/net") -> tuple[str, ...]:
    """Every TCP socket listening in a network namespace, as `address:port` (read from its /proc net tables)."""
    found = []
    for table, width in (("tcp", 8), ("tcp6", 32)):
        try:
            with open(f"{net}/{table}", encoding="ascii") as f:
                rows = f.read().splitlines()[1:]
        except OSError:
            continue
        for row in rows:
            cols = row.split()
            if cols[3] != "0A":  # TCP_LISTEN
                continue
            addr, port = cols[1].split(":")
            found.append(f"{_address(addr, width)}:{int(port, 16)}")
    return tuple(found)


def _address(hexaddr: str, width: int) -> str:
    """A /proc/net address (host-order 32-bit words in hex) as text."""
    raw = b"".join(struct.pack("<I", int(hexaddr[i : i + 8], 16)) for i in range(0, width, 8))
    return socket.inet_ntop(socket.AF_INET if width == 8 else socket.AF_INET6, raw)


def _driver(out_fd: int) -> int:
    """Inside the namespace: bring loopback up, start Ray on it, run the trials, send each record back."""
    from bt_pour.eval.harness import run_trial

    (size,) = struct.unpack("<Q", sys.stdin.buffer.read(8))
    todo, options, workers, parent = pickle.loads(sys.stdin.buffer.read(size))
    _end_with_parent(parent)
    interfaces = _loopback_up()
    if interfaces != ("lo",):
        print(f"refusing to start Ray: this namespace has interfaces {interfaces}, not only lo", file=sys.stderr)
        return 3
    import ray

    ray.init(
        num_cpus=workers,
        include_dashboard=False,
        log_to_driver=False,
        _node_ip_address="127.0.0.1",
        configure_logging=False,
    )
    with os.fdopen(out_fd, "w", encoding="utf-8") as out:

        def send(kind: str, body: dict[str, Any]) -> None:
            out.write(json.dumps([kind, body]) + "\n")
            out.flush()

        send(_CLUSTER, {"driver_pid": os.getpid(), "interfaces": interfaces, "listening": listening_sockets()})
        if sys.stdin.buffer.read(1) != _GO:
            return 4  # the parent went away before the trials started
        remote = ray.remote(num_cpus=1)(run_trial)
        refs = [remote.remote(t, c, s, options) for t, c, s in todo]
        while refs:
            ready, refs = ray.wait(refs, num_returns=1)
            for ref in ready:
                send(_RECORD, ray.get(ref))
    ray.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(_driver(int(sys.argv[1])))
