"""``hybridopt solve`` draws its plots in a child forked before the solve and solves half the branches in another
(hybridopt.solvers.forked): the figures and solutions must be bit for bit the ones of the solving process, an error
must reach the parent as itself, and a child that cannot answer must leave the work to the parent."""

from __future__ import annotations

import errno
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hybridopt.inputs.loader import load_problem
from hybridopt.output import result_files
from hybridopt.solvers import forked
from hybridopt.solvers import orchestrator as api
from hybridopt.util.files import OutputError

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(not hasattr(os, "fork") or forked._cpus() < 2, reason="a child needs fork and two CPUs")


FREE_CPU = forked.free_cpu


@pytest.fixture(autouse=True)
def _idle(monkeypatch):
    """A child is forked whatever the machine's load (the tests check the child's work, not the heuristic)."""
    monkeypatch.setattr(forked, "free_cpu", lambda: True)


def _pid_and_plotting_loaded() -> tuple[int, bool]:
    return os.getpid(), "hybridopt.output.plots.standard" in sys.modules


def _refuse(path: str) -> None:
    raise OutputError(errno.EACCES, f"cannot write {path}: permission denied")


def _sleep(seconds: float) -> None:
    time.sleep(seconds)


def _answer_here_only(parent: int) -> str:
    if os.getpid() != parent:
        os._exit(3)  # the child dies without a reply
    return "drawn by the parent"


def test_a_job_runs_in_the_child_that_imported_the_plotting_modules():
    with forked.started() as plotter:
        assert plotter is not None
        pid, loaded = plotter.run(_pid_and_plotting_loaded)
    assert pid != os.getpid() and loaded
    assert plotter.pid == 0  # reaped
    with forked.started(enabled=False) as none:
        assert none is None


def test_the_childs_error_is_raised_in_the_parent():
    with forked.started() as plotter, pytest.raises(OutputError, match="cannot write x.png: permission"):
        plotter.run(_refuse, "x.png")


def test_a_child_that_dies_or_a_job_that_cannot_be_sent_leaves_the_drawing_to_the_parent():
    with forked.started() as plotter:
        assert plotter.run(_answer_here_only, os.getpid()) == "drawn by the parent"
    with forked.started() as plotter:
        assert plotter.run(lambda k: 2 * k, 21) == 42  # a lambda does not pickle: run here


def test_an_idle_or_interrupted_child_is_ended_and_reaped_at_once():
    for job in (None, 30.0):  # no job sent (an infeasible solve: no plots); a job still running (Ctrl-C here)
        child = forked.Forked.start(imports=())
        pid = child.pid
        if job is not None:
            assert child.send(_sleep, job)
        t0 = time.perf_counter()
        child.close()
        assert time.perf_counter() - t0 < 3.0  # SIGTERM / SIGINT, not the 30 s job
        with pytest.raises(ChildProcessError):
            os.waitpid(pid, 0)  # reaped
        assert not forked._PARENT_FDS


def test_no_child_without_a_free_cpu(monkeypatch):
    monkeypatch.setattr(forked, "_cpus", lambda: 2)
    for others, free in ((0, True), (1, False), (5, False)):  # 2 CPUs: free while no other process runs
        monkeypatch.setattr(forked, "_runnable", lambda others=others: others)
        assert FREE_CPU() is free
    monkeypatch.setattr(forked, "_runnable", lambda: None)  # no run queue figure: the last minute's load
    for load, free in ((0.2, True), (1.4, True), (1.5, False), (2.4, False)):
        monkeypatch.setattr(os, "getloadavg", lambda load=load: (load, load, load))
        assert FREE_CPU() is free
    runnable = forked._runnable
    monkeypatch.setattr(forked, "_runnable", lambda: 0)
    monkeypatch.setenv("HYBRIDOPT_FORK", "0")  # the user's switch: never a child
    assert FREE_CPU() is False
    monkeypatch.delenv("HYBRIDOPT_FORK")
    assert FREE_CPU() is True
    monkeypatch.setattr(forked, "_runnable", runnable)
    monkeypatch.setattr(forked, "_cpus", lambda: 1)
    assert FREE_CPU() is False
    monkeypatch.setattr(forked, "free_cpu", FREE_CPU)
    assert forked.Forked.start() is None  # one CPU: the parent does the work
    busy = subprocess.Popen([sys.executable, "-c", "while True: pass"])  # another process, always runnable
    try:
        time.sleep(0.3)
        counts = [forked._runnable() for _ in range(5)]
    finally:
        busy.kill()
        busy.wait()
    assert all(c is None for c in counts) or max(c for c in counts if c is not None) >= 1


def test_solve_writes_the_figures_the_solving_process_draws(tmp_path):
    out = tmp_path / "cli"
    subprocess.run([sys.executable, "-m", "hybridopt.commands.main", "solve",
                    str(ROOT / "problems" / "quickstart.yaml"),
                    "--output", str(out), "--quiet"], check=True, cwd=tmp_path)
    problem = load_problem(ROOT / "problems" / "quickstart.yaml")
    here = tmp_path / "here"
    here.mkdir()
    written = result_files.result_figures(api.solve(problem), here)
    names = sorted(p.name for p in written)
    assert names == ["mass_breakdown.png", "performance_vs_speed.png"]
    for name in names:
        assert (out / name).read_bytes() == (here / name).read_bytes()
    assert not [p for p in out.iterdir() if p.name.endswith(".tmp")]


