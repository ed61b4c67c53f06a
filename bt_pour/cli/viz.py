"""Viewer options shared by `bt-pour plan` and `bt-pour run`: --viz, --viz-port, --viz-html."""

from __future__ import annotations

import argparse
import sys
from typing import Any


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The viewer flags."""
    p.add_argument("--viz", action="store_true", help="open the meshcat viewer (127.0.0.1 only) and print its URL")
    p.add_argument("--viz-port", type=int, default=None, help="viewer web port (default: the first free from 7000)")
    p.add_argument("--viz-html", help="write a self-contained HTML of the scene and animation")


def show(
    args: argparse.Namespace, robot: Any, scene: Any, traj: Any = None, failure: dict | None = None, q: Any = None
) -> None:
    """Draw, animate, export; with --viz on a terminal, keep serving until Ctrl-C."""
    if not (args.viz or args.viz_html):
        return
    from bt_pour.viz.viewer import SceneViewer

    viewer = SceneViewer(robot, scene, port=args.viz_port)
    try:
        if q is not None:
            viewer.show(q)
        if traj is not None:
            viewer.animate(traj)
        if failure is not None:
            at = (failure.get("evidence") or {}).get("q")  # the configuration where it collided, if known
            viewer.draw_failure(failure, at if at is not None else q)
        if args.viz_html:
            print(f"viewer HTML: {viewer.write_static_html(args.viz_html)}", file=sys.stderr)
        if args.viz:
            print(f"viewer: {viewer.url}", file=sys.stderr, flush=True)
            if sys.stdin.isatty():
                try:
                    input("viewer running; press Enter (or Ctrl-C) to quit\n")
                except (KeyboardInterrupt, EOFError):
                    pass
    finally:
        viewer.close()
