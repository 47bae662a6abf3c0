"""A one-line note of what a long command is doing, on a terminal only (issue 29: "a progress line on a
terminal for any command that runs more than 2 s").

A command calls :func:`start` (its clock starts), the solve path calls :func:`note` as it goes (a branch, a
family, a fallback), and the command calls :func:`stop` before it prints its result. A note is written (on
one updating line of standard error, with the seconds so far) only once the command has run :data:`AFTER`
seconds and only where the stream is a terminal: a pipe, a file or a CI log never sees it.
"""

from __future__ import annotations

import sys
import time
from typing import Any, TextIO

#: seconds a command runs before its notes are shown
AFTER = 2.0
_STATE: dict[str, Any] = {"t0": None, "stream": None, "shown": False}


def start(stream: TextIO | None = None) -> None:
    """Start a command's clock; its notes go to ``stream`` (standard error by default) if it is a terminal."""
    s = stream if stream is not None else sys.stderr
    tty = bool(getattr(s, "isatty", lambda: False)())
    _STATE.update(t0=time.perf_counter() if tty else None, stream=s, shown=False)


def note(text: str) -> None:
    """Show ``text`` (what the command does now) on the updating line, once the command has run 2 s."""
    t0 = _STATE["t0"]
    if t0 is None:
        return
    dt = time.perf_counter() - t0
    if dt < AFTER:
        return
    _STATE["stream"].write(f"\r\x1b[K{text} ({dt:.0f} s)")
    _STATE["stream"].flush()
    _STATE["shown"] = True


def stop() -> None:
    """Clear the line (if a note was shown) and stop the clock: what the command prints next starts clean."""
    if _STATE["shown"]:
        _STATE["stream"].write("\r\x1b[K")
        _STATE["stream"].flush()
    _STATE.update(t0=None, shown=False)


def mute() -> None:
    """No notes from this process (a forked child: the parent's line says what the command does and is the one
    :func:`stop` clears)."""
    _STATE.update(t0=None, shown=False)
