"""The calls in flight on one runtime: the one actuating call that holds the arm, and every call received but not
begun yet. A stop cancels them all, so a call that arrived before the stop never moves after it."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager

from bt_pour.cancel import CancelToken


class CallsInFlight:
    """Who holds the arm (at most one actuating call: the others are Busy) and whose tokens a stop cancels."""

    def __init__(self) -> None:
        self._busy = threading.Lock()
        self.current: CancelToken | None = None  # the token of the actuating call in progress
        # Tokens of calls received but maybe not started yet (their worker still to run).
        self._received: set[CancelToken] = set()
        self._received_lock = threading.Lock()

    def hold(self, token: CancelToken | None = None) -> bool:
        """Take the arm for one call (False at once if another holds it); `token` is what a stop then cancels."""
        if not self._busy.acquire(blocking=False):
            return False
        self.current = token
        return True

    def release(self) -> None:
        """The call that held the arm has ended."""
        self.current = None
        self._busy.release()

    @contextmanager
    def receiving(self, token: CancelToken) -> Iterator[None]:
        """Hold a call's cancel token from its arrival to its end: a stop in between cancels it, even before the
        call has begun."""
        with self._received_lock:
            self._received.add(token)
        try:
            yield
        finally:
            with self._received_lock:
                self._received.discard(token)

    def cancel_all(self) -> None:
        """Cancel every call received and the one holding the arm (the caller then stops the arm itself)."""
        with self._received_lock:
            tokens = [*self._received, self.current]
        for token in tokens:
            if token is not None:
                token.cancel()
