"""Issue 29's speed figures (the series hybrid you can trust), measured by ``benchmarks/run.py``:

- the three-architecture comparison of a two-leg mission (two 30 km legs, 3 min hovers) at 1500 m ISA+15,
  300 kg payload, minimum gross mass: target <= 5 s on 2 cores (the issue measured 45 s);
- a series-hybrid mission solve (one 60 km leg between 3 min hovers, the same conditions; every branch,
  the hover ceiling included, as ``hybridopt solve --no-plots`` does: a branch child where a CPU is free; the
  serial time beside it): target <= 1.5 s;
- the Section 5 hybrid (problems/hybrid_400lb.yaml, its first branch) solved cold by the default strategy
  (:func:`hybridopt.solvers.orchestrator.solve_branch`: the default starts, the families, fallbacks where
  needed) against the minimal hand-written nlpsol of the same NLP (benchmarks/handwritten.py), interleaved:
  target <= 1.5x.

Each timed run starts from an empty solver cache (the builds are part of a user's first solve) except the
strategy ratio, whose solver is built once (the hand-written's build is not timed either).

    python benchmarks/run.py --trust      # these figures only (JSON)
"""

from __future__ import annotations

import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hybridopt.inputs.loader import load_problem  # noqa: E402
from hybridopt.inputs.problem import problem_from_dict  # noqa: E402
from hybridopt.solvers import orchestrator as api  # noqa: E402

#: the issue's conditions and payload
CONDITIONS = {"altitude": "1500 m", "temperature_offset": "15 K"}
TWO_LEGS = {"name": "issue 29: two 30 km legs, 3 min hovers, 1500 m ISA+15", "architecture": "all",
            "payload": "300 kg", "conditions": CONDITIONS,
            "mission": [{"hover": "3 min"}, {"cruise": {"distance": "30 km", "name": "outbound"}}, {"hover": "3 min"},
                        {"cruise": {"distance": "30 km", "name": "return"}}, {"hover": "3 min"}],
            "objective": "gross_mass"}
ONE_LEG = {"name": "issue 29: one 60 km leg, 3 min hovers, 1500 m ISA+15", "architecture": "series_hybrid",
           "payload": "300 kg", "conditions": CONDITIONS,
           "mission": [{"hover": "3 min"}, {"cruise": {"distance": "60 km", "name": "outbound"}}, {"hover": "3 min"}],
           "objective": "gross_mass"}
TARGETS = {"compare_s": 5.0, "mission_s": 1.5, "strategy_ratio": 1.5}


def _load_comparison(spec: dict) -> object:
    """A comparison problem from a mapping (through a file: the loader reads comparisons from files)."""
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "comparison.yaml"
        path.write_text(yaml.safe_dump(spec))
        return load_problem(path)


def _timed(fn, repeats: int, spread: list[float] | None = None) -> tuple[float, object]:
    """The median wall time [s] of ``repeats`` cold runs of ``fn`` and its last result; ``spread``: the
    fastest and slowest run appended."""
    times, out = [], None
    for _ in range(repeats):
        api.clear_cache()
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    if spread is not None:
        spread += [min(times), max(times)]
    return statistics.median(times), out


def bench_comparison(repeats: int = 1) -> dict[str, object]:
    """The three-architecture comparison of :data:`TWO_LEGS`, cold (as ``hybridopt solve`` of the file: a
    branch child where a CPU is free, ``compare_processes`` says whether one was): the median of ``repeats``
    runs, the fastest and slowest beside it (``compare_range_s``)."""
    from hybridopt.solvers.forked import free_cpu
    from hybridopt.trades.compare import solve_comparison

    cmp = _load_comparison(TWO_LEGS)
    processes = 2 if free_cpu() else 1
    spread: list[float] = []
    wall, res = _timed(lambda: solve_comparison(cmp, processes=processes), repeats, spread)
    per = {a: {"status": r.status, "objective": r.best.objective if r.best is not None else None,
               "solves": sum(s.extra.get("solves", 1) for s in r.solutions)} for a, r in res.results.items()}
    return {"compare_s": wall, "compare_status": res.status, "compare_architectures": per,
            "compare_processes": processes, "compare_runs": repeats, "compare_range_s": spread}


