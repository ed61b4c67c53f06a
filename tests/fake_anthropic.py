"""A local stand-in for the Anthropic Messages API on 127.0.0.1: scripted replies, recorded requests."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


def tool_use(name: str, args: Any, stop: str = "tool_use", uid: str = "toolu_1") -> dict[str, Any]:
    """A Messages API reply whose content is one tool call."""
    return {
        "id": "msg_fake",
        "type": "message",
        "role": "assistant",
        "model": "claude-sonnet-4-20250514",
        "content": [{"type": "tool_use", "id": uid, "name": name, "input": args}],
        "stop_reason": stop,
        "stop_sequence": None,
        "usage": {"input_tokens": 120, "output_tokens": 30},
    }


def text_reply(text: str, stop: str = "end_turn") -> dict[str, Any]:
    """A reply with text only."""
    return {
        "id": "msg_fake",
        "type": "message",
        "role": "assistant",
        "model": "claude-sonnet-4-20250514",
        "content": [{"type": "text", "text": text}],
        "stop_reason": stop,
        "stop_sequence": None,
        "usage": {"input_tokens": 100, "output_tokens": 10},
    }


class FakeMessagesAPI:
    """Serves scripted replies in order: a dict (200 JSON), ("status", code) or ("delay", seconds, reply); or, with
    `route`, the reply route(request body) chooses (replaying recorded answers by instruction)."""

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
                if outer.route is not None:
                    item = outer.route(body)
                else:
                    item = outer.script.pop(0) if outer.script else ("status", 500)
                if isinstance(item, tuple) and item[0] == "delay":
                    time.sleep(item[1])
                    item = item[2]
                if isinstance(item, tuple) and item[0] == "status":
                    payload = json.dumps({"type": "error", "error": {"type": "api_error", "message": "boom"}})
                    self.send_response(item[1])
                    self.send_header("content-type", "application/json")
                    self.end_headers()
                    self.wfile.write(payload.encode())
                    return
                data = json.dumps(item).encode()
                try:
                    self.send_response(200)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (the timeout test)

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}"
        # A short poll: shutdown() waits up to one poll interval (0.5 s by default) in every test that uses the fake.
        self.thread = threading.Thread(target=self.server.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)

    def __enter__(self) -> FakeMessagesAPI:
        self.thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.server.shutdown()
        self.server.server_close()
