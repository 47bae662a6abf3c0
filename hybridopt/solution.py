"""The result of one NLP solve: values (SI), status, residuals, multipliers and sensitivities.

A :class:`Solution` is what :class:`hybridopt.nlp.Solver` returns and what every caller (the solve path,
studies, reports) reads; it carries no solver and no CasADi object, so it pickles to worker processes.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hybridopt.quantities import si_unit, to_display


class Named(Mapping[str, float]):
    """A read-only name -> float view of a vector: a solve returns its outputs, parameters, residuals and
    sensitivities this way, so the hundreds of names cost no Python work unless a caller reads them.

    ``index`` (name -> position) is shared by every solution of one solver; ``vector`` belongs to this one,
    or is computed by ``compute()`` on the first read (what a caller never reads is never evaluated).
    """

    __slots__ = ("_compute", "_index", "_vector")

    def __init__(self, index: Mapping[str, int], vector: np.ndarray | None = None,
                 compute: Callable[[], np.ndarray] | None = None) -> None:
        self._index = index
        self._vector = vector
        self._compute = compute

    @property
    def vector(self) -> np.ndarray:
        if self._vector is None:
            assert self._compute is not None
            self._vector, self._compute = self._compute(), None
        return self._vector

    def __getitem__(self, name: str) -> float:
        return float(self.vector[self._index[name]])

    def __contains__(self, name: object) -> bool:
        return name in self._index

    def __iter__(self) -> Iterator[str]:
        return iter(self._index)

    def __len__(self) -> int:
        return len(self._index)

    def items(self) -> Any:  # one conversion of the vector, not one per name
        return zip(self._index, self.vector[list(self._index.values())].tolist(), strict=True)

    def __repr__(self) -> str:
        return repr(dict(self.items()))

    def __reduce__(self) -> tuple[Any, ...]:  # pickles (to a study's worker and back) as a plain dict
        return dict, (dict(self.items()),)


@dataclass
class Solution:
    """Result of one solve: values in SI, status, residuals, multipliers and sensitivities."""

    status: str
    success: bool
    objective: float
    objective_name: str
    objective_kind: str
    sense: str
    iterations: int
    wall_time: float
    values: Mapping[str, float]
    kinds: Mapping[str, str]
    parameters: Mapping[str, float]
    residuals: Mapping[str, float]
    violated: list[tuple[str, float]]
    active: list[tuple[str, float]]
    sensitivities: Mapping[str, float]
    x_scaled: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    lam_g: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    lam_x: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    branch: str = ""  # the branch's display name (results, CSV)
    branch_value: Any = field(default=None, repr=False, compare=False)  # the Branch itself (look-ups)
    extra: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, name: str) -> float:
        return self.values[name]

    def display(self, name: str, system: str = "us") -> tuple[float, str]:
        """Value of ``name`` in the display unit of ``system``."""
        return to_display(self.values[name], self.kinds.get(name, "dimensionless"), system)

    def to_dict(self) -> dict[str, Any]:
        """A plain, YAML/JSON-serialisable dict (SI values with units); an infeasible or failed solve has no
        objective value (its last iterate's values are kept for the diagnosis)."""
        def q(name: str, v: float) -> dict[str, Any]:
            return {"value": _finite(v), "unit": si_unit(self.kinds.get(name, "dimensionless"))}

        return {
            "branch": self.branch, "status": self.status, "success": self.success,
            "objective": {"name": self.objective_name, "sense": self.sense,
                          "value": _finite(self.objective) if self.success else None,
                          "unit": si_unit(self.objective_kind)},
            "iterations": self.iterations, "wall_time_s": self.wall_time,
            "values": {k: q(k, v) for k, v in self.values.items()},
            "parameters": {k: _finite(v) for k, v in self.parameters.items()},
            "constraint_residuals": {k: _finite(v) for k, v in self.residuals.items()},
            "violated_constraints": [{"name": n, "violation": _finite(v)} for n, v in self.violated],
            "active_constraints": [{"name": n, "multiplier": _finite(v)} for n, v in self.active],
            "sensitivities": {k: _finite(v) for k, v in self.sensitivities.items()},
            **({"extra": self.extra} if self.extra else {}),
        }


def _finite(v: float) -> float | None:
    v = float(v)
    return v if math.isfinite(v) else None



def best_of(solutions: list[Solution]) -> Solution | None:
    """The successful solution with the best objective (respecting each one's sense), or None."""
    ok = [s for s in solutions if s.success]
    if not ok:
        return None
    return max(ok, key=lambda s: s.objective if s.sense == "max" else -s.objective)
