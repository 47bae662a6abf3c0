"""Uncertainty on every answer (issue 25): first-order standard deviations of the outputs from the exact
sensitivities, their Monte Carlo check, and first-order chance constraints.

A problem's ``uncertainty`` gives the parameters' covariance Sigma (:class:`hybridopt.inputs.vehicles.
Uncertainty`). With J = dy/dp the exact sensitivities of the optimum (:mod:`hybridopt.optimizer.parametric`; the design
re-optimised for each parameter value, as the Monte Carlo's samples are), the first-order covariance of the
outputs is J Sigma J^T (the delta method, e.g. JCGM 100:2008 "GUM", Eq 13); each output's sigma is the root of
its diagonal entry. The Monte Carlo draws the parameters from N(p, Sigma) (clipped to their physical ranges)
and solves every sample on the study runner (:func:`hybridopt.trades.studies.run_points`).

A chance constraint ``P(q >= b) >= P`` or ``P(q <= b) >= P`` (q any output the problem's constraints may name,
the mission's included) is on the frozen design (its sizing decisions fixed, the rest of the vehicle sized by
the model at the true parameters, flown for the most q for ``>=`` - as far as it goes for range - and the least
for ``<=``), posed first order in ln q (q > 0); for ``range >=``:
``ln range - z sigma / range >= ln b`` (mean - z sigma of ln range, whose first-order sigma is sigma / range),
z the standard normal quantile of P and sigma the frozen design's first-order sigma (exact: the envelope theorem
of its range). The log form because range is a positive product of the parameters' effects: the quickstart-like
example's 5000 samples meet 30 km in 94.4 % of cases with it, 96.1 % with ``range - z sigma >= b``. sigma
depends on the design, so the bound is iterated to a fixed point: solve with ``range >= b exp(z sigma /
range)``, recompute sigma at the new design, re-solve (a few solves). ``<=`` mirrors it: ``ln q + z sigma /
q <= ln b``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from statistics import NormalDist
from typing import Any

import numpy as np

from hybridopt.optimizer import parametric
from hybridopt.output.answers import quantity_text
from hybridopt.solvers import orchestrator as api
from hybridopt.trades.calibration import inside_ranges
from hybridopt.util.quantities import kind_of

#: relative change of the chance margin that ends the fixed-point iteration; its iteration cap
CHANCE_TOL, CHANCE_ITERATIONS = 1e-4, 12


def output_sigmas(problem: Any, sol: Any, options: Any = None) -> dict[str, float]:
    """First-order standard deviation [SI] of every output of a solution of ``problem`` (NaN: no design)."""
    u = problem.uncertainty
    br = api.branch_of(problem, sol)
    solver = api.problem_solver(problem, br, options)
    return parametric.output_sigmas(solver, sol, list(u.names), u.covariance, api._bounds(problem, br, solver))


def attach(problem: Any, result: Any) -> None:
    """Set ``sigma`` (output name -> SI standard deviation) on every successful branch solution."""
    if problem.uncertainty is None:
        return
    for sol in result.solutions:
        if sol.success:
            sol.sigma = output_sigmas(problem, sol)


def samples(problem: Any, n: int, seed: int = 0) -> list[dict[str, float]]:
    """``n`` parameter points drawn from N(p, Sigma) of the problem's uncertainty, clipped to their ranges."""
    u = problem.uncertainty
    mean = np.array([getattr(problem.params, k) for k in u.names])
    draws = np.random.default_rng(seed).multivariate_normal(mean, u.covariance, size=n, method="eigh")
    draws = np.array([inside_ranges(u.names, row) for row in draws])
    return [dict(zip(u.names, map(float, row), strict=True)) for row in draws]


def monte_carlo(problem: Any, result: Any, n: int, *, seed: int = 0, outputs: Sequence[str] = (),
                workers: int | None = 1) -> dict[str, Any]:
    """The best branch solved at ``n`` sampled parameter sets: each output's sample mean and standard deviation
    next to the first-order sigma, and the rows (SI)."""
    from hybridopt.trades import studies

    best = result.best
    if problem.chance:  # the chance design's own problem: its range bound at the fixed point's margin
        q, op, bound, _ = problem.chance[0]
        margin = best.extra["chance"]["margin"]
        problem = dataclasses.replace(with_bound(problem, q, op, bound + margin), chance=())
    bi = [b.name for b in problem.branches()].index(best.branch)
    names = [k for k in dict.fromkeys([*outputs, problem.objective]) if k in best.values]  # those it has
    rows, interrupted = studies.run_points(problem, [(bi, samples(problem, n, seed))], workers=workers,
                                           record=names, single=False)
    ok = [r for r in rows if r["status"] in ("optimal", "acceptable")]
    sig = getattr(best, "sigma", None) or output_sigmas(problem, best)
    stats = {}
    for k in names:
        v = np.array([r[k] for r in ok if k in r and math.isfinite(r[k])])
        stats[k] = {"nominal": float(best[k]), "first_order_sigma": sig.get(k, math.nan),
                    "mean": float(v.mean()) if v.size else math.nan,
                    "sigma": float(v.std(ddof=1)) if v.size > 1 else math.nan}
    return {"samples": n, "solved": len(ok), "interrupted": interrupted, "outputs": stats, "rows": rows}


