"""meshcat's ZMQ/WebSocket bridge bound to 127.0.0.1 only (the stock server listens on every interface)."""

from __future__ import annotations

import argparse
import sys

from meshcat.servers.zmqserver import ZMQWebSocketBridge


class LoopbackBridge(ZMQWebSocketBridge):
    """The stock bridge, with its web server listening on the loopback address only."""

    def make_app(self):  # noqa: ANN201 - a tornado Application
        """The stock app whose listen() is pinned to 127.0.0.1."""
        app = super().make_app()
        listen = app.listen
        app.listen = lambda port, **kw: listen(port, address="127.0.0.1", **kw)
        return app


def main() -> None:
    """Serve until terminated; print the zmq and web URLs for the parent."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", type=int, default=None)
    args = ap.parse_args()
    bridge = LoopbackBridge(host="127.0.0.1", port=args.port)
    print(f"zmq_url={bridge.zmq_url}", flush=True)
    print(f"web_url={bridge.web_url}", flush=True)
    try:
        bridge.run()
    except KeyboardInterrupt:
        sys.exit(0)


if __name__ == "__main__":
    main()
