"""One solve path: a built solver, parameter values, bounds and starts in, one honest :class:`Solution` out.

Every caller (a problem's branches, sweeps, Pareto fronts, off-design missions, speed sweeps) goes through
:func:`solve_robust`. A start is either a mapping of SI values of (some of) the NLP unknowns (a cold start) or
a previous :class:`Solution` (a primal-dual warm start; retried cold from its primal point where that fails).
The strategy, cheapest first:

1. every given start (one by default; ``multistart`` adds more): the best success is kept;
2. only where none succeeds (infeasible, failed, IPOPT's iteration limit): the ``fallbacks`` in order until one
   succeeds: a restart from the last iterate, other starts, a continuation from a neighbour; a fallback is a
   start or a callable returning a :class:`Solution`;
3. a solve that IPOPT ends without success at a point that meets every constraint (``Restoration_Failed``,
   ``Search_Direction_Becomes_Too_Small``...) is polished by a warm re-solve from that point.

The returned solution records ``extra["starts"]`` (solves used) and, for every non-success, a named reason
in ``extra["reason"]`` (the violated constraints, or IPOPT's own reason when nothing is violated).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Union

import numpy as np

from hybridopt.optimizer.nlp import Solution, Solver, best_of

Start = Union[Mapping[str, float], Solution]  # noqa: UP007 (a runtime alias)
Fallback = Union[Start, Callable[[], Solution | None]]  # noqa: UP007

#: IPOPT return statuses in words, for a failure that violates nothing
IPOPT_REASONS = {
    "Maximum_Iterations_Exceeded": "IPOPT stopped at its iteration limit",
    "Restoration_Failed": "IPOPT's feasibility restoration failed",
    "Infeasible_Problem_Detected": "IPOPT converged to a point of local infeasibility",
    "Search_Direction_Becomes_Too_Small": "IPOPT's search direction became too small",
    "Error_In_Step_Computation": "IPOPT could not compute a step",
    "Invalid_Number_Detected": "the model evaluated to NaN or infinity at IPOPT's iterate",
    "Maximum_CpuTime_Exceeded": "IPOPT's time limit was reached",
    "Diverging_Iterates": "IPOPT's iterates diverged",
    "User_Requested_Stop": "the solve was interrupted",
}


#: IPOPT's iteration limit per role of the strategy whose solves usually fail (None: the solver's own, 500):
#: ``fallback`` (a branch's redrawn starts and payload walk) and ``retry`` (a failed branch from the solved
#: branches' values). Up to its cap a solve's iterates are the uncapped one's
#: (:meth:`hybridopt.optimizer.ipopt.Instance.instance`): a cap loses only a success that takes more iterations.
#: On 1229 campaign problems (seed 29, issue 29's defaults before this cap, ``results/strategy_evidence.md``)
#: 1 fallback solve was a branch's answer (the retry from the solved branches gives it too) and 15 of the
#: fallbacks' 780 successes took more than 300 iterations; none of 537 retries succeeded.
ROLE_MAX_ITER: dict[str, int | None] = {"fallback": 300, "retry": 200}


def reason(sol: Solution) -> str:
    """Why a solve did not succeed, in words: the violated constraints (largest first) or, where nothing is
    violated, IPOPT's status (a failure at a point meeting every constraint). Empty for a success."""
    if sol.success:
        return ""
    if sol.violated:
        names = ", ".join(f"{n} ({v:.3g})" for n, v in sol.violated[:3])
        more = f" and {len(sol.violated) - 3} more" if len(sol.violated) > 3 else ""
        return f"violated: {names}{more}"
    ipopt = str(sol.extra.get("ipopt_status", "unknown"))
    words = IPOPT_REASONS.get(ipopt, f"IPOPT ended with {ipopt}")
    if "iteration_cap" in sol.extra:
        words = f"IPOPT stopped at this role's cap of {sol.extra['iteration_cap']} iterations"
    return f"{words} at a point that meets every constraint (no optimality certificate)"


def _x0(solver: Solver, start: Mapping[str, float]) -> dict[str, float]:
    """The part of a start the solver has, finite values only (a poor start is never a missing one)."""
    return {k: float(v) for k, v in start.items()
            if k in solver.nlp.variables and v is not None and math.isfinite(float(v))}


def attempt(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
            start: Start, *, dual: bool = True, diagnose: bool = True, max_iter: int | None = None) -> Solution:
    """One solve from ``start`` (cold from a mapping; primal-dual warm from a Solution, then cold from its
    primal point where the warm solve fails; ``dual=False``: from its primal point only), polished where IPOPT
    stops at a feasible point. ``diagnose``: see :meth:`hybridopt.optimizer.nlp.Solver.solve`; ``max_iter``:
    IPOPT's iteration limit of each of its solves (a role's, :data:`ROLE_MAX_ITER`; default the solver's)."""
    d = {"diagnose": diagnose, "max_iter": max_iter}
    if isinstance(start, Solution) and not dual:
        sol = solver.solve(params, bounds=bounds, x0=start, **d)
        sol.extra["solves"] = 1
    elif isinstance(start, Solution):
        sol = solver.solve(params, bounds=bounds, x0=start, warm=start if start.lam_g.size else None, **d)
        sol.extra["solves"] = 1
        if not sol.success:
            cold = solver.solve(params, bounds=bounds, x0=start, **d)
            cold.extra["solves"] = 2
            sol = cold if cold.success or not sol.violated else sol
    else:
        sol = solver.solve(params, bounds=bounds, x0=_x0(solver, start), **d)
        sol.extra["solves"] = 1
    if not sol.success and not sol.violated and sol.x_scaled.size:
        sol = _polish(solver, params, bounds, sol, diagnose, max_iter)
    if max_iter is not None and sol.extra.get("ipopt_status") == "Maximum_Iterations_Exceeded":
        sol.extra["iteration_cap"] = max_iter  # stopped at its role's cap, not at the solver's own limit
    return sol


