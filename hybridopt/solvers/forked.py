"""Work of one ``hybridopt solve`` done by a forked child on the second CPU while the parent works.

Two jobs are cut out of the command's critical path this way:

- **the plots**: importing matplotlib takes about a third of the quick start's time (0.35 s, as long as the
  builds and solves together) and nothing of it depends on the result. A child is forked before the solve,
  imports the plotting modules while the parent builds and solves, then receives one job (the pickled result,
  a few kB), draws the figures and returns the paths written (or the exception raised, re-raised in the
  parent). The same functions on the same values: the same files, each written atomically by the child;
- **the steps of a solve** (:func:`hybridopt.solvers.orchestrator.solve` and ``solve_all``, a comparison's
  architectures together, with ``processes=2``): one child (:class:`Pool`, forked at the first list of two or
  more jobs and kept for the later ones, so that its solver builds serve them) and the parent take each
  round's jobs one at a time (the branches of every problem, then their fallbacks, then the explanations,
  off-design cases and hover ceilings; the parent from the front, the child from the back), the child returns
  its results (pickled as plain values): the same builds from the same starts, so the same solutions.

Where a child cannot help, the parent does the work itself, exactly as before: off Linux, no free CPU (one
CPU, or other processes' tasks runnable on every other CPU: :func:`free_cpu`), a job that does not pickle, a
child that died (its reply missing). Ctrl-C reaches both processes (one process group): the child's atomic
writes clean up their temporary files and the parent reaps it.
"""

from __future__ import annotations

import contextlib
import importlib
import os
import pickle
import signal
import sys
import time
from collections.abc import Callable, Iterator
from typing import Any

from hybridopt.util import activity, termination

#: this process's ends of its live children's pipes (a later child closes its copies)
_PARENT_FDS: set[int] = set()


