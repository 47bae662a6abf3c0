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

The engine's two speed families (:func:`fast_engine_start`, where the default's optimum :func:`hovers_slow`): at a
fixed closure the range over the generator speed has two maxima, the engine hovering below and above its
maximum-power piston speed (v_P = 12 m/s, Eq 65), with a dip between them near v_P. Under the closest reading
the slow family's optima hover at v_pst = 9.0-10.5 m/s, the fast family's at 13.6-14.0 m/s (the edge where the
hover sizing ends); the default start (:data:`hybridopt.architectures.matching.START_PISTON_SPEED`, 12.8 m/s
WOT-equivalent) lies in the dip, and at 5 of Fig 54's 160 points IPOPT went from it to the slow optimum, 1.45-1.9 %
short of the fast one (300 lb payload, 5 lb fuel, geared: 911 against 1411 rad/s). A start at
:data:`FAST_PISTON_SPEED` is in the fast family at all of them; where the fast family is the default's own (Fig
54 at 100 lb, 10 lb) it re-solves that optimum. It is solved only where the best optimum of the default
starts and families hovers in the slow family (:data:`SLOW_HOVER`; the start itself is computed from the
problem alone): always, it cost 3.3x the Section 5 hybrid's default solve (72 -> 238 ms, its four branches)
and 1.6x the issue's one-leg mission (4.4 -> 7.2 s), each re-solving the optimum it had.

Not here (measured, issue 29): starts at the numeric twin's cruise speeds of best range and best endurance.
On the Section 5 hybrid they cost two IPOPT solves and ~55 ms of running-line scans per branch (the default
branch solve: ~6 ms) and found no optimum the default missed; on Figs 66-69 (t_h = 6 min) the one they found
is the generator-speed family's.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Collection, Mapping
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
#: WOT-equivalent mean piston speed v_pst/beta [m/s] of the engine in the hover of :func:`fast_engine_start`:
#: 14 (13.3 m/s at beta_h = 0.95) lies in the fast-engine family at the 5 points of Fig 54 (closest reading)
#: where the default start's 12.8 (:data:`hybridopt.architectures.matching.START_PISTON_SPEED`) led IPOPT to
#: the slow one; 13.0-14.5 found it at all 5 (measured)
FAST_PISTON_SPEED = 14.0
#: hover mean piston speeds [m/s] of an optimum in the slow-engine family (:func:`hovers_slow`), from the
#: engine's maximum-torque speed v_TQ to 0.9 v_P: Fig 54's slow optima hover at 9.0-10.5 m/s (closest reading),
#: the single-family optima of the Section 5 hybrid and of the issue's one-leg mission at 11.0-11.8 m/s, where
#: the fast-engine start re-solves the same optimum (up to 78 IPOPT iterations beside the default's 8); a
#: battery carrying 90 % of the hover leaves the engine hovering at ~2 m/s (campaign missions of minimum fuel,
#: rng [29, i]: the fast-engine start cost them 15-43 % and gained nothing)
SLOW_HOVER = (6.0, 10.8)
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
    inputs = _inputs(problem, branch)
    return list(_closures(*inputs)) if inputs is not None else []


def _inputs(problem: Any, branch: Any) -> tuple[Any, ...] | None:
    """The hashable inputs of the series hybrid's generator-speed family starts (architecture, branch, payload,
    parameters, options, the closure's design values, the problem's initial values); None where the problem
    fixes the generator speed or a design value of the closure is unset."""
    if problem.architecture != "series_hybrid" or not _free(problem, "generator_speed"):
        return None
    g = problem.initial(branch)
    dv = {"fuel_mass": g.get("fuel_mass"), "gear_ratio_I": g.get("gear_ratio_I", 2.0) if branch.geared_I else 1.0,
          "gear_ratio_II": g.get("gear_ratio_II", 0.3) if branch.geared_II else 1.0,
          "battery_power_fraction": g.get("battery_power_fraction", 0.0), "hover_time": g.get("hover_time", 0.0)}
    if any(v is None or not math.isfinite(v) for v in dv.values()):
        return None
    return (problem.arch, branch, problem.payload, problem.params, problem.options(), tuple(dv.items()),
            tuple(sorted((k, float(v)) for k, v in g.items()
                         if isinstance(v, float | int) and math.isfinite(v))))  # NaN: unset


def fast_engine_start(problem: Any, branch: Any) -> list[tuple[str, dict[str, float]]]:
    """The series hybrid's start in the family of the engine hovering above its maximum-power piston speed
    (module docstring): ``(name, design values)``, the generator speed of
    :func:`hybridopt.architectures.matching.start_generator_speed` at :data:`FAST_PISTON_SPEED` for the
    hover power of the default start's closed (or rough) gross mass, inside the problem's generator-speed
    bounds; none where the problem fixes the generator speed."""
    inputs = _inputs(problem, branch)
    if inputs is None:
        return []
    out = list(_fast_engine(*inputs))
    lo, hi = problem.design["generator_speed"].get("min", 0.0), problem.design["generator_speed"].get("max", math.inf)
    return [(n, d) for n, d in out if lo <= d["generator_speed"] <= hi]


@functools.lru_cache(maxsize=256)
def _fast_engine(arch: Any, branch: Any, payload: float, P: Any, options: Any,
                 dv_items: tuple[tuple[str, float], ...], g_items: tuple[tuple[str, float], ...]
                 ) -> tuple[tuple[str, dict[str, float]], ...]:
    """:func:`fast_engine_start` of its inputs, computed once (a study's points and their single solves ask
    for the same one)."""
    from hybridopt.architectures import matching
    from hybridopt.architectures.series_hybrid import numeric
    from hybridopt.architectures.series_hybrid.model import hover_point, stage_efficiencies

    dv = dict(dv_items)
    own = arch.design_guess(branch, {**dict(g_items), "payload_mass": payload}, P, options)
    mass = float(own.get("gross_mass", math.nan))
    if not math.isfinite(mass):
        return ()
    p_g = float(hover_point(mass, dv["gear_ratio_II"], dv["battery_power_fraction"], branch, P)["generator_power"])
    om = matching.start_generator_speed(p_g, dv["gear_ratio_I"], P.throttle_hover, stage_efficiencies(branch, P)[0],
                                        P, piston_speed=FAST_PISTON_SPEED, geared=branch.geared_I)
    if not (isinstance(om, float) and math.isfinite(om)):
        return ()
    # closed from the default start's mass (its closure is not repeated at the new speed's first pass)
    return (("generator speed, engine above its max-power speed", {"generator_speed": om, numeric.FIRST_MASS: mass}),)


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


def hovers_slow(problem: Any, values: Mapping[str, float]) -> bool:
    """Whether a series-hybrid design ``values`` (SI, by NLP name) hovers with its engine in the slow family:
    its hover mean piston speed v_pst = Omega_e S_e / pi (Eq 62, S_e by Eq 61) within :data:`SLOW_HOVER`.
    False for a design without a hover engine point."""
    from hybridopt.components import engine

    om, disp = values.get("hover.engine_speed"), values.get("engine_displacement")
    if om is None or disp is None or not disp > 0:
        return False
    P = problem.params
    stroke = engine.stroke(disp, stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders)
    return SLOW_HOVER[0] <= float(engine.piston_speed(om, stroke)) < SLOW_HOVER[1]

