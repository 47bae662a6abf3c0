"""One pool for a solve and a comparison (issue 29): every architecture's steps (the branches, the fallbacks,
the retries, the infeasibility explanation, the hover ceiling) run as one job list per round, shared with one
forked child kept for every round. Each architecture's answer must be its own problem's solve, serially and
with two processes, bit for bit."""

from __future__ import annotations

import os

import pytest

from hybridopt.inputs.compare import comparison_from_dict
from hybridopt.solvers import forked
from hybridopt.solvers import orchestrator as api
from hybridopt.trades.compare import solve_comparison

#: a battery-electric and an IC engine of two branches for a 10 mi mission at 1500 m ISA+15 (each design's hover
#: ceiling after its branches)
SPEC = {"name": "pool", "architecture": ["battery_electric", "ic_engine"], "payload": "300 lb",
        "conditions": {"altitude": "1500 m", "temperature_offset": "15 K"},
        "design": {"battery_electric": {"battery_mass": {"min": "50 lb", "max": "3000 lb", "initial": "600 lb"}},
                   "ic_engine": {"fuel_mass": {"min": "1 lb", "max": "200 lb", "initial": "15 lb"}}},
        "branches": {"battery_electric": {"n_rotors": 4, "drive": "geared"}, "ic_engine": {"layout": ["H", "X"]}},
        "mission": [{"hover": "2 min"}, {"cruise": {"distance": "10 mi", "name": "outbound"}}, {"hover": "1 min"}],
        "objective": "gross_mass"}


def _answer(res):
    """Everything a result reports, per branch, and what follows the branches."""
    return ([(s.branch, s.status, s.iterations, s.objective, dict(s.values), s.extra.get("fallbacks"),
              s.extra.get("reason")) for s in res.solutions], res.infeasibility, res.hover_ceiling)


@pytest.fixture
def children(monkeypatch):
    """The pool children forked (their count), whatever the machine's load."""
    started, real = [], forked.Forked.start

    def start(*a, **kw):
        child = real(*a, **kw)
        if kw.get("serve") is not None and child is not None:
            started.append(child.pid)
        return child

    monkeypatch.setattr(forked.Forked, "start", start)
    return started


def _solved_three_ways(spec, monkeypatch):
    """(processes 2, processes 1, each architecture alone) of the comparison ``spec``, and the list lengths
    the pool mapped in the first."""
    cmp = comparison_from_dict(spec, source="pool.yaml")
    rounds = []
    real_map = forked.Pool.map
    monkeypatch.setattr(forked.Pool, "map", lambda self, fn, items, *a: rounds.append(len(items))
                        or real_map(self, fn, items, *a))
    api.clear_cache()
    parallel = solve_comparison(cmp, speed_sweep=False, processes=2)
    n = len(rounds)
    api.clear_cache()
    serial = solve_comparison(cmp, speed_sweep=False)
    alone = {}
    for arch, problem in cmp.problems.items():
        api.clear_cache()
        alone[arch] = api.solve(problem, speed_sweep=False)
    return parallel, serial, alone, rounds[:n]


@pytest.mark.skipif(not hasattr(os, "fork") or forked._cpus() < 2, reason="a child needs fork and two CPUs")
def test_a_pooled_comparison_is_each_architectures_own_solve(children, monkeypatch):
    """The comparison with two processes: one child for both rounds (the three branches of the two
    architectures, then the two designs' hover ceilings), every answer equal bit for bit to the serial
    comparison's and to the solve of each architecture's problem alone."""
    parallel, serial, alone, rounds = _solved_three_ways(SPEC, monkeypatch)
    assert len(children) == 1 and rounds == [3, 2]
    for arch, res in alone.items():
        assert _answer(parallel.results[arch]) == _answer(serial.results[arch]) == _answer(res)
        assert res.best is not None and res.hover_ceiling["altitude"] > 1500.0