def _cpus() -> int:
    """CPUs this process may run on (its affinity where the platform tells it)."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def _runnable() -> int | None:
    """Tasks of other processes runnable on the machine now (``/proc/loadavg`` less this process's own running
    threads, e.g. a BLAS worker still spinning after the imports); None where unknown."""
    try:
        with open("/proc/loadavg") as f:
            running = int(f.read().split()[3].split("/")[0])
        own = 0
        for task in os.listdir("/proc/self/task"):
            with contextlib.suppress(OSError), open(f"/proc/self/task/{task}/stat") as f:
                own += f.read().rsplit(")", 1)[1].split()[0] == "R"
        return max(running - max(own, 1), 0)
    except (OSError, ValueError, IndexError):
        return None


def free_cpu() -> bool:
    """Whether a second CPU is likely free for a child: two or more CPUs and, at this instant, fewer tasks of
    other processes runnable than CPUs less this one's (else a load average over the last minute below CPUs -
    0.5). On a busy machine the child would wait for a CPU while the parent waits for the child.
    ``HYBRIDOPT_FORK=0`` in the environment: never (a sandbox that forbids ``fork``, a serial timing)."""
    if os.environ.get("HYBRIDOPT_FORK", "1").strip() == "0":
        return False
    cpus = _cpus()
    if cpus < 2:
        return False
    others = _runnable()
    if others is not None:
        return others < cpus - 1
    try:
        return os.getloadavg()[0] < cpus - 0.5
    except (AttributeError, OSError):  # no load figure at all: the CPU count decides
        return True


def _read_all(fd: int) -> bytes:
    chunks = []
    while chunk := os.read(fd, 1 << 16):
        chunks.append(chunk)
    return b"".join(chunks)


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


class Forked:
    """A forked child that imported some modules; :meth:`run` (or :meth:`send`, then :meth:`receive`) hands it
    one job.

    Use :func:`started` around the solve (``with started() as plotter``); it gives None where a child cannot
    help (then draw in this process).
    """

    def __init__(self, pid: int, jobs: int, replies: int) -> None:
        self.pid, self._jobs, self._replies = pid, jobs, replies
        self._state = "idle"  # "sent": a job is running; "answered": its reply is read, the child exits

    @classmethod
    def start(cls, imports: tuple[str, ...] = ("hybridopt.output.plots.standard", "hybridopt.output.plots.compare"), *,
              check: bool = True, serve: Any = None) -> Forked | None:
        """Fork the child (it starts importing ``imports`` at once); None off Linux or, with ``check``, without
        a free CPU (:func:`free_cpu`; ``check=False``: the caller has decided). ``serve``: a :class:`Pool`'s
        shared (front, back) counters, created before the fork so that the child inherits the same shared
        memory: the child serves job lists (:func:`_serve`) instead of one job."""
        # Linux only: where fork is Python's own default for worker processes (macOS's frameworks are not
        # fork-safe, and a child that hangs would hang the command)
        if not hasattr(os, "fork") or not sys.platform.startswith("linux") or (check and not free_cpu()):
            return None
        jobs_r, jobs_w = os.pipe()
        replies_r, replies_w = os.pipe()
        for stream in (sys.stdout, sys.stderr):  # nothing buffered may be written twice
            with contextlib.suppress(Exception):
                stream.flush()
        # SIGINT held over the fork: a Ctrl-C at that instant reaches the child once its handler is installed
        mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        parent = os.getpid()
        try:
            pid = os.fork()
        except OSError:
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)
            for fd in (jobs_r, jobs_w, replies_r, replies_w):
                os.close(fd)
            return None
        if pid == 0:  # pragma: no cover (runs in the child; its effects are tested)
            # the child never returns into the parent's code: SIGINT stays blocked until inside the try (a Ctrl-C
            # during the set-up, e.g. the parent closing an idle child at once, ended the child in the parent's
            # code: a second `interrupted`, a second test session's report)
            try:
                signal.signal(signal.SIGINT, signal.default_int_handler)  # Ctrl-C: the atomic writes clean up
                termination.die_with_parent(parent, signal.SIGINT)  # a killed parent: the same clean-up
                for fd in _PARENT_FDS:  # another child's pipe ends: its EOF must not wait for this process
                    with contextlib.suppress(OSError):
                        os.close(fd)
                os.close(jobs_w)
                os.close(replies_r)
                signal.pthread_sigmask(signal.SIG_SETMASK, mask)
                if serve is None:
                    _child(jobs_r, replies_w, imports)
                else:
                    _serve(jobs_r, replies_w, serve)
            finally:
                os._exit(1)
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        os.close(jobs_r)
        os.close(replies_w)
        _PARENT_FDS.update((jobs_w, replies_r))
        return cls(pid, jobs_w, replies_r)

    def send(self, fn: Callable[..., Any], *args: Any) -> bool:
        """Hand the child the job ``fn(*args)`` (``fn`` a module-level function, ``args`` picklable) and return
        at once; False where it cannot be sent (the child is ended: run the job here)."""
        try:
            _write_all(self._jobs, pickle.dumps((fn, args)))
        except (OSError, pickle.PicklingError, TypeError, AttributeError):
            self.close()
            return False
        os.close(self._jobs)
        _PARENT_FDS.discard(self._jobs)
        self._jobs = -1
        self._state = "sent"
        return True

    def receive(self, fn: Callable[..., Any], *args: Any) -> Any:
        """The sent job's result, or its exception raised here; ``fn(*args)`` in this process where the child
        gives no answer (it died: killed, out of memory)."""
        reply = _read_all(self._replies)
        self._state = "answered"  # the reply pipe is closed: the child is exiting
        self.close()
        try:
            kind, value = pickle.loads(reply)
        except Exception:
            return fn(*args)
        if kind == "error":
            raise value
        return value

    def run(self, fn: Callable[..., Any], *args: Any) -> Any:
        """``fn(*args)`` in the child: :meth:`send`, then :meth:`receive` (here where it cannot be sent)."""
        return self.receive(fn, *args) if self.send(fn, *args) else fn(*args)

    def close(self) -> None:
        """End the child and reap it: one without a job is terminated (it holds nothing), one still working
        (this process was interrupted) gets SIGINT, so that its atomic writes clean up, and SIGKILL after 5 s."""
        for fd in (self._jobs, self._replies):
            if fd >= 0:
                os.close(fd)
                _PARENT_FDS.discard(fd)
        self._jobs = self._replies = -1
        if not self.pid:
            return
        pid, self.pid = self.pid, 0
        # a child already reaped or gone (ChildProcessError, ProcessLookupError) has nothing left to end
        with contextlib.suppress(ChildProcessError, ProcessLookupError):
            if self._state == "idle":
                os.kill(pid, signal.SIGTERM)
            elif self._state == "sent":
                os.kill(pid, signal.SIGINT)
                for _ in range(100):
                    if os.waitpid(pid, os.WNOHANG)[0]:
                        return
                    time.sleep(0.05)
                os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)

    def __enter__(self) -> Forked:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


@contextlib.contextmanager
def started(enabled: bool = True) -> Iterator[Forked | None]:
    """A :class:`Forked` plot child for the block (None where not ``enabled``, the caller's decision, e.g. by
    :func:`free_cpu`, or off Linux), ended and reaped after it."""
    plotter = Forked.start(check=False) if enabled else None
    try:
        yield plotter
    finally:
        if plotter is not None:
            plotter.close()


def _reply(fn: Callable[..., Any], *args: Any) -> bytes:  # pragma: no cover (runs in a child)
    """The pickled reply of a child's job ``fn(*args)``: ("ok", its result) or ("error", the exception raised)."""
    try:
        reply: tuple[str, Any] = ("ok", fn(*args))
    except Exception as e:
        reply = ("error", e)
    try:
        return pickle.dumps(reply)
    except Exception:
        return pickle.dumps(("error", RuntimeError(f"the child's job failed: {reply[1]!r}")))


