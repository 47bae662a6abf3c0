"""Deterministic family starts: design values that put IPOPT in a known family of local optima (issue 29).

A family start is a mapping of design values over the problem's initial ones, computed from the problem
itself (the numeric twin at the problem's values, never what the process solved before), that
:func:`hybridopt.solvers.strategy.families` turns into a family of the default strategy (no bounds of its
own: the problem's bounds, one more start).

The series hybrid's generator speed: the sizing closure (Fig 43: gross mass, the hover generator speed and the
engine sized for it, Eqs 109-118) can have two solutions, a heavier vehicle with a larger engine at a lower
generator speed and a lighter one at a higher speed. The default start's closure begins at a rough heavy mass
(2.5 (payload + fuel) + 40 kg); where it finds no fixed point from there, its start is one rough sizing pass and
IPOPT can follow the heavier one: Figs 66-69 under the closest reading (V1+V5+V6+V7, t_h = 6 and 12 min,
gamma_bpf = 0) stopped at 502.8 rad/s and 9.17 / 3.65 mi where the lighter design at 522.8 rad/s flies 13.16 /
7.77 mi. :func:`generator_speed_starts` closes the design both ways: from a light first mass (:data:`LIGHT`) and
from a heavy one (:data:`HEAVY`), each at the speed of least m_egg of the Fig 47 scan at that mass (coarse,
:data:`SCAN_POINTS`, then refined by golden section: at t_h = 9 min, gamma_bpf = 0.05 the coarse grid's 489.9
rad/s led IPOPT back to the heavier optimum, 7.16 km, where the refined speed reaches 18.42 km), re-scanned at
the mass it closes to. Only where the default start's closure fails (its
start is then a rough sizing pass, as on Figs 66-69 under the closest reading) and for a closure other than the
default start's (1 % in gross mass): where the default start closes, both ways closed to its fixed point on the
Section 5 hybrid's four branches and the issue's one-leg mission's three other branches, so they would be up to
two more solves of one optimum.

Not here (measured, issue 29): starts at the numeric twin's cruise speeds of best range and best endurance.
On the Section 5 hybrid they cost two IPOPT solves and ~55 ms of running-line scans per branch (the default
branch solve: ~6 ms) and found no optimum the default missed; on Figs 66-69 (t_h = 6 min) the one they found
is the generator-speed family's.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Collection
from typing import Any

#: the first gross mass of the closure "from below", times the payload plus the fuel [-]: a vehicle carries
#: at least those
LIGHT = 1.25
#: the first gross mass of the closure "from above": the default start's rough closure mass, 2.5 (payload +
#: fuel) + 40 kg, as (factor, kg)
HEAVY = (2.5, 40.0)
#: generator speeds of the coarse Fig 47 scan of a family start, refined by golden section (the start only: the NLP
#: poses the speed)
SCAN_POINTS = 24
#: passes and relative tolerance of a family start's closure (a start: the NLP closes it exactly)
CLOSE_PASSES, CLOSE_TOL = 40, 1e-4
#: a family start whose closed gross mass is within this (relative) of the default start's or of a family
#: start before it is the same fixed point: not solved again
SAME_CLOSURE = 0.01


def _free(problem: Any, name: str) -> bool:
    """Whether the problem leaves design variable ``name`` free (not fixed, a range wider than a point)."""
    spec = problem.design.get(name)
    return spec is not None and "fixed" not in spec and spec.get("min", 0.0) < spec.get("max", 1.0)


def generator_speed_starts(problem: Any, branch: Any) -> list[tuple[str, dict[str, float]]]:
    """The series hybrid's generator-speed family starts ``(name, design values)``: the closure approached
    from below and from above (module docstring), each at its Fig 47 speed; none where the problem fixes the
    generator speed, or where a closure fails (that family has no start)."""
    if problem.architecture != "series_hybrid" or not _free(problem, "generator_speed"):
        return []
    g, P = problem.initial(branch), problem.params
    payload = problem.payload
    dv = {"fuel_mass": g.get("fuel_mass"), "gear_ratio_I": g.get("gear_ratio_I", 2.0) if branch.geared_I else 1.0,
          "gear_ratio_II": g.get("gear_ratio_II", 0.3) if branch.geared_II else 1.0,
          "battery_power_fraction": g.get("battery_power_fraction", 0.0), "hover_time": g.get("hover_time", 0.0)}
    if any(v is None or not math.isfinite(v) for v in dv.values()):
        return []
    return list(_closures(problem.arch, branch, payload, P, problem.options(), tuple(dv.items()),
                          tuple(sorted((k, float(v)) for k, v in g.items()
                                       if isinstance(v, float | int) and math.isfinite(v)))))  # NaN: unset


@functools.lru_cache(maxsize=256)
def _closures(arch: Any, branch: Any, payload: float, P: Any, options: Any, dv_items: tuple[tuple[str, float], ...],
              g_items: tuple[tuple[str, float], ...]) -> tuple[tuple[str, dict[str, float]], ...]:
    """:func:`generator_speed_starts` of its inputs, computed once (a study's points and their single solves
    ask for the same ones)."""
    from hybridopt.architectures import matching
    from hybridopt.architectures.series_hybrid import numeric
    from hybridopt.architectures.series_hybrid.model import hover_point, stage_efficiencies

    dv, g = dict(dv_items), dict(g_items)
    eta1, _ = stage_efficiencies(branch, P)

    def scan_speed(mass: float) -> float:  # the speed of least m_egg at the hover power of ``mass``
        p_g = float(hover_point(mass, dv["gear_ratio_II"], dv["battery_power_fraction"], branch, P)["generator_power"])
        m = matching.match_scan(p_g, dv["gear_ratio_I"], P.throttle_hover, eta1, P, points=SCAN_POINTS,
                                refine=True, geared=branch.geared_I)
        return m.generator_speed if m.feasible else math.nan

    out: list[tuple[str, dict[str, float]]] = []
    own = arch.design_guess(branch, {**g, "payload_mass": payload}, P, options)
    if own.get("converged"):  # the default start is a closed design: its fixed point (module docstring)
        return ()
    seen = [float(own["gross_mass"])] if math.isfinite(own.get("gross_mass", math.nan)) else []
    carried = payload + dv["fuel_mass"]
    args = (dv["fuel_mass"], payload, dv["gear_ratio_I"], dv["gear_ratio_II"], dv["battery_power_fraction"],
            dv["hover_time"], branch, P)
    for name, mass in (("from below", LIGHT * carried), ("from above", HEAVY[0] * carried + HEAVY[1])):
        # Fig 43's fixed point with the speed re-scanned at every pass (a fixed speed has no engine at a
        # mass far from its own), to CLOSE_TOL (a start: the NLP closes it exactly)
        om = math.nan
        for _ in range(CLOSE_PASSES):
            om = scan_speed(mass)
            d = numeric._sized(mass, *args, om, "start") if math.isfinite(om) else {"feasible": False}
            if not d["feasible"] or not math.isfinite(d["mass_sum"]):
                om = math.nan
                break
            step, mass = d["mass_sum"] - mass, float(d["mass_sum"])
            if abs(step) < CLOSE_TOL * mass:
                break
        # a closure the default start or a family before already is (the same fixed point) is not repeated
        if math.isfinite(om) and all(abs(mass - m) > SAME_CLOSURE * m for m in seen):
            out.append((f"generator speed {name}", {"generator_speed": om, numeric.FIRST_MASS: mass}))
            seen.append(mass)
    return tuple(out)


def family_starts(problem: Any, branch: Any, unknowns: Collection[str]) -> list[tuple[str, dict[str, float]]]:
    """Every deterministic family start of a branch of ``problem`` whose solver has the NLP unknowns
    ``unknowns``: (family name, design values over the problem's initial ones); the series hybrid's generator
    speed only (:func:`generator_speed_starts`), where the NLP has that unknown."""
    return generator_speed_starts(problem, branch) if "generator_speed" in unknowns else []

