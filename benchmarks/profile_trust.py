"""Where issue 29's solve time goes: IPOPT solves, iterations and wall time per role of the strategy, the NLP
builds and IPOPT instance compiles beside them, and the rest (Python).

Roles (:mod:`hybridopt.solvers.strategy`, :mod:`hybridopt.solvers.orchestrator`): ``main`` (the default starts,
the deferred one, the restart from an iteration limit; for the series hybrid each battery family's, solved as a
problem of its own: strategy.family_steps), ``family`` (a family start that fixes no bounds: the generator-speed
closures from below and above), ``freed`` (battery assist re-solved from the no-battery optimum), ``fallback``
(redrawn starts, the walk up in payload), ``retry`` (a failed branch from the solved branches' values: no
longer a step of the solve, ``orchestrator.NO_RETRY``), ``ceiling`` (the hover ceiling's bisection),
``neighbour`` (a study point from its neighbour's solution: the second candidate of a point that is a problem of
its own, every solve of any other point: the map's IC-engine and battery-electric cells). Serial, one process,
an empty solver cache: the figures are work, not the wall time of ``processes=2``.

    python benchmarks/profile_trust.py mission      # one 60 km leg (benchmarks/trust.py ONE_LEG)
    python benchmarks/profile_trust.py compare      # the two-leg mission, each architecture (TWO_LEGS)
    python benchmarks/profile_trust.py map          # the 30-cell map of problems/map_payload_distance.yaml
"""

from __future__ import annotations

import argparse
import collections
import functools
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import trust  # noqa: E402

from hybridopt.missions import mission  # noqa: E402
from hybridopt.optimizer import ipopt, nlp  # noqa: E402
from hybridopt.solvers import orchestrator, robust, strategy  # noqa: E402
from hybridopt.trades import studies  # noqa: E402

_ROLE = ["main"]
_SOLVES: list[tuple[str, str, int, float]] = []  # (role, IPOPT status, iterations, wall s)
_TIMES = collections.Counter()
_COUNTS = collections.Counter()


def _as(role: str, fn):
    """``fn`` with its solves counted under ``role``."""
    @functools.wraps(fn)
    def run(*a, **k):
        old, _ROLE[0] = _ROLE[0], role
        try:
            return fn(*a, **k)
        finally:
            _ROLE[0] = old
    return run


def _timed(label: str, fn):
    @functools.wraps(fn)
    def run(*a, **k):
        t0 = time.perf_counter()
        try:
            return fn(*a, **k)
        finally:
            _TIMES[label] += time.perf_counter() - t0
            _COUNTS[label] += 1
    return run


def install() -> None:
    """Wrap the solve path's functions (this process only)."""
    solve = nlp.Solver.solve

    def counted(self, params=None, **kw):
        t0 = time.perf_counter()
        sol = solve(self, params, **kw)
        _SOLVES.append((_ROLE[0], str(sol.extra.get("ipopt_status")), sol.iterations, time.perf_counter() - t0))
        return sol

    nlp.Solver.solve = counted
    strategy._family = _as("family", strategy._family)
    strategy.solving = _Proxy(robust, "freed")  # battery assist from the no-battery optimum (a Solution start)
    studies._neighbour_solve = _as("neighbour", studies._neighbour_solve)
    orchestrator._retry_from = _as("retry", orchestrator._retry_from)
    orchestrator.hover_ceiling = _as("ceiling", orchestrator.hover_ceiling)
    studies.solving = _Proxy(robust, "neighbour")
    families = strategy.solve_families

    def solve_families(solver, params, bounds, starts, extra, fallbacks, fams, deferred=(), more=False, **kw):
        return families(solver, params, bounds, starts, extra, [_as("fallback", f) if callable(f) else f
                                                                for f in fallbacks], fams, deferred, more, **kw)

    strategy.solve_families = solve_families
    pending = strategy.with_fallbacks  # the fallbacks the orchestrator runs after every branch's first pass

    def with_fallbacks(failed, fallbacks, *a):
        return pending(failed, [_as("fallback", f) if callable(f) else f for f in fallbacks], *a)

    strategy.with_fallbacks = with_fallbacks
    mission.build = _timed("mission builds", mission.build)
    ipopt.Instance.__init__ = _timed("IPOPT instance compiles", ipopt.Instance.__init__)
    warm = ipopt.Instance.warm_instance
    compile_warm = _timed("IPOPT warm instance compiles", warm)
    ipopt.Instance.warm_instance = lambda self: (compile_warm if self._warm is None else warm)(self)


class _Proxy:
    """:mod:`hybridopt.solvers.robust` as a caller sees it, its ``attempt`` from a previous Solution counted as
    ``role`` (the study runner's neighbour candidate; a family's re-solve from its optimum)."""

    def __init__(self, module, role: str) -> None:
        self._module = module
        attempt = module.attempt

        def labelled(solver, params, bounds, start, **kw):
            if isinstance(start, nlp.Solution):
                return _as(role, attempt)(solver, params, bounds, start, **kw)
            return attempt(solver, params, bounds, start, **kw)

        self.attempt = labelled

    def __getattr__(self, name):
        return getattr(self._module, name)


def run(case: str) -> float:
    """Solve ``case`` once; its wall time [s]."""
    t0 = time.perf_counter()
    if case == "mission":
        orchestrator.solve(trust.problem_from_dict(trust.ONE_LEG), speed_sweep=False)
    elif case == "compare":
        from hybridopt.trades.compare import solve_comparison

        solve_comparison(trust._load_comparison(trust.TWO_LEGS), speed_sweep=False)
    else:
        from hybridopt.inputs.checks import Ctx
        from hybridopt.inputs.loader import load_problem
        from hybridopt.inputs.map_axes import resolve
        from hybridopt.trades import archmap

        cmp = load_problem(ROOT / "problems" / "map_payload_distance.yaml")
        x = resolve(Ctx(), "x", cmp, "payload", {"from": "100 lb", "to": "500 lb", "points": 5})
        y = resolve(Ctx(), "y", cmp, "mission.outbound.distance", {"from": "5 mi", "to": "60 mi", "points": 6})
        archmap.run_map(cmp, x, y, workers=1)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=("mission", "compare", "map"))
    case = ap.parse_args().case
    install()
    wall = run(case)
    table = collections.defaultdict(lambda: [0, 0, 0.0, 0])
    for role, status, its, dt in _SOLVES:
        row = table[role]
        row[0], row[1], row[2] = row[0] + 1, row[1] + its, row[2] + dt
        row[3] += status == "Maximum_Iterations_Exceeded"
    print(f"{case}: {wall:.2f} s wall, {len(_SOLVES)} IPOPT solves, {sum(s[2] for s in _SOLVES)} iterations")
    print("| role | solves | at the iteration limit | iterations | IPOPT s |\n|---|---|---|---|---|")
    for role, (n, its, dt, limit) in sorted(table.items(), key=lambda kv: -kv[1][2]):
        print(f"| {role} | {n} | {limit} | {its} | {dt:.2f} |")
    ipopt_s = sum(s[3] for s in _SOLVES)
    for label in ("mission builds", "IPOPT instance compiles", "IPOPT warm instance compiles"):
        print(f"{label}: {_COUNTS[label]}, {_TIMES[label]:.2f} s")
    # the compiles run inside the first solve of their pattern: counted once, in the rest
    rest = wall - ipopt_s - _TIMES["mission builds"]
    print(f"IPOPT solves (compiles on first use included) {ipopt_s:.2f} s, builds {_TIMES['mission builds']:.2f} s, "
          f"the rest {rest:.2f} s")


if __name__ == "__main__":
    main()