def _child(jobs: int, replies: int, imports: tuple[str, ...]) -> None:  # pragma: no cover (runs in the child)
    """Import ``imports``, wait for one job, run it, send back its result or exception, exit."""
    code = 0
    try:
        for name in imports:  # what this process exists for: imported while the parent works
            importlib.import_module(name)

        data = _read_all(jobs)
        if data:
            fn, args = pickle.loads(data)
            _write_all(replies, _reply(fn, *args))
    except BaseException:  # an interrupt or a broken pipe: the parent reports it
        code = 1
    finally:
        os._exit(code)


def _take(turns: Any, front: bool) -> int | None:
    """The next index of the shared counters ``turns`` from the front (the parent's) or the back (the child's);
    None when all are taken."""
    with turns.get_lock():
        lo, hi = turns[0], turns[1]
        if lo >= hi:
            return None
        if front:
            turns[0] = lo + 1
            return lo
        turns[1] = hi - 1
        return hi - 1


def _take_all(fn: Callable[..., Any], items: list[Any], args: tuple[Any, ...], turns: Any, front: bool = False
              ) -> dict[int, Any]:
    """``fn(*args, item)`` of every item this process takes from the shared counters, by index."""
    out = {}
    while (i := _take(turns, front)) is not None:
        out[i] = fn(*args, items[i])
    return out


def _send_frame(fd: int, data: bytes) -> None:
    _write_all(fd, len(data).to_bytes(8, "little") + data)


def _read_exactly(fd: int, n: int) -> bytes | None:
    chunks, left = [], n
    while left:
        chunk = os.read(fd, min(left, 1 << 20))
        if not chunk:
            return None
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def _recv_frame(fd: int) -> bytes | None:
    """One length-prefixed message of the pipe ``fd``; None at its end (the other process closed it or died)."""
    head = _read_exactly(fd, 8)
    return None if head is None else _read_exactly(fd, int.from_bytes(head, "little"))


#: whether this process is a pool's child: its jobs never fork again (two CPUs are already busy)
_IN_CHILD = [False]
#: the pool of the running :func:`pooled` block (a nested solve's jobs go to it while it is idle)
_ACTIVE: list[Pool] = []


