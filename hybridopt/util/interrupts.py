"""Ctrl-C as a user would mean it: stop the study, not just the current IPOPT solve.

CasADi catches a SIGINT that arrives inside IPOPT and turns it into a failed solve (return status
``NonIpopt_Exception_Thrown`` or ``User_Requested_Stop``), indistinguishable by status from a genuine failure;
a sweep then simply moved on to the next point. :func:`guard` records the signal so the caller can raise
:class:`KeyboardInterrupt` after the solve, and :func:`ignore_in_worker` keeps worker processes out of it (the
parent stops them).
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from typing import Any

from hybridopt.util import termination

try:  # the C module: signal.signal's enum conversions cost tens of microseconds, twice per solve
    import _signal as _sig
except ImportError:  # pragma: no cover (another Python implementation)
    _sig = signal  # type: ignore[assignment]


_SIGINT = int(signal.SIGINT)


class _Hit:
    """Whether a SIGINT (or a SIGTERM/SIGHUP under :func:`hybridopt.util.termination.handled`) arrived while the guard
    was active."""

    __slots__ = ("hit", "_terms")

    def __init__(self) -> None:
        self.hit = False
        self._terms = termination.count()

    def __bool__(self) -> bool:
        # a SIGTERM inside IPOPT when SIGINT is ignored (no guard handler): CasADi swallowed its interrupt too
        return self.hit or termination.count() != self._terms


class guard:  # noqa: N801 (used as a function: ``with guard() as hit``)
    """Record a SIGINT during the block (and still raise :class:`KeyboardInterrupt` so IPOPT aborts at once).

    Only active in the main thread while Python's default SIGINT handler is installed: a process that ignores
    SIGINT (a study worker) or has its own handler keeps its behaviour. (A class, not a generator context
    manager: it wraps every solve, and ``contextlib``'s generator protocol costs a few microseconds.)

    Yields
    ------
    _Hit
        True after the block when a SIGINT arrived in it.
    """

    __slots__ = ("_hit", "_set")

    def __init__(self) -> None:
        self._hit = _Hit()
        self._set = False

    def __enter__(self) -> _Hit:
        hit = self._hit
        if threading.current_thread() is threading.main_thread() and \
                _sig.getsignal(_SIGINT) is signal.default_int_handler:
            def handler(signum: int, frame: Any) -> None:
                hit.hit = True
                raise KeyboardInterrupt

            _sig.signal(_SIGINT, handler)
            self._set = True
        return hit

    def __exit__(self, *exc: Any) -> None:
        if self._set:
            _sig.signal(_SIGINT, signal.default_int_handler)


class translated:  # noqa: N801 (used as a function: ``with translated():``)
    """Turn a Ctrl-C that surfaced as a :class:`SystemError` back into :class:`KeyboardInterrupt`.

    A SIGINT handled while Python code runs inside a CasADi call made from C (e.g. ``DM.__array__`` during
    ``np.array(res["x"])``) raises :class:`KeyboardInterrupt` there; SWIG then returns a result with the
    exception set and the caller sees ``SystemError: ... returned a result with an exception set`` whose
    cause is the interrupt. A study would report that as a crash instead of stopping and keeping its points.
    """

    __slots__ = ()

    def __enter__(self) -> None:
        return None

    def __exit__(self, kind: Any, e: BaseException | None, tb: Any) -> None:
        _interrupt_of(e)


def _interrupt_of(e: BaseException | None) -> None:
    """Raise :class:`KeyboardInterrupt` for a :class:`SystemError` that a Ctrl-C caused (see :class:`translated`)."""
    if isinstance(e, SystemError) and (isinstance(e.__cause__, KeyboardInterrupt)
                                       or isinstance(e.__context__, KeyboardInterrupt)):
        raise KeyboardInterrupt from None


class solving(guard):  # noqa: N801 (used as a function: ``with solving() as hit``)
    """:class:`guard` and :class:`translated` in one (around an IPOPT call: one context instead of two)."""

    __slots__ = ()

    def __exit__(self, kind: Any, e: BaseException | None, tb: Any) -> None:
        super().__exit__(kind, e, tb)
        _interrupt_of(e)


def ignore_in_worker(*_: Any) -> None:
    """Initializer of study worker processes: ignore SIGINT (a terminal's Ctrl-C reaches the whole process
    group; the parent alone decides to stop and cancels the workers) and unblock it (see :func:`blocked`)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


@contextlib.contextmanager
def blocked() -> Iterator[None]:
    """Block SIGINT in the calling thread during the block (POSIX): processes forked in it start with the
    signal blocked, so a Ctrl-C before their initializer ran cannot raise in them; the parent receives a
    pending SIGINT when the block ends."""
    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)
