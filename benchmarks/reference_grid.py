"""The report's sequential procedure against the NLP at EQUAL ACCURACY, the NLP's build included (issue 14 (c)).

The reference procedure (hybridopt/reference/: fixed-point closure, speed scan + golden section, an outer grid
over the design variables) has no build, so the NLP pays its own (solver build, start point, solve). "Equal
accuracy" means: the reference's best grid point is within ``accuracy`` (relative, of the objective) of the
NLP's optimum. The grid is zoomed coarse-to-fine around its best point, as a user of the reference would do,
and stopped at the first level that reaches the accuracy; that stop knows the NLP's answer, which a real user
does not, so the reference's cost is a lower bound and the speed-up is too. The golden-section speed width is
matched to the accuracy (range errs by about its square), so the reference does no more work than needed.

    python benchmarks/run.py --reference-grid   # runs the hybrid grid (~10-20 min) and records its figures

The series hybrid's full design space (stage ratios n_I, n_II, battery power fraction, fuel mass, all free in
the model's bounds; cruise speed; hover generator speed by the Fig 47 minimum-m_egg rule, as the reference
does) is the slow case: one grid point costs a Fig 43 closure with the Fig 47 search at every pass plus a speed
scan with a running-line search per node, about 0.7 s. Its figures are recorded in results/reference_grid.json
by a real run with the date measured, and benchmarks/run.py reports them.
"""

from __future__ import annotations

import datetime
import itertools
import json
import math
import statistics
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import numpy as np

from hybridopt.solvers import orchestrator as api
from hybridopt.util import units

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "results" / "reference_grid.json"
HYBRID_ACCURACY = 1e-3  # 0.1 % of range: the reference's closure differs from the NLP's by ~1.3e-4 at one design
HYBRID_SPEED_TOL = 1e-3  # golden-section width: costs 2e-5 of range at the optimum (measured), well inside 0.1 %
HYBRID_DESIGN = {"fuel_mass": "free", "gear_ratio_I": "free", "gear_ratio_II": "free",
                 "battery_power_fraction": "free"}
#: the reference's grid axes (SI, the model's bounds of the free design variables)
HYBRID_AXES = {"fuel_mass": (0.1, 500.0), "gear_ratio_I": (0.2, 2.0), "gear_ratio_II": (0.2, 1.0),
               "battery_power_fraction": (0.0, 0.9)}


def coarse_to_fine(evaluate: Callable[[tuple[float, ...]], float], axes: Mapping[str, tuple[float, float]],
                   first: int, then: int, levels: int, accuracy: float) -> list[dict[str, object]]:
    """Maximise ``evaluate`` (NaN where infeasible) on a full-factorial grid of ``first`` points per axis, then
    repeatedly on ``then`` points per axis in a window of one spacing (half a spacing either side of the best
    point, clipped to the bounds, so the spacing at least halves each level). Points already evaluated are
    not evaluated again. Stops after ``levels`` or when the feasible values of a level's grid all lie within
    ``accuracy`` (relative) of its best: a user's convergence test (the window is flat to the accuracy; a
    level that does not improve the best only narrows the window). Returns one record per level (best point,
    its value, cumulative points and seconds)."""
    names, bounds = list(axes), [axes[k] for k in axes]
    grids = [np.linspace(lo, hi, first) for lo, hi in bounds]
    seen: dict[tuple[float, ...], float] = {}
    out: list[dict[str, object]] = []
    t0, c0, best_x, best_f = time.perf_counter(), time.process_time(), None, -math.inf
    for level in range(1, levels + 1):
        values = []
        # rounded: a zoom's linspace meets an earlier grid's point only to rounding
        for x in itertools.product(*[[round(float(v), 12) for v in g] for g in grids]):
            if x not in seen:
                seen[x] = f = evaluate(x)
                if math.isfinite(f) and f > best_f:
                    best_x, best_f = x, f
            values.append(seen[x])
        feasible = [f for f in values if math.isfinite(f)]
        out.append({"level": level, "points": len(seen), "seconds": time.perf_counter() - t0,
                    "cpu_seconds": time.process_time() - c0, "objective": best_f,
                    "best": dict(zip(names, best_x, strict=True)) if best_x else {},
                    "grid": [len(g) for g in grids]})
        if best_x is None or min(feasible, default=-math.inf) >= best_f - accuracy * abs(best_f):
            break
        spacing = [(g[-1] - g[0]) / max(len(g) - 1, 1) for g in grids]
        grids = [np.linspace(max(b - d / 2, lo), min(b + d / 2, hi), then) if d > 0 else np.array([b])
                 for b, d, (lo, hi) in zip(best_x, spacing, bounds, strict=True)]
    return out


