"""SIGTERM and SIGHUP handled like Ctrl-C, worker processes that die with their parent, and the temporary files
of a killed run removed by the next run into its folder.

A command line run stops the same way whatever asks it to: Ctrl-C (SIGINT), a job scheduler or a ``timeout``
(SIGTERM), a closed terminal or SSH session (SIGHUP). :func:`handled` installs a handler of SIGTERM and SIGHUP
that records the signal and takes the Ctrl-C path (:class:`KeyboardInterrupt`, raised through the current SIGINT
handler, so that :class:`hybridopt.util.interrupts.guard` sees it inside IPOPT too): a study writes the points it
solved and the command exits with 128 + the signal's number (143, 129) instead of 130.

A parent that cannot stop its workers (``kill -9``, out of memory) must not leave them running: they would
keep its stdout open (a caller reading the pipe hangs) and their memory. :func:`die_with_parent` asks Linux
to signal a worker when its parent ends (``prctl(PR_SET_PDEATHSIG)``); elsewhere nothing is done.

An interrupted atomic write removes its temporary file, but a killed process cannot: the temporary names hold
the writer's host and process id (:func:`temp_name`), and :func:`remove_stale_temps` removes those of this host
whose writer is gone (a concurrent run's live temporary file is kept).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import re
import signal
import socket
import threading
import time
import zlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

#: the signals handled like Ctrl-C (SIGHUP does not exist off POSIX)
SIGNALS: tuple[int, ...] = tuple(int(s) for s in (getattr(signal, "SIGTERM", None), getattr(signal, "SIGHUP", None))
                                 if s is not None)
_PR_SET_PDEATHSIG = 1  # linux/prctl.h
#: [number of SIGTERM/SIGHUP received by this process, the last one's number (0: none)]
_STATE = [0, 0]
#: seconds after which a temporary file of the old naming (no writer id) counts as left over
OLD_TEMP_AGE = 24 * 3600.0


def count() -> int:
    """How many SIGTERM/SIGHUP this process received while :func:`handled` was active (the guard's check)."""
    return _STATE[0]


def received() -> int | None:
    """The number of the last SIGTERM/SIGHUP received under :func:`handled`; None when none was."""
    return _STATE[1] or None


def _handler(signum: int, frame: Any) -> None:
    _STATE[0] += 1
    _STATE[1] = signum
    ctrl_c = signal.getsignal(signal.SIGINT)
    if callable(ctrl_c):  # the Ctrl-C path: the guard's handler inside a solve, else the default one
        ctrl_c(signal.SIGINT, frame)
    raise KeyboardInterrupt  # SIGINT ignored (a background job) or a handler that did not raise


def _reset_in_child() -> None:
    """After a fork: a worker keeps the default SIGTERM/SIGHUP (its parent stops it with SIGTERM)."""
    for s in SIGNALS:
        if signal.getsignal(s) is _handler:
            signal.signal(s, signal.SIG_DFL)
    _STATE[:] = [0, 0]


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_reset_in_child)


@contextlib.contextmanager
def handled() -> Iterator[None]:
    """SIGTERM and SIGHUP raise :class:`KeyboardInterrupt` during the block, as Ctrl-C does, and are recorded
    (:func:`received`). Only in the main thread and for a signal whose handler is the default one (a caller
    that ignores SIGHUP, e.g. under ``nohup``, or has its own handler keeps it); the handlers are restored
    after the block."""
    _STATE[:] = [0, 0]
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = {s: signal.getsignal(s) for s in SIGNALS}
    mine = [s for s, h in old.items() if h is signal.SIG_DFL]
    for s in mine:
        signal.signal(s, _handler)
    try:
        yield
    finally:
        for s in mine:
            signal.signal(s, old[s])


def exit_code(code: int) -> int:
    """The exit status of an interrupted command (130) stopped by SIGTERM/SIGHUP: 128 + its number."""
    sig = received()
    return 128 + sig if code == 130 and sig is not None else code


def message(written: bool) -> str:
    """The one-line message of a command stopped by SIGTERM/SIGHUP, ``written`` after a study wrote its points."""
    sig = received()
    name = signal.Signals(sig).name if sig is not None else "a signal"
    return f"stopped by {name}" + (": the points solved so far are written" if written else "")


def die_with_parent(parent: int, sig: int = int(signal.SIGKILL) if hasattr(signal, "SIGKILL") else 9) -> bool:
    """Ask the kernel to send ``sig`` to this process when its parent ends (Linux ``PR_SET_PDEATHSIG``); exit at
    once when the parent ``parent`` (its process id before the fork) already ended. False where unsupported.

    Parameters
    ----------
    parent
        The parent's process id, read before the fork (a parent that died before the call is detected).
    sig
        The signal sent on the parent's death: SIGKILL for a study worker (it writes nothing), SIGINT for a
        child whose atomic writes must remove their temporary files.
    """
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        ok = libc.prctl(_PR_SET_PDEATHSIG, ctypes.c_ulong(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):  # not Linux (no prctl in the C library)
        return False
    if ok and os.getppid() != parent:  # the parent died between the fork and the prctl call
        os._exit(1)
    return ok


# temporary files ---------------------------------------------------------------------------------------------
def _host() -> str:
    """A short tag of this host: a shared folder (NFS) may hold temporary files of another machine's runs."""
    return format(zlib.crc32(socket.gethostname().encode()) & 0xFFFF, "04x")


def temp_name(name: str) -> str:
    """The hidden temporary name of a write of ``name``: ``.NAME.HOST-PID-RANDOM.tmp``."""
    return f".{name}.{_host()}-{os.getpid()}-{os.urandom(4).hex()}.tmp"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # EPERM: another user's live process
        return True
    return True


def _stale(path: Path, host: str, now: float) -> bool:
    parts = path.name[:-len(".tmp")].rsplit(".", 1)
    writer = parts[1].split("-") if len(parts) == 2 else []
    if len(writer) == 3 and writer[1].isdigit():  # .NAME.HOST-PID-RANDOM.tmp
        return writer[0] == host and not _alive(int(writer[1]))
    try:  # the old naming (.NAME.RANDOM.tmp, no writer): left over once a day old
        old = len(writer) == 1 and re.fullmatch(r"[0-9a-f]{12}", writer[0]) is not None
        return old and now - path.stat().st_mtime > OLD_TEMP_AGE
    except OSError:
        return False


def remove_stale_temps(folder: str | Path) -> list[Path]:
    """Remove the temporary files of writes into ``folder`` whose writer process on this host has ended (a killed
    run's); returns the paths removed. A live writer's file (a concurrent run) is kept."""
    host, now, removed = _host(), time.time(), []
    try:
        candidates = [p for p in Path(folder).glob(".*.tmp") if p.is_file()]
    except OSError:
        return []
    for p in candidates:
        if _stale(p, host, now):
            with contextlib.suppress(OSError):
                p.unlink()
                removed.append(p)
    return removed