def with_bound(problem: Any, quantity: str, op: str, bound: float) -> Any:
    """``problem`` with the plain constraint ``quantity op bound`` (SI) of a chance constraint's first-order
    bound added, and its text (what a binding or violated constraint is called in words)."""
    text = f"{quantity} {op} {quantity_text(bound, kind_of(quantity), problem.units)} (the chance constraint's bound)"
    return dataclasses.replace(problem, constraints=(*problem.constraints, (quantity, op, bound)),
                               constraint_text=(*problem.constraint_text, text))


def z_value(probability: float) -> float:
    """Standard normal quantile of ``probability`` (1.645 at 0.95)."""
    return NormalDist().inv_cdf(probability)


def frozen_sense(op: str) -> str:
    """The sense in which the frozen design is flown for a chance constraint's operator: the most of the
    quantity for ``>=`` (as far as it goes), the least for ``<=``."""
    return "max" if op == ">=" else "min"


def frozen_problem(problem: Any, design: Any, quantity: str = "range", sense: str = "max") -> Any:
    """The frozen design as a problem: its sizing decisions (the architecture's ``SIZING_VARIABLES``: battery
    mass and gear ratio, fuel load, ...) fixed at ``design``'s values on its branch, the rest of the vehicle
    sized by the model at the (sampled) parameters, flown for the most (``sense`` max) or the least ``quantity``
    (the operating variables free: cruise speed, a mission's free distance), its mission as the problem's."""
    br = api.branch_of(problem, design)
    fixed = {k: {"fixed": float(design[k])} for k in problem.arch.SIZING_VARIABLES
             if k in design.values and k not in br.inactive}
    spec = {k: (getattr(br, k),) for k in problem.branch_spec if hasattr(br, k)}
    return dataclasses.replace(problem, design={**problem.design, **fixed}, objective=quantity, sense=sense,
                               constraints=(), constraint_text=(), chance=(), branch_spec=spec or problem.branch_spec,
                               sweep={}, pareto={}, off_design=())


def frozen_sigma(problem: Any, design: Any, quantity: str = "range", sense: str = "max") -> tuple[Any, float]:
    """The frozen design's most (least) ``quantity`` (:func:`frozen_problem`) and its first-order sigma
    (envelope theorem: the objective's sensitivities are exact)."""
    fp = frozen_problem(problem, design, quantity, sense)
    off = api.solve_branch(fp, api.branch_of(problem, design))
    if not off.success:
        return off, math.nan
    u = problem.uncertainty
    g = np.array([off.sensitivities[k] for k in u.names])
    return off, float(math.sqrt(max(float(g @ u.covariance @ g), 0.0)))


def chance_shift(op: str, bound: float, z: float, sigma: float, value: float) -> float:
    """The chance margin [SI, signed]: the tightened bound minus ``bound`` of ``P(q op bound) >= P``, first
    order in ln q (module doc): ``ln q - z sigma / q >= ln bound`` for ``>=`` (the bound raised to
    ``bound exp(z sigma / q)``), ``ln q + z sigma / q <= ln bound`` for ``<=`` (lowered to ``bound exp(-z sigma /
    q)``); ``sigma`` [SI] and ``value`` (q > 0) the frozen design's. NaN when q is not positive."""
    if not value > 0:
        return math.nan
    return bound * math.expm1((z if op == ">=" else -z) * sigma / value)