def first_reaching(objectives: Sequence[float], target: float, accuracy: float) -> int | None:
    """1-based index of the first objective within ``accuracy`` (relative) of ``target``, or None."""
    return next((k + 1 for k, f in enumerate(objectives) if f >= target * (1 - accuracy)), None)


def hybrid_problem():
    """The series hybrid at 400 lb payload with its full design free (the NLP the grid is compared with)."""
    from hybridopt.inputs.problem import problem_from_dict

    return problem_from_dict({"architecture": "series_hybrid", "payload": "400 lb", "design": HYBRID_DESIGN,
                              "branches": {"n_rotors": 4, "stage_I": "geared", "stage_II": "geared"},
                              "variants": {"generator_speed_rule": "min_egg"}, "objective": "range"})


def hybrid_nlp(repeats: int = 3) -> tuple[float, float, object]:
    """Median wall and CPU seconds of the full-design NLP from nothing (solver built, start computed, solved),
    and its best solution."""
    from hybridopt.architectures import series_hybrid as sh

    problem = hybrid_problem()

    def run():
        api.clear_cache()
        sh.numeric._guess_of.cache_clear()
        return api.solve(problem, speed_sweep=False).best

    times, cpu, sol = [], [], None
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        sol = run()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(times), statistics.median(cpu), sol


def hybrid_reference_grid(first: int = 3, then: int = 3, levels: int = 12,
                          accuracy: float = HYBRID_ACCURACY) -> list[dict[str, object]]:
    """The reference procedure (Fig 43 closure with Fig 47 at every pass, speed scan + golden section, running
    line per node) on a coarse-to-fine grid over the four design variables (:func:`coarse_to_fine`)."""
    from hybridopt.reference import series_hybrid as ref

    payload = 400 * units.LB

    def evaluate(x: tuple[float, ...]) -> float:
        fuel, n1, n2, gamma = x
        r = ref.max_range(fuel, payload, n1, n2, gamma, speed_tol=HYBRID_SPEED_TOL)
        return r["range"] if r["feasible"] else math.nan

    return coarse_to_fine(evaluate, HYBRID_AXES, first, then, levels, accuracy)


def run_hybrid(record: Path = RECORD) -> dict[str, object]:
    """Measure the NLP and the reference grid in one process (NLP before and after) and record the figures:
    the reference's cost up to the first level within the accuracy of the NLP's optimum (the grid it needs;
    the headline, a lower bound of its cost) and up to its own convergence test."""
    nlp_before, cpu_before, sol = hybrid_nlp()
    target = sol.objective
    lv = hybrid_reference_grid()
    nlp_after, cpu_after, _ = hybrid_nlp()
    nlp_s, nlp_cpu = statistics.mean([nlp_before, nlp_after]), statistics.mean([cpu_before, cpu_after])
    k = first_reaching([r["objective"] for r in lv], target, HYBRID_ACCURACY)
    need, last = lv[(k or len(lv)) - 1], lv[-1]
    fig = {"date": datetime.date.today().isoformat(), "accuracy": HYBRID_ACCURACY, "speed_tol": HYBRID_SPEED_TOL,
           "nlp_s": nlp_s, "nlp_s_runs": [nlp_before, nlp_after], "nlp_range_mi": target / units.MILE,
           "nlp_design": {name: sol[name] for name in HYBRID_AXES}, "reached": k is not None,
           "reference_s": need["seconds"], "reference_points": need["points"], "reference_levels": need["level"],
           "reference_range_mi": need["objective"] / units.MILE, "reference_design": need["best"],
           "gap": 1 - need["objective"] / target, "speedup": need["seconds"] / nlp_s,
           "nlp_cpu_s": nlp_cpu, "reference_cpu_s": need["cpu_seconds"],
           "cpu_speedup": need["cpu_seconds"] / nlp_cpu, "converged_cpu_speedup": last["cpu_seconds"] / nlp_cpu,
           "converged_s": last["seconds"], "converged_points": last["points"], "converged_levels": last["level"],
           "converged_gap": 1 - last["objective"] / target, "converged_speedup": last["seconds"] / nlp_s,
           "levels": [{**r, "objective": r["objective"] / units.MILE} for r in lv]}
    record.write_text(json.dumps(fig, indent=1) + "\n")
    return fig


