"""The results of a solve and of a map, and what they say of themselves: a problem's status, the branch of each
solution, a mission's vertical takeoff or landing limit, where each architecture wins on a map. Output and studies
read these; nothing here solves.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from hybridopt.inputs.map_axes import Axis
from hybridopt.inputs.problem import Problem
from hybridopt.optimizer.solution import Solution
from hybridopt.util.quantities import si_value

#: the statuses of a solve that counts as solved
OK = ("optimal", "acceptable")


def branch_of(problem: Problem, sol: Solution) -> Any:
    """The Branch a solution of ``problem`` belongs to (its value; by name for a solution read back)."""
    if sol.branch_value is not None:
        return sol.branch_value
    return next(b for b in problem.branches() if b.name == sol.branch)


def vertical_limit(sol: Solution, problem: Problem | None = None) -> str:
    """'vertical takeoff' / 'vertical landing' (with the violated limits in words, in ``problem``'s display
    units) when a mission's hover check at takeoff or landing is among the violated constraints of ``sol``;
    else ''."""
    from hybridopt.output.answers import phrases

    for where in ("takeoff", "landing"):
        names = [n for n, _ in sol.violated if n.startswith(f"mission.{where}.")]
        if names:
            words = phrases(names, sol, problem=problem, system=getattr(problem, "units", "us"), count=3)
            return f"vertical {where} infeasible ({'; '.join(words)})"
    return ""


@dataclass
class ProblemResult:
    """All branch solutions of a problem and the best one."""

    problem: Problem
    solutions: list[Solution]
    best: Solution | None
    speed_sweep: dict[str, list[float]] = field(default_factory=dict)
    off_design: list[tuple[str, Solution]] = field(default_factory=list)
    off_design_sweeps: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    #: why no branch is feasible, in words (hybridopt.solvers.infeasibility.explain); empty for a feasible problem
    infeasibility: dict[str, Any] = field(default_factory=dict)
    hover_ceiling: dict[str, Any] = field(default_factory=dict)

    @property
    def status(self) -> str:
        """The best solution's IPOPT status; else 'infeasible' if a branch is proven so, else 'failed'."""
        if self.best is not None:
            return self.best.status
        return "infeasible" if any(s.status == "infeasible" for s in self.solutions) else "failed"

    def branch_of(self, sol: Solution | None = None) -> Any:
        """The Branch of ``sol`` (default: the best solution), e.g. its ``n_rotors``."""
        return branch_of(self.problem, sol if sol is not None else self.best)


@dataclass
class MapResult:
    """The solved map: one row per cell (x, y SI values, winner, margin, per architecture objective/status)."""

    comparison: Any
    x: Axis
    y: Axis
    rows: list[dict[str, Any]]
    wall_time: float = 0.0
    interrupted: bool = False
    points: int = 0
    per_arch: dict[str, list[dict[str, Any]]] = field(default_factory=dict)

    def verdict(self) -> list[tuple[str, int, tuple[float, float], tuple[float, float]]]:
        """Per winner: (architecture, cells won, (x min, x max), (y min, y max)) in SI over the cells it wins."""
        return verdict(self)


def verdict(result: MapResult) -> list[tuple[str, int, tuple[float, float], tuple[float, float]]]:
    """Per winner: (architecture, cells won, (x min, x max), (y min, y max)) in SI over the cells it wins."""
    out = []
    for arch in [*result.comparison.architectures, "none"]:
        won = [r for r in result.rows if r["winner"] == arch]
        if won:
            out.append((arch, len(won), (min(r["x"] for r in won), max(r["x"] for r in won)),
                        (min(r["y"] for r in won), max(r["y"] for r in won))))
    return out


def mass_rows(values: dict[str, float], mass_items: list[tuple[str, str, bool]], n_rotors: int
              ) -> list[dict[str, Any]]:
    """The mass breakdown (SI): item, output name, count (rotors for a per-rotor item, else 1), mass of one
    and the total; the one source of "total of N" vs "each" for the summary, the plot and the result file."""
    out = []
    for item, name, per_rotor in mass_items:
        if name in values:
            n = n_rotors if per_rotor else 1
            out.append({"item": item, "name": name, "count": n, "each": values[name], "total": n * values[name]})
    return out


def read_result(folder: str | Path) -> dict[str, Any]:
    """``result.yaml`` of ``folder`` as written (display units); see :func:`si_of` for its values in SI."""
    return yaml.safe_load((Path(folder) / "result.yaml").read_text())


def si_of(entries: dict[str, Any]) -> dict[str, float]:
    """SI values by name of a ``{name: {value, unit}}`` section (or of bare SI numbers: the older files)."""
    return {k: si_value(v) for k, v in entries.items()}
