"""Fig 3 of ARL-CR-0850 for the battery-electric vehicle: fixed-point mass closure for a given battery mass
and gear ratio, maximum range by a scan over speed, optimum battery mass / ratio by a grid.

Uses exactly the composition functions of :mod:`hybridopt.architectures.battery_electric`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from hybridopt.architectures.battery_electric import Branch, close_design, cruise_numeric
from hybridopt.components import battery
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.util.numerics import golden_max

DEFAULT_SPEEDS = np.linspace(2.0, 80.0, 40)


def hover_endurance(battery_mass: float, payload_mass: float, ratio: float, branch: Branch,
                    P: Parameters = DeSmidt2020) -> dict[str, Any]:
    """Closed design and its hover endurance [s] (discharge time at hover power); NaN if infeasible."""
    d = close_design(battery_mass, payload_mass, ratio, branch, P)
    if not d["converged"]:
        return {**d, "hover_endurance": math.nan, "feasible": False, "reason": "no mass closure"}
    p_cell = d["hover.battery_power"] * P.cell_mass / battery_mass
    if p_cell >= P.cell_voltage**2 / (4 * P.cell_resistance):
        return {**d, "hover_endurance": math.nan, "feasible": False, "reason": "battery power"}
    t = float(battery.discharge_time(d["hover.battery_power"], battery_mass, cell_voltage=P.cell_voltage,
                                     cell_resistance=P.cell_resistance, cell_capacity=P.cell_capacity,
                                     cell_mass=P.cell_mass))
    reasons = [r for r, bad in (("motor current", d["hover.motor_current"] > P.motor_current_max),
                                ("C-rate", battery.c_rate(t) > P.c_rate_max)) if bad]
    return {**d, "hover_endurance": t if not reasons else math.nan, "feasible": not reasons,
            "reason": ", ".join(reasons), "hover.discharge_time": t}


def max_range(battery_mass: float, payload_mass: float, ratio: float, branch: Branch,
              P: Parameters = DeSmidt2020, *, speeds: Sequence[float] = DEFAULT_SPEEDS, refine: bool = True,
              induced_equation: str = "derived", cap_torque: bool = True, drag_in_lb: bool = False,
              speed_tol: float = 1e-7) -> dict[str, Any]:
    """Maximum range [m] of the closed design over cruise speed: scan, then golden-section refinement to the
    relative speed width ``speed_tol`` (range errs by about its square: 1e-3 is enough for 1e-6 of range).

    ``induced_equation``, ``cap_torque`` and ``drag_in_lb`` are the variants V1, V7 and V6.
    """
    variants = {"induced_equation": induced_equation, "cap_torque": cap_torque, "drag_in_lb": drag_in_lb}
    hov = hover_endurance(battery_mass, payload_mass, ratio, branch, P)
    if not hov["feasible"]:
        return {"range": math.nan, "speed": math.nan, "feasible": False, "reason": hov["reason"], "design": hov}
    d = hov

    def rng(v: float) -> float:
        c = cruise_numeric(d, v, ratio, branch, P, battery_mass=battery_mass, **variants)
        return c["range"] if c["feasible"] else -math.inf

    vals = np.array([rng(v) for v in speeds])
    k = int(np.argmax(vals))
    if not np.isfinite(vals[k]):
        return {"range": math.nan, "speed": math.nan, "feasible": False, "reason": "no feasible speed",
                "design": d}
    best_v, best = float(speeds[k]), float(vals[k])
    if refine:
        lo = float(speeds[max(k - 1, 0)])
        hi = float(speeds[min(k + 1, len(speeds) - 1)])
        best_v, best = golden_max(rng, lo, hi, best_v, best, tol=speed_tol)
    return {"range": best, "speed": best_v, "feasible": True, "reason": "", "design": d,
            "cruise": cruise_numeric(d, best_v, ratio, branch, P, battery_mass=battery_mass, **variants)}


@dataclass
class GridResult:
    """Best grid point and the whole table of a reference grid search."""

    objective: str
    best: dict[str, float]
    battery_masses: np.ndarray
    ratios: np.ndarray
    table: np.ndarray  # objective value [SI], NaN where infeasible; shape (len(battery_masses), len(ratios))


def grid_optimum(payload_mass: float, branch: Branch, battery_masses: Sequence[float],
                 ratios: Sequence[float] = (1.0,), objective: str = "range", P: Parameters = DeSmidt2020,
                 *, speeds: Sequence[float] = DEFAULT_SPEEDS, speed_tol: float = 1e-7) -> GridResult:
    """Grid search over battery mass and gear ratio (the report's outer loop) for range or hover endurance."""
    bm, rs = np.asarray(battery_masses, float), np.asarray(ratios, float)
    table = np.full((bm.size, rs.size), np.nan)
    speed = np.full_like(table, np.nan)
    for i, mb in enumerate(bm):
        for j, n in enumerate(rs):
            if objective == "range":
                r = max_range(mb, payload_mass, n, branch, P, speeds=speeds, speed_tol=speed_tol)
                table[i, j], speed[i, j] = r["range"], r["speed"]
            elif objective == "hover_endurance":
                table[i, j] = hover_endurance(mb, payload_mass, n, branch, P)["hover_endurance"]
            else:
                raise ValueError("objective must be 'range' or 'hover_endurance'")
    if np.all(np.isnan(table)):
        return GridResult(objective, {}, bm, rs, table)
    i, j = np.unravel_index(np.nanargmax(table), table.shape)
    best = {"battery_mass": float(bm[i]), "gear_ratio": float(rs[j]), objective: float(table[i, j])}
    if objective == "range":
        best["cruise_speed"] = float(speed[i, j])
    return GridResult(objective, best, bm, rs, table)


def refined_optimum(payload_mass: float, branch: Branch, battery_masses: Sequence[float],
                    ratios: Sequence[float] = (1.0,), objective: str = "range", P: Parameters = DeSmidt2020,
                    *, levels: int = 4, points: int = 9, speed_tol: float = 1e-7,
                    history: list[dict[str, float]] | None = None) -> dict[str, float]:
    """Grid search repeatedly zoomed around its best point (the reference's best effort at the optimum);
    ``speed_tol`` as in :func:`max_range`; ``history``, if given, receives the best point of every level."""
    bm, rs = np.asarray(battery_masses, float), np.asarray(ratios, float)
    best: dict[str, float] = {}
    for _ in range(levels):
        res = grid_optimum(payload_mass, branch, bm, rs, objective, P, speed_tol=speed_tol)
        if not res.best:
            return best
        best = res.best
        if history is not None:
            history.append(best)
        db = (bm.max() - bm.min()) / max(bm.size - 1, 1)
        bm = np.linspace(max(best["battery_mass"] - db, 1e-3), best["battery_mass"] + db, points)
        if rs.size > 1:
            dr = (rs.max() - rs.min()) / (rs.size - 1)
            lo, hi = max(best["gear_ratio"] - dr, float(np.min(ratios))), min(best["gear_ratio"] + dr,
                                                                              float(np.max(ratios)))
            rs = np.linspace(lo, hi, points)
    return best