def _polish(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
            sol: Solution, diagnose: bool = True, max_iter: int | None = None) -> Solution:
    """A warm re-solve from a feasible point IPOPT gave up at (within ``max_iter``); the original where it does
    not succeed."""
    again = solver.solve(params, bounds=bounds, x0=sol, warm=sol, diagnose=diagnose, max_iter=max_iter)
    if again.success:
        status = sol.extra.get("ipopt_status")
        again.extra["polished"] = f"re-solved from the feasible point IPOPT stopped at ({status})"
        again.extra["solves"] = sol.extra.get("solves", 1) + 1
        return again
    sol.extra["solves"] = sol.extra.get("solves", 1) + 1
    return sol


def _least_bad(sols: Sequence[Solution]) -> Solution:
    """The most informative failure: an infeasible one with the smallest largest violation, else the first."""
    infeasible = [s for s in sols if s.violated]
    if infeasible:
        return min(infeasible, key=lambda s: max(v for _, v in s.violated) if s.violated else math.inf)
    return sols[0]


def solve_robust(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
                 starts: Sequence[Start], fallbacks: Iterable[Fallback] = (),
                 deferred: Sequence[Start | Callable[[], Start]] = (), *, diagnose: bool = True,
                 max_iter: int | None = None) -> Solution:
    """Solve from every start, then (only if none succeeded) from the ``deferred`` starts in order until one
    succeeds (a callable: the start it returns, computed only then), then (only if none succeeded still) from
    the fallbacks until one succeeds. ``diagnose`` False: failures as IPOPT left them, neither explained nor
    resumed from an iteration limit (a caller with a path of its own after them, a study point). ``max_iter``:
    IPOPT's iteration limit of the starts' and the mapping fallbacks' solves (a role's cap,
    :data:`ROLE_MAX_ITER`); a start stopped at a cap is not resumed (the restart from an iteration limit is
    the solver's own limit's only).

    Returns the best success (by its objective and sense) or the most informative failure, with
    ``extra["starts"]`` (starts tried), ``extra["solves"]`` (IPOPT runs) and ``extra["reason"]`` (non-success).
    """
    # a start's failure is explained (the series hybrid's numeric check of the design, ~0.3 s) only if no start
    # succeeds: a failed start beside a successful one is not the answer
    sols = [attempt(solver, params, bounds, s, diagnose=False, max_iter=max_iter) for s in starts]
    for s in deferred:  # a start that costs a solve only where those before it failed
        if best_of(sols) is not None:
            break
        sols.append(attempt(solver, params, bounds, s() if callable(s) else s, diagnose=False, max_iter=max_iter))
    best = best_of(sols)
    tried = len(sols)
    if best is None:
        sols = [solver.explain(s, bounds) for s in sols] if diagnose else sols
        last = sols[-1] if sols and diagnose else None
        if last is not None and last.extra.get("ipopt_status") == "Maximum_Iterations_Exceeded" \
                and max_iter is None:
            fallbacks = [last, *fallbacks]  # an iteration limit is often a slow, not a failed, solve: go on
        for fb in fallbacks:
            sol = fb() if callable(fb) else attempt(solver, params, bounds, fb, max_iter=max_iter)
            if sol is None:
                continue
            sols.append(sol)
            tried += 1
            if sol.success:
                best = sol
                break
    out = best if best is not None else _least_bad(sols)
    out.extra["starts"] = tried
    out.extra["solves"] = int(sum(s.extra.get("solves", 1) for s in sols))
    if not out.success:
        out.extra["reason"] = reason(out)
    return out


def perturbed_starts(base: Mapping[str, float], ranges: Mapping[str, tuple[float, float]], n: int,
                     seed: int = 0) -> list[dict[str, float]]:
    """``n`` starts that redraw every free design variable of ``base`` within its ``ranges`` (SI): log-uniform
    on a positive range, uniform on one that starts at 0 (a fraction, a duration). Deterministic in ``seed``."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        s = dict(base)
        for name, (lo, hi) in ranges.items():
            if not (math.isfinite(lo) and math.isfinite(hi)):
                continue
            s[name] = float(math.exp(rng.uniform(math.log(lo), math.log(hi))) if lo > 0 else rng.uniform(lo, hi))
        out.append(s)
    return out


def continuation(solver: Solver, at: Callable[[float], Mapping[str, float]],
                 bounds: Mapping[str, tuple[float, float]], start: Start, *, steps: int = 4,
                 min_step: float = 1.0 / 32, max_iter: int | None = None) -> Solution | None:
    """Walk a homotopy parameter s from 0 (where ``start`` solves well) to 1 (the problem): ``at(s)`` gives the
    parameter values; each step warm-started from the last, halved where it fails (down to ``min_step``), each
    solve within ``max_iter``. Returns the solution at s = 1 (``extra["start"]`` records the walk) or None
    where the walk fails."""
    sol = attempt(solver, at(0.0), bounds, start, max_iter=max_iter)
    s, h, n = 0.0, 1.0 / steps, 1
    while sol.success and s < 1.0:
        t = min(1.0, s + h)
        trial = attempt(solver, at(t), bounds, sol, max_iter=max_iter)
        n += 1
        if trial.success:
            sol, s = trial, t
            h = min(2 * h, 1.0 / steps)
        elif h > min_step:
            h /= 2
        else:
            return None
    if not sol.success:
        return None
    sol.extra["start"] = f"continuation ({n} solves)"
    sol.extra["solves"] = n
    return sol
