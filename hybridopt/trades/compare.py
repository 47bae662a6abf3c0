"""One-run comparison of architectures for one mission: each architecture's problem solved by
:func:`hybridopt.trades.uncertainty.solve` (so its numbers are those of its own single-architecture file), the
winner by the shared objective and its margin over the runner-up; with ``uncertainty:``, whether the winner is
clear (:meth:`ComparisonResult.spread`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from statistics import NormalDist
from typing import Any

import numpy as np

from hybridopt.output.result import ProblemResult
from hybridopt.trades.archmap import winner
from hybridopt.trades.uncertainty import solve_all

#: the winner is clear when its objective is better by at least this many standard deviations of the difference
#: (first order: the runner-up is better with a probability below 2.3 %)
CLEAR_Z = 2.0


@dataclass
class ComparisonResult:
    """Each architecture's :class:`~hybridopt.output.result.ProblemResult`, the winner and its margin [%]."""

    comparison: Any
    results: dict[str, ProblemResult]

    def objectives(self) -> dict[str, float]:
        return {a: (r.best.objective if r.best is not None else math.nan) for a, r in self.results.items()}

    @property
    def winner(self) -> tuple[str, float]:
        """(architecture, margin in % of the runner-up's objective); ('none', nan) if none is feasible."""
        return winner(self.objectives(), self.comparison.sense)

    def spread(self) -> dict[str, Any] | None:
        """Whether the winner is clear under the problems' ``uncertainty`` (None without one, or with fewer
        than two feasible architectures): the objective difference to the runner-up [SI] against its
        first-order sigma. The architectures share the parameters, so their errors correlate: the
        difference's sigma is sqrt(dg Sigma dg^T), dg the difference of the two optima's exact objective
        sensitivities (envelope theorem), not the root sum of squares of the two sigmas (``independent``, given
        beside it). ``probability``: first-order probability that the winner is better, Phi(difference / sigma)."""
        win, _ = self.winner
        objs = {a: v for a, v in self.objectives().items() if math.isfinite(v)}
        u = self.results[win].problem.uncertainty if win in self.results else None
        if u is None or len(objs) < 2:
            return None
        second = sorted(objs, key=lambda a: objs[a], reverse=self.comparison.sense == "max")[1]
        b, r = self.results[win].best, self.results[second].best
        dg = np.array([b.sensitivities[n] - r.sensitivities[n] for n in u.names])
        sigma = float(math.sqrt(max(float(dg @ u.covariance @ dg), 0.0)))
        diff = abs(b.objective - r.objective)
        z = diff / sigma if sigma > 0 else math.inf
        sig = [s.sigma.get(s.objective_name, math.nan) if s.sigma else math.nan for s in (b, r)]
        return {"winner": win, "runner_up": second, "difference": diff, "sigma": sigma, "z": z,
                "probability": NormalDist().cdf(z) if math.isfinite(z) else 1.0, "clear": z >= CLEAR_Z,
                "independent": float(math.hypot(*sig))}

    @property
    def status(self) -> str:
        return "optimal" if any(r.best is not None for r in self.results.values()) else "infeasible"


def solve_comparison(cmp: Any, *, speed_sweep: bool = True, processes: int = 1) -> ComparisonResult:
    """Solve every architecture of ``cmp`` for the shared mission, objective and constraints, their steps as one
    job list per round over all architectures (:func:`hybridopt.trades.uncertainty.solve_all`): each
    architecture's answer is the solve of its problem alone; ``processes`` 2: each round's jobs shared with one
    forked child (the same solutions; ``hybridopt solve`` does on a free CPU)."""
    names = list(cmp.problems)
    results = solve_all([cmp.problems[a] for a in names], speed_sweep=speed_sweep, processes=processes)
    return ComparisonResult(cmp, dict(zip(names, results, strict=True)))