def solve_chance(problem: Any, quantity: str, op: str, bound: float, probability: float) -> dict[str, Any]:
    """The problem with ``P(quantity op bound) >= probability`` posed first-order (module doc): ``quantity`` of
    the frozen design (:func:`frozen_problem`) beyond ``bound`` by the margin of :func:`chance_shift`, iterated
    to a fixed point (each iterate a solve with the constraint ``quantity op bound + margin`` of the last
    design's sigma). Returns the design, the margin, the frozen design's case solution and the history."""
    z = z_value(probability)
    margin, history, off, sol = 0.0, [], None, None
    for _ in range(CHANCE_ITERATIONS):
        pr = with_bound(problem, quantity, op, bound + margin)
        res = api.solve(pr, speed_sweep=False, explain=False)
        if res.best is None:
            return {"solution": None, "margin": margin, "history": history, "z": z}
        sol = res.best
        off, sigma = frozen_sigma(problem, sol, quantity, frozen_sense(op))
        new = chance_shift(op, bound, z, sigma, float(off[quantity])) if off.success else math.nan
        if not math.isfinite(new):
            break
        history.append({"margin": new, "sigma": sigma, "value": float(off[quantity])})
        done = abs(new - margin) <= CHANCE_TOL * max(abs(bound), 1e-9)
        margin = new
        if done:
            break
    return {"solution": sol, "margin": margin, "history": history, "z": z, "frozen": off, "problem": pr}


def chance_monte_carlo(problem: Any, design: Any, n: int, seed: int = 0, workers: int | None = 1
                       ) -> dict[str, Any]:
    """The frozen design (:func:`frozen_problem`) at ``n`` sampled parameter sets on the study runner: the share
    of samples whose ``quantity`` meets the chance constraint's bound."""
    from hybridopt.trades import studies

    q, op, bound, _ = problem.chance[0]
    fp = frozen_problem(problem, design, q, frozen_sense(op))
    rows, _ = studies.run_points(fp, [(0, samples(problem, n, seed))], workers=workers, record=[q], single=False)
    v = np.array([r[q] for r in rows if r["status"] in ("optimal", "acceptable") and math.isfinite(r[q])])
    met = v >= bound if op == ">=" else v <= bound
    return {"samples": n, "solved": int(v.size), "probability": float(met.mean()) if v.size else math.nan,
            "mean": float(v.mean()) if v.size else math.nan, "sigma": float(v.std(ddof=1)) if v.size > 1 else math.nan}


def solve_with_chance(problem: Any) -> Any:
    """:func:`hybridopt.solve` of a problem with a chance constraint: the first-order chance design of its
    best branch (:func:`solve_chance`), the margin and the frozen design's case in ``extra["chance"]``."""
    q, op, bound, prob = problem.chance[0]
    plain = dataclasses.replace(problem, chance=())
    got = solve_chance(plain, q, op, bound, prob)
    sol = got["solution"]
    if sol is None:
        return api.solve(plain, speed_sweep=False)
    sol.extra["chance"] = {"constraint": f"P({q} {op} {bound:g} SI) >= {prob:g}", "z": got.get("z"),
                           "margin": got["margin"], "iterations": len(got["history"]),
                           "frozen_design_value": got["history"][-1]["value"] if got["history"] else None,
                           "frozen_design_sigma": got["history"][-1]["sigma"] if got["history"] else None}
    res = api.ProblemResult(problem, [sol], sol if sol.success else None)
    if problem.uncertainty is not None and sol.success:
        sol.sigma = output_sigmas(got["problem"], sol)
    return res


def solve(problem: Any, **kw: Any) -> Any:
    """:func:`hybridopt.solvers.orchestrator.solve` with the problem's uncertainty (what ``hybridopt solve`` and
    :func:`hybridopt.solve` call): a chance constraint posed first order on the best branch
    (:func:`solve_with_chance`), and a first-order sigma on every output of every branch (:func:`attach`).
    ``kw``: passed to the orchestrator's solve. The solve layer knows nothing of uncertainty (it sits below)."""
    return solve_all([problem], **kw)[0]


def solve_all(problems: Sequence[Any], **kw: Any) -> list[Any]:
    """:func:`solve` of each problem (a comparison's architectures): those without a chance constraint solved
    together, their steps pooled (:func:`hybridopt.solvers.orchestrator.solve_all`: each result its own
    solve's), each with its uncertainty attached; a chance constraint's design solved alone."""
    plain = [p for p in problems if not p.chance]
    solved = dict(zip(map(id, plain), api.solve_all(plain, **kw), strict=True)) if plain else {}
    out = []
    for problem in problems:
        if problem.chance:
            out.append(solve_with_chance(problem))
            continue
        res = solved[id(problem)]
        if problem.uncertainty is not None:
            attach(problem, res)
        out.append(res)
    return out