def test_branches_solved_by_a_child_are_the_serial_solutions():
    """``processes=2`` (what ``hybridopt solve`` asks): the second half of the four branches solved in a forked
    child, every solution bit for bit the serial one's, in branch order; the best branch and the speed sweep
    follow unchanged."""
    problem = load_problem(ROOT / "problems" / "hybrid_400lb.yaml")
    api.clear_cache()
    parallel = api.solve(problem, processes=2)
    api.clear_cache()
    serial = api.solve(problem)
    assert [s.branch for s in parallel.solutions] == [s.branch for s in serial.solutions] and len(serial.solutions) == 4
    for a, b in zip(parallel.solutions, serial.solutions, strict=True):
        assert (a.status, a.iterations, a.objective) == (b.status, b.iterations, b.objective)
        assert dict(a.values) == dict(b.values)
    assert parallel.best.branch == serial.best.branch
    assert parallel.speed_sweep == serial.speed_sweep


def test_a_ctrl_c_at_the_fork_never_runs_the_parents_code_in_the_child(tmp_path):
    """A SIGINT that reaches the child while it sets itself up (held over the fork, delivered when it unblocks)
    ends the child; it never raises into the parent's code that the child's copy of the stack holds (measured
    before: 7 of 8 runs of the test above on a loaded machine, the child going on to print a second
    `interrupted` / test report)."""
    parent, escaped = os.getpid(), tmp_path / "escaped"
    for _ in range(5):
        try:
            child = forked.Forked.start(imports=())
        except KeyboardInterrupt:
            if os.getpid() != parent:  # only a child whose interrupt escaped gets here
                escaped.write_text("the child ran the parent's code")
                os._exit(0)
            raise
        os.kill(child.pid, signal.SIGINT)  # at once: the child is still setting up
        pid, status = os.waitpid(child.pid, 0)
        child.pid = 0  # reaped here; close() closes the pipes
        child.close()
        assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 1  # the child's own exit, not the caller's
    assert not escaped.exists()
    assert not forked._PARENT_FDS


def _pid_and_square(scale: int, x: int) -> tuple[int, int]:
    time.sleep(0.05)  # long enough that the child, once forked, takes items too
    return os.getpid(), scale * x * x


def test_map_shared_gives_each_item_once_in_order_from_both_processes():
    """:func:`forked.map_shared` (the branches of ``processes=2``): every item's result exactly once, in the
    items' order, the parent taking them from the front and the child from the back; serial with one process
    or one item."""
    items = list(range(12))
    out = forked.map_shared(_pid_and_square, items, 3, processes=2)
    assert [v for _, v in out] == [3 * x * x for x in items]
    pids = [p for p, _ in out]
    assert pids[0] == os.getpid() and pids[-1] != os.getpid()  # each end taken by its own process
    assert len(set(pids)) == 2 and pids == sorted(pids, key=lambda p: p != os.getpid())
    assert not forked._ACTIVE and not forked._PARENT_FDS
    assert {p for p, _ in forked.map_shared(_pid_and_square, items, 1)} == {os.getpid()}
    assert forked.map_shared(_pid_and_square, [5], 2, processes=2) == [(os.getpid(), 50)]


def test_failed_branches_beside_solved_ones_are_the_serial_answers_with_a_child(monkeypatch):
    """``processes=2`` with failed branches (the second and fourth branch of the Section 5 hybrid said infeasible
    without a solve, as a branch no design of which meets a requirement) beside solved ones: no retry from the
    solved branches' values (``orchestrator.NO_RETRY``), their reasons as given, every branch the serial one's
    bit for bit, in branch order."""
    from hybridopt.inputs.safety import infeasible_solution

    solve_branch = api.solve_branch

    def failing(problem, branch, **kw):
        if problem.branches().index(branch) % 2:
            return infeasible_solution(problem, branch, "made to fail by the test")
        return solve_branch(problem, branch, **kw)

    monkeypatch.setattr(api, "solve_branch", failing)
    problem = load_problem(ROOT / "problems" / "hybrid_400lb.yaml")
    api.clear_cache()
    parallel = api.solve(problem, processes=2, speed_sweep=False)
    api.clear_cache()
    serial = api.solve(problem, speed_sweep=False)
    failed = [s for s in serial.solutions if not s.success]
    assert len(failed) == 2 and all(s.extra == {"reason": "made to fail by the test", "starts": 0} for s in failed)
    for a, b in zip(parallel.solutions, serial.solutions, strict=True):
        assert (a.branch, a.status, a.iterations, str(a.objective)) == (b.branch, b.status, b.iterations,
                                                                         str(b.objective))  # nan: failed
        assert dict(a.values) == dict(b.values) and a.extra.get("reason") == b.extra.get("reason")


def _dies_in_the_child(parent: int, marker: str, x: int) -> tuple[int, int]:
    if os.getpid() != parent:
        Path(marker).write_text(str(x))  # the item it took
        os._exit(3)  # the child dies on its first item: no answer for it
    time.sleep(0.2)  # the parent is slow: the child takes an item
    return os.getpid(), x + 1


def test_map_shared_does_here_what_a_dead_child_took(tmp_path):
    """An item the child took and never answered (it died) is done by the parent: every result there, in order."""
    marker = tmp_path / "taken"
    out = forked.map_shared(_dies_in_the_child, list(range(4)), os.getpid(), str(marker), processes=2)
    assert marker.read_text() == "3"  # the child took the last item, then died
    assert out == [(os.getpid(), x + 1) for x in range(4)]
    assert not forked._ACTIVE and not forked._PARENT_FDS
