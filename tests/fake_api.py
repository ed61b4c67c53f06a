"""A scripted JSON-over-HTTP model API on 127.0.0.1: the part the Anthropic and OpenAI-compatible fakes share."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


class ScriptedAPI:
    """Serves scripted replies in order: a dict (200 JSON), ("status", code) or ("delay", seconds, reply); or, with
    `route`, the reply route(request body) chooses. Every request is recorded (path, body, lower-cased headers).
    A subclass says what an error looks like (`error_body`) and where the API lives (`url_path`)."""

    error_body: dict[str, Any] = {}
    url_path = ""

    def __init__(self, script: list[Any] | None = None, route: Callable[[dict[str, Any]], Any] | None = None) -> None:
        self.script = list(script or [])
        self.route = route
        self.requests: list[dict[str, Any]] = []
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: Any) -> None:
                pass

            def do_POST(self) -> None:  # noqa: N802 - http.server's naming
                body = json.loads(self.rfile.read(int(self.headers.get("content-length", 0))) or b"{}")
                headers = {k.lower(): v for k, v in self.headers.items()}
                outer.requests.append({"path": self.path, "body": body, "headers": headers})
                status, item = outer.reply(body)
                data = json.dumps(item).encode()
                try:
                    self.send_response(status)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (the timeout test)

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}{self.url_path}"
        # A short poll: shutdown() waits up to one poll interval (0.5 s by default) in every test that uses the fake.
        self.thread = threading.Thread(target=self.server.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)

    def reply(self, body: dict[str, Any]) -> tuple[int, Any]:
        """The next scripted reply (or the route's) as (HTTP status, JSON body); an empty script answers 500."""
        item = self.route(body) if self.route is not None else (self.script.pop(0) if self.script else ("status", 500))
        if isinstance(item, tuple) and item[0] == "delay":
            time.sleep(item[1])  # the scripted slow server (a client timeout test), not a wait for an event
            item = item[2]
        if isinstance(item, tuple) and item[0] == "status":
            return item[1], self.error_body
        return 200, item

    def __enter__(self) -> ScriptedAPI:
        self.thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.server.shutdown()
        self.server.server_close()