def bench_mission_solve(repeats: int = 1) -> dict[str, object]:
    """The series-hybrid mission :data:`ONE_LEG`, cold, every branch and the hover ceiling, as ``hybridopt solve
    --no-plots`` solves it (a branch child where a CPU is free, ``mission_processes`` says whether one was),
    and serially (``mission_serial_s``, the same answer)."""
    from hybridopt.solvers.forked import free_cpu

    problem = problem_from_dict(ONE_LEG)
    processes = 2 if free_cpu() else 1
    wall, res = _timed(lambda: api.solve(problem, speed_sweep=False, processes=processes), repeats)
    serial = _timed(lambda: api.solve(problem, speed_sweep=False), repeats)[0] if processes > 1 else wall
    return {"mission_s": wall, "mission_serial_s": serial, "mission_processes": processes,
            "mission_status": res.status, "mission_objective": res.best.objective if res.best is not None else None,
            "mission_solves": sum(s.extra.get("solves", 1) for s in res.solutions)}


def bench_strategy(repeats: int = 7) -> dict[str, object]:
    """The Section 5 hybrid's default-strategy cold solve against the hand-written nlpsol, interleaved."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import handwritten as hw

    problem = load_problem(ROOT / "problems" / "hybrid_400lb.yaml")
    branch = problem.branches()[0]
    api.clear_cache()
    first = api.solve_branch(problem, branch)  # the build (and its compiled instances) outside the timing
    hand = hw.series_hybrid()
    ours, theirs, ratios = [], [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        sol = api.solve_branch(problem, branch)
        t1 = time.perf_counter()
        rng, _, _ = hand.solve(hw.PAYLOAD)
        t2 = time.perf_counter()
        ours.append(t1 - t0)
        theirs.append(t2 - t1)
        ratios.append((t1 - t0) / (t2 - t1))
    return {"strategy_ms": 1e3 * statistics.median(ours), "hand_ms": 1e3 * statistics.median(theirs),
            "strategy_ratio": statistics.median(ratios), "strategy_solves": sol.extra.get("solves", 1),
            "strategy_gap": abs(sol.objective - rng) / abs(rng), "strategy_same_as_first": sol.objective ==
            first.objective}


def run(repeats: int = 3) -> dict[str, object]:
    """Every figure of this module, with the host's load average (the machine may be shared)."""
    load = os.getloadavg()
    # the comparison and the mission: medians of fewer runs than the strategy's (seconds each, not milliseconds)
    out = {**bench_comparison(max(1, repeats // 2)), **bench_mission_solve(max(1, repeats // 2)),
           **bench_strategy(repeats)}
    out["load_before"], out["load_after"] = load, os.getloadavg()
    return out


def rows(f: dict[str, object]) -> list[tuple[str, float, str, float]]:
    """(label, value, unit, target) rows for results/benchmarks.md."""
    return [
        (f"issue 29: 3-architecture comparison, two 30 km legs with hovers at 1500 m ISA+15, cold "
         f"({f['compare_status']}, {f['compare_processes']} process{'es' if f['compare_processes'] > 1 else ''}; "
         f"median of {f['compare_runs']} runs, {f['compare_range_s'][0]:.2f}-{f['compare_range_s'][1]:.2f} s)",
         f["compare_s"], "s", TARGETS["compare_s"]),
        (f"issue 29: series-hybrid mission solve, one 60 km leg, 4 branches and the hover ceiling, cold "
         f"({f['mission_status']}, {f['mission_solves']} solves, {f['mission_processes']} "
         f"process{'es' if f['mission_processes'] > 1 else ''}; serially {f['mission_serial_s']:.2f} s)",
         f["mission_s"], "s", TARGETS["mission_s"]),
        (f"issue 29: Section 5 hybrid cold solve, default strategy / hand-written nlpsol ({f['strategy_ms']:.1f} ms / "
         f"{f['hand_ms']:.1f} ms, {f['strategy_solves']} solves; optima equal to {f['strategy_gap']:.1e})",
         f["strategy_ratio"], "x", TARGETS["strategy_ratio"])]
