"""The ``hybridopt`` console script and ``python -m hybridopt``: :func:`hybridopt.commands.main.main`, then the process
ends.

A finished command has written and closed every file (atomically) and printed everything; what the interpreter
would still do is its teardown: destroying every module and every CasADi object (IPOPT instances, functions),
0.06-0.12 s of the quick start's 1.2 s on the 2-core machine of results/benchmarks.md. Where nothing else runs
in the process (no other thread, no multiprocessing child, e.g. a Dask cluster's workers, whose shutdown
runs at exit), the standard streams are flushed and the process ends at once with the command's exit status;
otherwise it exits the ordinary way. :func:`hybridopt.commands.main.main` itself returns (tests and callers in Python).
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading


def _alone() -> bool:
    """Whether this process runs nothing but the finished command (one thread, no multiprocessing child)."""
    if threading.active_count() > 1:
        return False
    mp = sys.modules.get("multiprocessing")  # not imported: it started no child
    return mp is None or not mp.active_children()


def run() -> None:
    """Run the command line of ``sys.argv`` and end the process with its exit status."""
    from hybridopt.commands.main import main

    code = main()
    if not _alone():
        sys.exit(code)
    for stream in (sys.stdout, sys.stderr):
        # a pipe closed early (`| head`) or a stream main() closed: nothing left to flush
        with contextlib.suppress(OSError, ValueError):
            stream.flush()
    os._exit(code)
