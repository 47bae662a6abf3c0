"""Fig 43 of ARL-CR-0850 for the series hybrid: the report's sequential procedure on the same components.

- fixed-point mass loop (Fig 43) with, at every pass, the Fig 47 generator-speed search for the minimum m_egg
  (scan + golden section, the Fig 28 engine bisection inside): :func:`sequential_design`;
- per cruise node, the running-line search: the engine speed of least fuel flow by a dense scan (Eqs 115-118,
  :func:`hybridopt.architectures.matching.running_point`), with the D5 limits;
- a speed scan (plus golden section) for the maximum range: :func:`max_range`; the report's outer grid over
  the stage ratios (Fig 52): :func:`ratio_grid`.

Uses exactly the composition functions of :mod:`hybridopt.architectures.series_hybrid`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from hybridopt.architectures.series_hybrid import Branch, close_design, mission_numeric
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.util.numerics import golden_max

DEFAULT_SPEEDS = np.linspace(10.0, 60.0, 26)
QUAD_GEARED = Branch(4, "geared", "geared")


def sequential_design(fuel_mass: float, payload_mass: float, ratio_I: float, ratio_II: float, gamma: float = 0.0,
                      hover_time: float = 0.0, branch: Branch = QUAD_GEARED, P: Parameters = DeSmidt2020
                      ) -> dict[str, Any]:
    """The Fig 43 design: fixed point on the gross mass, the subsystem matched for minimum m_egg (Fig 47) at
    every pass. Ratios of direct stages are taken as exactly 1. ``converged`` False if it cannot close."""
    n1 = ratio_I if branch.geared_I else 1.0
    n2 = ratio_II if branch.geared_II else 1.0
    return close_design(fuel_mass, payload_mass, n1, n2, gamma, hover_time, branch, P, search="min_egg")


def max_range(fuel_mass: float, payload_mass: float, ratio_I: float, ratio_II: float, gamma: float = 0.0,
              hover_time: float = 0.0, branch: Branch = QUAD_GEARED, P: Parameters = DeSmidt2020, *,
              speeds: Sequence[float] = DEFAULT_SPEEDS, refine: bool = True, n_nodes: int = 5,
              design: dict[str, Any] | None = None, speed_tol: float = 1e-7, **variants: Any) -> dict[str, Any]:
    """Maximum range [m] of the sequential design over one cruise speed: scan, then golden section to the
    relative speed width ``speed_tol`` (range errs by about its square).

    ``variants``: ``induced_equation``, ``cap_torque``, ``drag_in_lb`` (V1, V7, V6) of
    :func:`hybridopt.architectures.series_hybrid.cruise_numeric`. ``design`` reuses a closed design.
    """
    d = design if design is not None else sequential_design(fuel_mass, payload_mass, ratio_I, ratio_II, gamma,
                                                            hover_time, branch, P)
    if not d.get("converged", False):
        return {"range": math.nan, "speed": math.nan, "feasible": False, "reason": d.get("reason", "no closure"),
                "design": d}

    def rng(v: float) -> float:
        r = mission_numeric(d, v, branch, P, n_nodes=n_nodes, **variants)
        return r["range"] if r["feasible"] else -math.inf

    vals = np.array([rng(float(v)) for v in speeds])
    k = int(np.argmax(vals))
    if not np.isfinite(vals[k]):
        r = mission_numeric(d, float(speeds[k]), branch, P, n_nodes=n_nodes, **variants)
        return {"range": math.nan, "speed": math.nan, "feasible": False, "reason": r["reason"], "design": d}
    best_v, best = float(speeds[k]), float(vals[k])
    if refine:
        lo, hi = float(speeds[max(k - 1, 0)]), float(speeds[min(k + 1, len(speeds) - 1)])
        best_v, best = golden_max(rng, lo, hi, best_v, best, tol=speed_tol)
    return {"range": best, "speed": best_v, "feasible": True, "reason": "", "design": d,
            "mission": mission_numeric(d, best_v, branch, P, n_nodes=n_nodes, **variants)}


@dataclass
class RatioGrid:
    """Best point and the whole table of a reference grid over (n_gb,I, n_gb,II), as in Fig 52."""

    best: dict[str, float]
    ratios_I: np.ndarray
    ratios_II: np.ndarray
    table: np.ndarray  # range [m], NaN where infeasible; shape (len(ratios_I), len(ratios_II))


def ratio_grid(fuel_mass: float, payload_mass: float, ratios_I: Sequence[float], ratios_II: Sequence[float],
               branch: Branch = QUAD_GEARED, P: Parameters = DeSmidt2020, *, gamma: float = 0.0,
               hover_time: float = 0.0, speeds: Sequence[float] = DEFAULT_SPEEDS) -> RatioGrid:
    """Maximum range of the sequential design on a grid of stage ratios (the report's outer loop, Fig 52)."""
    r1, r2 = np.asarray(ratios_I, float), np.asarray(ratios_II, float)
    table = np.full((r1.size, r2.size), np.nan)
    speed = np.full_like(table, np.nan)
    for i, a in enumerate(r1):
        for j, b in enumerate(r2):
            r = max_range(fuel_mass, payload_mass, float(a), float(b), gamma, hover_time, branch, P, speeds=speeds)
            table[i, j], speed[i, j] = r["range"], r["speed"]
    if np.all(np.isnan(table)):
        return RatioGrid({}, r1, r2, table)
    i, j = np.unravel_index(np.nanargmax(table), table.shape)
    return RatioGrid({"gear_ratio_I": float(r1[i]), "gear_ratio_II": float(r2[j]), "range": float(table[i, j]),
                      "cruise_speed": float(speed[i, j])}, r1, r2, table)