class Pool:
    """One forked child that serves several job lists in turn (:meth:`map`), forked at the first list of two or
    more items and kept until :meth:`close`: its solver cache (the builds it made) serves the later lists,
    which a child per list would build again. Use :func:`pooled`."""

    def __init__(self, processes: int = 2) -> None:
        self.processes = processes
        self.child: Forked | None = None
        self.busy = False  # a list is being shared: a job run here meanwhile maps its own list serially
        self.dead = False  # the child could not be forked or gave no answer: every later list is serial
        self.maps = self.shared = 0  # lists mapped, lists shared with the child (counted for tests and profiles)
        self._turns: Any = None

    def _ensure_child(self) -> bool:
        if self.child is None and not self.dead:
            import multiprocessing  # here: 20 ms of imports a command that forks nothing never pays

            self._turns = multiprocessing.get_context("fork").Array("i", [0, 0])
            self.child = Forked.start(imports=(), check=False, serve=self._turns)
            self.dead = self.child is None
        return self.child is not None

    def map(self, fn: Callable[..., Any], items: list[Any], *args: Any) -> list[Any]:
        """``[fn(*args, item) for item in items]``, shared with the child as :func:`map_shared` describes: serial
        for fewer than two items, one process, in a pool's child, while this pool shares another list (a job
        of that list run here) or where no child can be forked."""
        self.maps += 1
        if (self.processes < 2 or len(items) < 2 or self.busy or _IN_CHILD[0] or not hasattr(os, "fork")
                or not self._ensure_child()):
            return [fn(*args, item) for item in items]
        self._turns[0], self._turns[1] = 0, len(items)  # the child touches them only once it has the list
        try:
            data = pickle.dumps((fn, items, args))
        except (pickle.PicklingError, TypeError, AttributeError):
            return [fn(*args, item) for item in items]
        done: dict[int, Any] = {}
        self.busy, self.child._state = True, "sent"
        try:
            _send_frame(self.child._jobs, data)
            done = _take_all(fn, items, args, self._turns, front=True)
            activity.note(f"waiting for the second process (it took {len(items) - len(done)} of {len(items)} jobs)")
            reply = _recv_frame(self.child._replies)
        except OSError:
            reply = None
        finally:
            self.busy = False
        if reply is None:  # the child died (killed, out of memory): the rest here, and no child from now on
            self.close()
            self.dead = True
        else:
            self.child._state = "idle"
            kind, value = pickle.loads(reply)
            if kind == "error":
                raise value
            done.update(value)
            self.shared += 1
        return [done[i] if i in done else fn(*args, item) for i, item in enumerate(items)]

    def close(self) -> None:
        """End the child (if any) and reap it."""
        if self.child is not None:
            self.child.close()
            self.child = None


@contextlib.contextmanager
def pooled(processes: int = 2) -> Iterator[Pool]:
    """The running block's :class:`Pool`: the enclosing :func:`pooled` block's where there is one (a nested solve
    of a job the parent runs: an infeasibility explanation's re-solves share its child), else a new one,
    closed after the block."""
    if processes < 2 or _ACTIVE:  # one process: serial, whatever the enclosing block
        yield _ACTIVE[-1] if processes >= 2 else Pool(1)
        return
    pool = Pool(processes)
    _ACTIVE.append(pool)
    try:
        yield pool
    finally:
        _ACTIVE.pop()
        pool.close()


def _serve(jobs: int, replies: int, turns: Any) -> None:  # pragma: no cover (runs in a pool's child)
    """A pool's child: take items of each list received (:func:`_take_all` from the back), send back those done
    (or the exception raised), until the parent closes the pipe."""
    _IN_CHILD[0] = True
    _ACTIVE.clear()
    activity.mute()
    while (data := _recv_frame(jobs)) is not None:
        fn, items, args = pickle.loads(data)
        _send_frame(replies, _reply(_take_all, fn, items, args, turns))
    os._exit(0)


def map_shared(fn: Callable[..., Any], items: list[Any], *args: Any, processes: int = 1) -> list[Any]:
    """``[fn(*args, item) for item in items]``, with ``processes`` 2 shared with a forked child: the parent takes
    the items from the front, the child from the back, each the next as it finishes one, so that one slow item
    leaves the other process the rest (a fixed half each waits for the half holding it; taking from one end,
    the parent, which has the hover ceiling still to do, took the issue-29 mission's slowest branch last).
    ``fn`` a module-level function, ``args`` and the results picklable; each result is ``fn``'s own whichever
    process ran it. Serial for fewer than two items, one process or where no child can be forked; an item the
    child took but never answered (it died) is done here. The child is the running :func:`pooled` block's (kept
    for its later lists), else one for this list."""
    if processes < 2:
        return [fn(*args, item) for item in items]
    with pooled(processes) as pool:
        return pool.map(fn, items, *args)