def battery_electric(accuracies: Sequence[float] = (1e-6, 1e-3), repeats: int = 3) -> list[dict[str, object]]:
    """The report's Fig 3 procedure as shipped (``refined_optimum``: 20 x 9 grid over battery mass 200-4000 lb
    and gear ratio 0.2-1, zoomed with 9 x 9 points one spacing either side of the best) against the NLP
    (build, start, solve) at each accuracy, with the golden-section speed width matched to it (``speed_tol``
    = sqrt(accuracy) / 10). Timed, interleaved with the NLP: the levels it needs to reach the NLP's optimum to
    the accuracy (the headline) and the levels of a user's convergence test (a level improving the best by at
    most the accuracy). The geared quad of problems/quickstart.yaml without its hover-endurance constraint
    (the reference procedure has none; it is inactive at the optimum); the optimum ratio is at its Table 2
    bound 0.2, a point of every grid (the battery mass is not: the zooms find it)."""
    from dataclasses import replace

    from hybridopt.architectures import battery_electric as be
    from hybridopt.inputs.loader import load_problem
    from hybridopt.reference import battery_electric as ref
    from hybridopt.solvers.orchestrator import parameter_values

    problem = replace(load_problem(ROOT / "problems" / "quickstart.yaml"), constraints=())
    branch = be.Branch(4, True)
    pv = parameter_values(problem.params, problem.payload)
    grid_b, grid_n = np.linspace(200, 4000, 20) * units.LB, np.linspace(0.2, 1.0, 9)

    def nlp():  # build included: the reference needs none, so the NLP pays its own (and its start, not cached)
        be._guess_of.cache_clear()
        solver = be.build(branch, be.Options("range"), problem.params, guess=problem.initial(branch))
        s = be.start_point(branch, problem.initial(branch), problem.payload, problem.params)
        return solver.solve(pv, x0={k: v for k, v in s.items() if k in solver.nlp.variables})

    target = nlp().objective
    out = []
    for acc in accuracies:
        tol = math.sqrt(acc) / 10
        hist: list[dict[str, float]] = []
        ref.refined_optimum(problem.payload, branch, grid_b, grid_n, "range", problem.params, levels=8,
                            speed_tol=tol, history=hist)
        f = [b["range"] for b in hist]
        need = first_reaching(f, target, acc) or len(f)
        conv = next((k + 1 for k in range(1, len(f)) if f[k] - f[k - 1] <= acc * f[k]), len(f))
        row: dict[str, object] = {"accuracy": acc, "speed_tol": tol}
        for label, levels in (("", need), ("converged_", conv)):
            ref_t, nlp_t = [], []
            for _ in range(repeats):  # interleaved: both see the same machine load
                t0 = time.perf_counter()
                best = ref.refined_optimum(problem.payload, branch, grid_b, grid_n, "range", problem.params,
                                           levels=levels, speed_tol=tol)
                ref_t.append(time.perf_counter() - t0)
                t0 = time.perf_counter()
                sol = nlp()
                nlp_t.append(time.perf_counter() - t0)
            row.update({f"{label}levels": levels, f"{label}points": 180 + (levels - 1) * 81,
                        f"{label}reference_s": statistics.median(ref_t), f"{label}nlp_s": statistics.median(nlp_t),
                        f"{label}reference_range_mi": best["range"] / units.MILE,
                        f"{label}gap": 1 - best["range"] / sol.objective,
                        f"{label}speedup": statistics.median(r / n for r, n in zip(ref_t, nlp_t, strict=True))})
        row["nlp_range_mi"] = sol.objective / units.MILE
        out.append(row)
    return out


def recorded() -> dict[str, object] | None:
    """The hybrid grid's figures of the last ``--reference-grid`` run, or None if it was never run."""
    return json.loads(RECORD.read_text()) if RECORD.exists() else None
