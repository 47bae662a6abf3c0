"""IC engine, numerically: the Fig 24 fixed point (Fig 28 engine bisection and Eqs 79-81 split inside),
the cruise nodes and range, and the starting values of the NLP built from them.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hybridopt.architectures import blocks
from hybridopt.architectures.ic_engine.model import (
    STAGES,
    Branch,
    Options,
    cruise_performance,
    default_initial,
    design_point,
    hover_point,
    node_masses,
)
from hybridopt.components import engine, gears, transmission
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.util import units
from hybridopt.util.numerics import fixed_point


# numeric sizing (fixed point) -- the cheap closed-form start and the reference's inner loop ---------------
def close_design(fuel_mass: float, payload_mass: float, ratio: float, branch: Branch,
                 P: Parameters = DeSmidt2020, *, tol: float = 1e-13, max_iter: int = 500,
                 reuse_split: bool = False) -> dict[str, Any]:
    """Fixed-point iteration of Fig 24 on the gross mass, with the Fig 28 engine bisection and the Eqs 79-81
    minimum-mass stage split inside every iteration; ``converged`` False (and ``reason``) if it fails.

    The split is solved with one IPOPT start per iteration: it is a geometric program, convex in the log
    ratios (:mod:`hybridopt.components.transmission`), so further starts find the same minimum. Every stage
    mass is proportional to P_e/Omega_e (Eqs 77/78), so the minimising ratios do not depend on the power and
    speed: ``reuse_split=True`` solves the split once (the same result, for the NLP's starting values); the
    default re-solves it every iteration as the report's procedure does.
    """
    split_cache: list[Any] = []
    m = 6.0 * (fuel_mass + payload_mass) + 50.0  # from above: the engine gets easier to size as m grows
    kw = blocks.engine_kwargs(P)
    d: dict[str, Any] = {}

    def fail(reason: str, it: int) -> dict[str, Any]:
        return {**d, "gross_mass": math.nan, "converged": False, "iterations": it, "reason": reason,
                "fuel_mass": fuel_mass, "payload_mass": payload_mass, "overall_ratio": ratio}

    def evaluate(m: float) -> tuple[dict[str, Any] | None, str]:
        h = hover_point(m, ratio, branch, P)
        es = engine.size_displacement(float(h["engine_torque"]), float(h["engine_speed"]), P.throttle_hover,
                                      mass_density=P.engine_mass_density, **kw)
        if not es.feasible:
            return None, f"engine: {es.reason}"
        if reuse_split and split_cache:
            sp = split_cache[0]
        else:
            sp = transmission.minimum_mass_split(ratio, float(h["engine_power"]), float(h["engine_speed"]),
                                                 branch.layout, ratio_min=P.stage_ratio_min,
                                                 ratio_max=P.stage_ratio_max, k_gear=gears.mass_constant_of(P),
                                                 n_starts=1)
            split_cache.append(sp)
        if not sp.success:
            return None, f"transmission: {sp.status}"
        out = design_point(m, fuel_mass, payload_mass, ratio, sp.stage_ratios, es.displacement, branch, P)
        return {**out, "engine_displacement": es.displacement, "stage_ratios": sp.stage_ratios}, ""

    def step(m: float) -> tuple[float, Any]:
        res, why = evaluate(m)
        return (math.nan, why) if res is None else (float(res["mass_sum"]), res)

    m, state, it, status = fixed_point(step, m, tol=tol, max_iter=max_iter)
    if status == "failed":
        if isinstance(state, str):
            return fail(state, it)
        d = state
        return fail("mass closure diverges", it)
    if status == "max_iter":
        return fail("mass closure did not converge", max_iter)
    res, why = evaluate(m)
    if res is None:
        return fail(why, it)
    d = {k: (float(v) if isinstance(v, int | float | np.floating) else v) for k, v in res.items()}
    return {**d, "gross_mass": m, "converged": True, "iterations": it, "reason": "", "fuel_mass": fuel_mass,
            "payload_mass": payload_mass, "overall_ratio": ratio}


def cruise_node_numeric(design: Mapping[str, Any], mass: float, speed: float, branch: Branch,
                        P: Parameters = DeSmidt2020, *, induced_equation: str = "derived",
                        drag_in_lb: bool = False) -> dict[str, Any]:
    """One cruise node of a closed design solved numerically: Eq 5 root, Eq 56 collective, Eq 75 throttle,
    Eqs 71-73 fuel flow. ``feasible`` False where the throttle exceeds 1 or the piston speed the redline (D5).
    """
    f, v_i, theta = blocks.collective_trim_numeric(mass, speed, design["disk_area"], P.tip_speed_hover,
                                                   branch.n_rotors, P, induced_equation=induced_equation,
                                                   drag_in_lb=drag_in_lb)
    c = cruise_performance(design, f, v_i, speed, branch, P)
    kw = blocks.engine_kwargs(P)
    v = design["engine_displacement"]
    beta = float(engine.throttle_for_torque(c["engine_torque"], c["engine_speed"], v, **kw))
    eta = float(engine.efficiency(c["engine_speed"], c["engine_torque"], v, v_tq=P.piston_speed_torque,
                                  power_density=P.engine_power_density, stroke_bore=P.stroke_bore,
                                  n_cylinders=P.n_cylinders))
    mdot = float(engine.fuel_flow(c["engine_power"], eta, lhv=P.fuel_lhv))
    v_pst = float(engine.piston_speed(c["engine_speed"], design["engine_stroke"]))
    reasons = [r for r, bad in (("throttle", beta > 1 + 1e-12), ("redline", v_pst > P.piston_speed_redline),
                                ("efficiency", not eta > 0)) if bad]
    return {**{k: float(x) for k, x in c.items()}, "mass": mass, "speed": speed, "induced_velocity": v_i,
            "collective": theta, "throttle": beta, "engine_efficiency": eta, "fuel_flow": mdot,
            "piston_speed": v_pst, "feasible": not reasons, "reason": ", ".join(reasons)}


def cruise_numeric(design: Mapping[str, Any], speed: float | Sequence[float], branch: Branch,
                   P: Parameters = DeSmidt2020, *, nodes: int = 5, induced_equation: str = "derived",
                   drag_in_lb: bool = False) -> dict[str, Any]:
    """Cruise of a closed design from full to empty tank on ``nodes`` fuel nodes, with its range (Eq 74, D7).

    ``speed`` one value for all nodes or one per node [m/s]. Returns the node results, ``range`` [m] (NaN if
    a node is infeasible), ``flight_time`` [s] and ``feasible``.
    """
    speeds = [float(speed)] * nodes if np.isscalar(speed) else [float(s) for s in speed]
    if len(speeds) != nodes:
        raise ValueError(f"need {nodes} node speeds, got {len(speeds)}")
    masses = node_masses(design["gross_mass"], design["fuel_mass"], nodes)
    pts = [cruise_node_numeric(design, mk, vk, branch, P, induced_equation=induced_equation,
                               drag_in_lb=drag_in_lb) for mk, vk in zip(masses, speeds, strict=True)]
    bad = sorted({p["reason"] for p in pts if not p["feasible"]})
    flows = [p["fuel_flow"] for p in pts]
    rng = float(blocks.fuel_range(speeds, flows, design["fuel_mass"])) if not bad else math.nan
    t = float(blocks.fuel_range([1.0] * nodes, flows, design["fuel_mass"])) if not bad else math.nan
    return {"nodes": pts, "range": rng, "flight_time": t, "feasible": not bad, "reason": ", ".join(bad),
            "speeds": speeds}


# starting values of the NLP ------------------------------------------------------------------------------
def _fallback_design(fuel_mass: float, payload_mass: float, ratio: float, branch: Branch,
                     P: Parameters) -> dict[str, Any]:
    """A rough, self-consistent-enough start where the fixed point has no solution (an infeasible corner):
    a heavy vehicle, the engine at its largest rising-branch displacement, the minimum-mass split."""
    m = 3.0 * (fuel_mass + payload_mass) + 20.0
    h = hover_point(m, ratio, branch, P)
    v = float(engine.peak_displacement(float(h["engine_speed"]), P.throttle_hover, v_tq=P.piston_speed_torque,
                                       stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders))
    lo, hi = transmission.ratio_range(branch.layout, ratio_min=P.stage_ratio_min, ratio_max=P.stage_ratio_max)
    sp = transmission.minimum_mass_split(min(max(ratio, lo), hi), float(h["engine_power"]),
                                         float(h["engine_speed"]), branch.layout, n_starts=1)
    d = design_point(m, fuel_mass, payload_mass, ratio, sp.stage_ratios, v, branch, P)
    d = {k: float(x) for k, x in d.items()}
    return {**d, "gross_mass": m, "engine_displacement": v, "stage_ratios": sp.stage_ratios, "converged": False,
            "fuel_mass": fuel_mass, "payload_mass": payload_mass, "overall_ratio": ratio}


def _consistent_split(ratio: float, minimum: Sequence[float], given: Mapping[str, float | None],
                      branch: Branch) -> tuple[float, float, float]:
    """A stage split with product ``ratio`` (Eq 76): the given stage ratios, the others from the minimum-mass
    split ``minimum`` scaled equally (in logs) to close the product; all given: used as they are."""
    names = STAGES[branch.layout]
    r = dict(zip(("stage_ratio_I", "stage_ratio_II", "stage_ratio_III"), minimum, strict=True))
    free = [k for k in names if given.get(k) is None]
    r.update({k: float(given[k]) for k in names if given.get(k) is not None})
    if free and all(math.isfinite(r[k]) and r[k] > 0 for k in names):
        fixed = math.prod(r[k] for k in names if k not in free)
        c = (ratio / (fixed * math.prod(r[k] for k in free))) ** (1 / len(free))
        r.update({k: r[k] * c for k in free})
    return r["stage_ratio_I"], r["stage_ratio_II"], r["stage_ratio_III"]


def point_guess(design: Mapping[str, Any], mass: float, speed: float, branch: Branch, params: Parameters,
                options: Options) -> dict[str, float]:
    """Numeric trim, throttle and fuel flow at an operating point of a closed design (starting values)."""
    c = cruise_node_numeric(design, mass, speed, branch, params, induced_equation=options.induced_velocity_equation,
                            drag_in_lb=(options.drag_area_mass_unit == "lb"))
    ok = all(math.isfinite(c[x]) for x in ("induced_velocity", "collective", "throttle", "fuel_flow"))
    return {"v_i": c["induced_velocity"] if ok else 5.0, "theta": c["collective"] if ok else params.theta_75,
            "throttle": min(max(c["throttle"], 0.05), 1.0) if ok else 0.8, "thrust": float(c["thrust"]),
            "fuel_flow": c["fuel_flow"] if ok and c["fuel_flow"] > 0 else float(design["hover.fuel_flow"]),
            "torque_scale": float(design["hover.engine_torque"]), "battery_power": 0.0}


def initial_guess(fuel_mass: float, payload_mass: float, ratio: float, speed: float | Sequence[float],
                  branch: Branch, P: Parameters, options: Options | None = None,
                  split: Mapping[str, float | None] | None = None) -> dict[str, float]:
    """Starting values of every NLP unknown from the numeric fixed point and the numeric node trims.

    ``split``: stage ratios to start from (None or missing: the minimum-mass split, D12). Computed once per
    inputs and reused (a copy each call): the build and the first solve of a problem ask for the same start.
    """
    o = options or Options()
    speeds = (float(speed),) * o.cruise_nodes if np.isscalar(speed) else tuple(float(s) for s in speed)
    given = tuple((k, None if (split or {}).get(k) is None else float(split[k]))  # type: ignore[index]
                  for k in ("stage_ratio_I", "stage_ratio_II", "stage_ratio_III"))
    return dict(_guess_of(float(fuel_mass), float(payload_mass), float(ratio), speeds, branch, P, o, given))


@functools.lru_cache(maxsize=256)
def _guess_of(fuel_mass: float, payload_mass: float, ratio: float, speed: tuple[float, ...], branch: Branch,
              P: Parameters, o: Options, split: tuple[tuple[str, float | None], ...]) -> dict[str, float]:
    d = design_guess(branch, {"fuel_mass": fuel_mass, "payload_mass": payload_mass,
                              "overall_ratio": ratio}, P, o)
    K = o.cruise_nodes
    speeds = list(speed)
    n_i, n_ii, n_iii = _consistent_split(ratio, d["stage_ratios"], dict(split), branch)
    g: dict[str, float] = {"zero_fuel_mass": d["gross_mass"] - fuel_mass, "gross_mass": d["gross_mass"],
                           "fuel_mass": fuel_mass, "overall_ratio": ratio, "stage_ratio_I": n_i,
                           "stage_ratio_III": n_iii, "engine_displacement": d["engine_displacement"],
                           "hover.engine_torque": d["hover.engine_torque"]}
    if branch.layout == "H":
        g["stage_ratio_II"] = n_ii
    for k, (mk, vk) in enumerate(zip(node_masses(d["gross_mass"], fuel_mass, K), speeds, strict=True)):
        pg = point_guess(d, mk, vk, branch, P, o)
        g.update({f"cruise.{k}.induced_velocity": pg["v_i"], f"cruise.{k}.collective": pg["theta"],
                  f"cruise.{k}.throttle": pg["throttle"], f"cruise.{k}.speed": vk, f"cruise.{k}.thrust": pg["thrust"]})
    g["cruise_speed"] = speeds[0]
    return g


def default_guess(branch: Branch) -> dict[str, float]:
    """Starting design values when a problem gives none (SI)."""
    return {"fuel_mass": 15 * units.LB, "overall_ratio": 0.45, "cruise_speed": 30.0, "payload_mass": 400 * units.LB}


def design_guess(branch: Branch, g0: Mapping[str, float], params: Parameters, options: Options) -> dict[str, Any]:
    """The numeric closed design at starting values (Fig 24 fixed point; a rough design where none closes)."""
    g = {**default_guess(branch), **{k: v for k, v in g0.items() if v is not None}}
    d = close_design(g["fuel_mass"], g["payload_mass"], g["overall_ratio"], branch, params, reuse_split=True)
    if not d["converged"]:
        d = _fallback_design(g["fuel_mass"], g["payload_mass"], g["overall_ratio"], branch, params)
    return {**d, "battery_mass": 0.0, "fuel_capacity": g["fuel_mass"]}


def start_point(branch: Branch, design: Mapping[str, float | None], payload: float,
                params: Parameters = DeSmidt2020, options: Options | None = None) -> dict[str, float]:
    """SI starting values of every NLP unknown at the given design values (numeric fixed point and trims;
    stage ratios not given are completed from the minimum-mass split so that their product is n)."""
    mf = design.get("fuel_mass") or default_initial("fuel_mass", payload)
    n = design.get("overall_ratio") or default_initial("overall_ratio", payload)
    v = design.get("cruise_speed") or default_initial("cruise_speed", payload)
    g = initial_guess(mf, payload, n, v, branch, params, options, split=design)
    return {k: val for k, val in g.items()
            if k not in ("hover.engine_torque", "gross_mass") and not k.endswith(".thrust")}