@pytest.mark.slow
@pytest.mark.skipif(not hasattr(os, "fork") or forked._cpus() < 2, reason="a child needs fork and two CPUs")
def test_a_pooled_infeasible_architecture_is_its_own_solve(children, monkeypatch):
    """A battery-electric too small for the mission (its fallbacks and the infeasibility explanation run,
    pooled beside the IC engine's hover ceiling; ~11 s): the same answers three ways, one child."""
    spec = {**SPEC, "design": {**SPEC["design"], "battery_electric": {
        "battery_mass": {"min": "50 lb", "max": "60 lb", "initial": "55 lb"}}}}
    parallel, serial, alone, rounds = _solved_three_ways(spec, monkeypatch)
    assert len(children) == 1 and rounds[:2] == [3, 2]  # the branches, then the fallback beside the ceiling
    for arch, res in alone.items():
        assert _answer(parallel.results[arch]) == _answer(serial.results[arch]) == _answer(res)
    be = alone["battery_electric"]
    assert be.best is None and be.infeasibility["lines"] and be.solutions[0].extra["fallbacks"] == "run"


def _pid_of(tag: int) -> tuple[int, int]:
    return os.getpid(), tag


@pytest.mark.skipif(not hasattr(os, "fork") or forked._cpus() < 2, reason="a child needs fork and two CPUs")
def test_one_pool_child_serves_every_list_and_a_nested_list_while_busy_is_serial():
    """A :func:`forked.pooled` block forks one child at its first list of two or more items and keeps it for the
    later lists; a list mapped by a job the parent runs while a list is shared stays in the parent, and a
    pool's child never forks (its nested lists serial there)."""
    with forked.pooled(2) as pool:
        first = pool.map(_nested, list(range(6)))
        child = pool.child.pid
        second = pool.map(_nested, list(range(6)))
        assert pool.child.pid == child and pool.shared == 2
    assert pool.child is None and not forked._ACTIVE
    for out in (first, second):
        assert [t for _, t, _ in out] == list(range(6))
        pids = {p for p, _, _ in out}
        assert pids == {os.getpid(), child}
        for p, _, inner in out:  # the nested list: all in the process that ran the job
            assert {q for q, _ in inner} == {p}


def _nested(tag: int) -> tuple[int, int, list[tuple[int, int]]]:
    import time

    time.sleep(0.05)  # long enough that the child takes items too
    return os.getpid(), tag, forked.map_shared(_pid_of, [1, 2, 3], processes=2)


#: an IC engine (one branch) at 1500 m ISA+15 with two off-design cases: after the branch, three jobs of one
#: round (the two cases and the hover ceiling)
OFF_DESIGN = {"architecture": "ic_engine", "payload": "300 lb", "branches": {"layout": "X"},
              "conditions": {"altitude": "1500 m", "temperature_offset": "15 K"},
              "design": {"fuel_mass": {"min": "1 lb", "max": "200 lb", "initial": "15 lb"}},
              "mission": [{"hover": "2 min"}, {"cruise": {"distance": "10 mi", "name": "outbound"}},
                          {"hover": "1 min"}],
              "objective": "gross_mass",
              "off_design": [{"name": "light", "payload": "200 lb", "mission": [{"cruise": {"distance": "max"}}],
                              "objective": "range"},
                             {"name": "high", "mission": [{"hover": "1 min"}, {"cruise": "5 mi"}],
                              "conditions": {"altitude": "2000 m"}}]}


@pytest.mark.skipif(not hasattr(os, "fork") or forked._cpus() < 2, reason="a child needs fork and two CPUs")
def test_the_jobs_after_the_branches_are_shared_and_the_serial_ones(children, monkeypatch):
    """One problem's off-design cases and hover ceiling: one round of three jobs shared with the child (its only
    list: the single branch runs here, no child for it), each result the serial one's bit for bit."""
    from hybridopt.inputs.problem import problem_from_dict

    problem = problem_from_dict(OFF_DESIGN)
    rounds = []
    real_map = forked.Pool.map
    monkeypatch.setattr(forked.Pool, "map", lambda self, fn, items, *a: rounds.append((len(items), self.shared))
                        or real_map(self, fn, items, *a))
    api.clear_cache()
    parallel = api.solve(problem, speed_sweep=False, processes=2)
    assert rounds == [(1, 0), (3, 0)] and len(children) == 1
    api.clear_cache()
    serial = api.solve(problem, speed_sweep=False)
    assert [n for n, _ in parallel.off_design] == ["light", "high"]
    for (n, a), (m, b) in zip(parallel.off_design, serial.off_design, strict=True):
        assert (n, a.status, a.objective, dict(a.values)) == (m, b.status, b.objective, dict(b.values))
        assert a.success
    assert parallel.hover_ceiling == serial.hover_ceiling and serial.hover_ceiling["altitude"] > 1500.0
    assert _answer(parallel) == _answer(serial)
