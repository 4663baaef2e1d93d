"""Stopping a plan cleanly: a stop flag the planner reads after every QP and between stages.

Ctrl-C should not throw a finished part of the work away. `stop_on_sigint` (installed by
``ccdrake plan``, or by ``plan(..., stop_on_sigint=True)``) turns the first SIGINT into a stop
request: the planner ends the subproblem it is solving after the current QP, skips the
rest, validates the path it has and returns it with status ``INTERRUPTED`` (the message says
whether that path was validated and what the validator found). A second Ctrl-C raises KeyboardInterrupt as usual,
for when even that is too slow. Other code (a GUI, another thread, a test) may call
`request_stop` directly.

The flag is process-wide: one plan at a time listens to it. ``plan`` clears it when it returns.
"""

from __future__ import annotations

import contextlib
import logging
import signal
import threading
from collections.abc import Iterator

log = logging.getLogger(__name__)

_STOP = threading.Event()

__all__ = ["clear_stop", "request_stop", "stop_on_sigint", "stop_requested"]


def request_stop() -> None:
    """Ask the running plan to stop (after its current QP)."""
    _STOP.set()


def stop_requested() -> bool:
    """Whether a stop was requested (read by the planner after every QP and between stages)."""
    return _STOP.is_set()


def clear_stop() -> None:
    """Forget a stop request (``plan`` does this when it returns)."""
    _STOP.clear()


@contextlib.contextmanager
def stop_on_sigint() -> Iterator[None]:
    """Within the block, the first SIGINT (Ctrl-C) requests a stop instead of raising
    KeyboardInterrupt; a second one raises KeyboardInterrupt. The previous handler is restored
    on exit. Outside the main thread (where Python cannot set signal handlers) it does nothing.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.getsignal(signal.SIGINT)

    def handler(signum, frame) -> None:
        if _STOP.is_set():
            raise KeyboardInterrupt
        _STOP.set()
        log.warning("interrupted: stopping after the current stage (Ctrl-C again to abort)")

    signal.signal(signal.SIGINT, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
