"""Provenance of a result file: what produced it, when, with which solver, from which problem file.

Every result file carries it (``result.yaml``, ``study.yaml`` next to a study's CSV, ``sensitivity.yaml`` next
to ``sensitivity.csv``, ``provenance.yaml`` next to ``validation.md``, and the ``--json`` summary), so a number
can be traced to the code and the input that gave it.
"""

from __future__ import annotations

import contextlib
import ctypes
import datetime
import hashlib
import platform
import subprocess
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import hybridopt

_PACKAGE = Path(hybridopt.__file__).resolve().parent


_NOT_STARTED: Any = object()
#: the git queries started ahead by :func:`start_git_commit` (None: not a clone or no git)
_started: Any = _NOT_STARTED


def _git_queries(exclude: Sequence[str] = (), only: Sequence[str] = ()) -> tuple[subprocess.Popen[str], ...] | None:
    """``git rev-parse HEAD`` and ``git status`` started (the latter blind to the paths ``exclude`` and, where
    given, to all but the paths ``only``, relative to the clone's root); None outside a clone or without git."""
    root = _PACKAGE.parent
    if not (root / ".git").exists():
        return None
    queries: list[subprocess.Popen[str]] = []
    try:
        spec = ["--", *(only or ["."]), *(f":(exclude){e}" for e in exclude)] if exclude or only else []
        for args in (("rev-parse", "HEAD"), ("status", "--porcelain", "--untracked-files=no", *spec)):
            # a session of its own: a Ctrl-C of the solve running meanwhile is not git's to handle
            queries.append(subprocess.Popen(["git", "-C", str(root), *args], stdin=subprocess.DEVNULL,
                                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                            start_new_session=True))
    except OSError:
        for q in queries:
            q.kill()
            q.communicate()
        return None
    return tuple(queries)


def start_git_commit() -> None:
    """Start the git queries of :func:`git_commit` in the background: a command that solves first finds
    their answer waiting when it writes its result (two git processes, ~10 ms, off the critical path)."""
    global _started
    if _started is _NOT_STARTED:
        _started = _git_queries()


def git_commit(exclude: Sequence[str] = (), only: Sequence[str] = ()) -> str | None:
    """The commit of the clone the package runs from (``+dirty`` with uncommitted changes outside the paths
    ``exclude``, e.g. the generated ``results``, and, where given, inside the paths ``only``); None when the
    package is installed from a wheel or git is not available."""
    global _started
    if exclude or only:  # not the queries started ahead (they see every path)
        queries = _git_queries(exclude, only)
    else:
        queries = _started if _started is not _NOT_STARTED else _git_queries()
        _started = _NOT_STARTED  # a later record asks git afresh
    if queries is None:
        return None
    try:
        outs = [q.communicate(timeout=10)[0] for q in queries]
    except subprocess.TimeoutExpired:
        for q in queries:
            q.kill()
            q.communicate()
        return None
    if any(q.returncode for q in queries):
        return None
    head, dirty = outs[0].strip(), outs[1].strip()
    return head + ("+dirty" if dirty else "") if head else None


def ipopt_version() -> str:
    """IPOPT's version as reported by the library CasADi loads (``GetIpoptVersion``, IPOPT >= 3.14)."""
    import casadi

    folder = Path(casadi.__file__).resolve().parent
    for pattern in ("libipopt.so*", "libipopt*.dylib", "ipopt*.dll", "libipopt*.dll"):
        for lib in sorted(folder.glob(pattern)):
            with contextlib.suppress(OSError, AttributeError):
                major, minor, release = ctypes.c_int(), ctypes.c_int(), ctypes.c_int()
                ctypes.CDLL(str(lib)).GetIpoptVersion(ctypes.byref(major), ctypes.byref(minor),
                                                      ctypes.byref(release))
                return f"{major.value}.{minor.value}.{release.value}"
    return "unknown"


def file_sha256(path: str | Path) -> str | None:
    """SHA-256 (hex) of a file's bytes; None if it cannot be read (a problem given as a mapping)."""
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError:
        return None


def provenance(source: str | Path | None = None) -> dict[str, Any]:
    """The provenance record of a result produced now from the problem file ``source`` (if any).

    Keys: ``hybridopt`` (version), ``git_commit`` (None outside a clone), ``date_utc`` (ISO 8601), ``python``,
    ``casadi``, ``ipopt``, and with a source: ``problem_file`` and ``problem_sha256``.
    """
    import casadi

    record: dict[str, Any] = {
        "hybridopt": hybridopt.__version__,
        "git_commit": git_commit(),
        "date_utc": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "python": platform.python_version(),
        "casadi": casadi.__version__,
        "ipopt": ipopt_version(),
    }
    if source is not None:
        record["problem_file"] = str(source)
        record["problem_sha256"] = file_sha256(source)
    return record
