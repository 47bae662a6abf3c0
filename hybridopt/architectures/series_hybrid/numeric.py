"""Series hybrid, numerically (no IPOPT in the vehicle): the Fig 43 fixed point, the cruise nodes on the
minimum-fuel running line, the mission range, the named diagnosis of an infeasible design, and the starting
values of the NLP built from them (poor at worst, never missing).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hybridopt.architectures import blocks, matching
from hybridopt.architectures.series_hybrid.model import (
    Branch,
    Options,
    cruise_point,
    default_initial,
    design_point,
    hover_point,
    node_mass,
    stage_efficiencies,
)
from hybridopt.components import electric_machine, engine
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.util import units
from hybridopt.util.numerics import fixed_point

#: a start's design key (not a design variable): the first gross mass [kg] of its closure (:func:`close_design`)
FIRST_MASS = "start.first_mass"
_BRANCH = Branch()  # the signatures' default, named once: ruff's B008 cannot see that an imported Branch is frozen


# numeric sizing (fixed point) -- the cheap start and the reference's inner loop ---------------------------
def _sized(gross_mass: float, fuel_mass: float, payload: float, n1: float, n2: float, gamma: float, t_h: float,
           branch: Branch, P: Parameters, generator_speed: float | None, search: str) -> dict[str, Any]:
    """One sizing pass of Fig 43 at an assumed gross mass [kg]: the hover chain, the generator speed (given,
    the Fig 47 search or the cheap start rule) and the subsystem sized for its power; ``feasible`` False (with
    ``reason``) where no engine gives the torque."""
    hov = hover_point(gross_mass, n2, gamma, branch, P)
    p_g = float(hov["generator_power"])
    eta1, _ = stage_efficiencies(branch, P)
    if generator_speed is not None and math.isfinite(generator_speed):
        om = float(generator_speed)
    elif search == "min_egg":  # the report's Fig 47 search (scan + golden section, Fig 28 bisection inside)
        om = matching.match_scan(p_g, n1, P.throttle_hover, eta1, P, points=80,
                                 geared=branch.geared_I).generator_speed
    else:
        om = matching.start_generator_speed(p_g, n1, P.throttle_hover, eta1, P, geared=branch.geared_I)
    sub = matching.size_subsystem(p_g, om, n1, P.throttle_hover, eta1, P, geared=branch.geared_I)
    if not sub["feasible"] and search == "start" and generator_speed is None:
        # the cheap speed rule can land where no engine gives the torque (stage I direct: the generator runs at
        # the engine speed, and a large engine's redline is low): a coarse scan of the Fig 47 speed range then
        # finds a speed that has an engine, so a start exists wherever any subsystem does
        scan = matching.match_scan(p_g, n1, P.throttle_hover, eta1, P, points=16, refine=False,
                                   geared=branch.geared_I)
        if scan.feasible:
            om = scan.generator_speed
            sub = matching.size_subsystem(p_g, om, n1, P.throttle_hover, eta1, P, geared=branch.geared_I)
    if not sub["feasible"]:
        return {"feasible": False, "reason": sub["reason"], "mass_sum": math.nan, "generator_speed": om}
    d = design_point(gross_mass, fuel_mass, payload, n1, n2, gamma, t_h, om, sub["generator_torque"],
                     sub["engine_displacement"], branch, P, hover=hov)
    return {**{k: float(v) for k, v in d.items()}, "engine_displacement": sub["engine_displacement"],
            "generator_speed": om, "gear_ratio_I": n1, "gear_ratio_II": n2, "fuel_mass": fuel_mass,
            "payload_mass": payload, "battery_power_fraction": gamma, "hover_time": t_h, "feasible": True, "reason": ""}


def close_design(fuel_mass: float, payload_mass: float, ratio_I: float, ratio_II: float, gamma: float = 0.0,
                 hover_time: float = 0.0, branch: Branch = _BRANCH, P: Parameters = DeSmidt2020, *,
                 generator_speed: float | None = None, search: str = "start", tol: float = 1e-12,
                 max_iter: int = 500, first_mass: float | None = None) -> dict[str, Any]:
    """Fixed-point iteration of Fig 43 on the gross mass; ``converged`` False if it diverges or cannot size.

    Each pass sizes the hover chain at the current mass and the engine/gearbox/generator subsystem for its
    generator power: at ``generator_speed`` [rad/s] if given, else at the minimum-m_egg speed of the Fig 47
    search (``search="min_egg"``, the report's procedure) or at the cheap :func:`matching.start_generator_speed`
    (``"start"``, for starting guesses). Ratios of direct stages should be passed as 1. ``first_mass`` [kg]:
    the iteration's first gross mass (default a rough closure mass, 2.5 (payload + fuel) + 40 kg): where the
    closure has two fixed points, the one approached from a lighter first mass may differ (a smaller engine
    at a higher generator speed, :mod:`hybridopt.solvers.family_starts`).
    """
    m = 2.5 * (payload_mass + fuel_mass) + 40.0 if first_mass is None else float(first_mass)
    if generator_speed is not None and math.isfinite(generator_speed) and first_mass is None:
        # a fixed generator speed may have no engine at a far-off first mass: start from the closed design
        # with the cheap speed rule, then iterate at the given speed
        first = close_design(fuel_mass, payload_mass, ratio_I, ratio_II, gamma, hover_time, branch, P,
                             tol=1e-6, max_iter=max_iter)
        if first["converged"]:
            m = first["gross_mass"]
    def step(m: float) -> tuple[float, dict[str, Any]]:
        d = _sized(m, fuel_mass, payload_mass, ratio_I, ratio_II, gamma, hover_time, branch, P, generator_speed,
                   search)
        return (d["mass_sum"] if d["feasible"] else math.nan), d

    m, d, it, status = fixed_point(step, m, tol=tol, max_iter=max_iter, limit=1e5)
    if status != "converged":
        return {**d, "gross_mass": math.nan if status == "failed" else m, "converged": False, "iterations": it}
    d = _sized(m, fuel_mass, payload_mass, ratio_I, ratio_II, gamma, hover_time, branch, P,
               d["generator_speed"] if search == "min_egg" or generator_speed is not None else None, search)
    return {**d, "gross_mass": m, "converged": True, "iterations": it}


def design_match(design: Mapping[str, Any]) -> matching.Match:
    """The sized design's engine/gearbox/generator subsystem as a :class:`matching.Match` (for its running line)."""
    return matching.Match(design["hover.generator_power"], design["gear_ratio_I"], design["hover.throttle"],
                          design["gear_efficiency_I"], design["generator_speed"], design["generator_torque_max"],
                          design["hover.engine_speed"], design["hover.engine_torque"], design["engine_displacement"],
                          design["engine_max_power"], design["engine_mass"], design["gearbox_I_mass"],
                          design["generator_mass"], design["egg_mass"], True, "sized", "design")


def cruise_numeric(design: Mapping[str, Any], mass: float, speed: float, branch: Branch,
                   P: Parameters = DeSmidt2020, *, induced_equation: str = "derived", cap_torque: bool = True,
                   drag_in_lb: bool = False, battery_fraction: float | None = None, refine: bool = True
                   ) -> dict[str, Any]:
    """One cruise node of a closed design solved numerically: trim roots (Eqs 5, 14), electric chain, and the
    minimum-fuel running-line point by a dense engine-speed scan (Eqs 115-118, :func:`matching.running_point`;
    ``refine=False``: its best grid point, for starting values).

    ``design`` must carry ``gear_ratio_I`` and ``gear_ratio_II``. ``feasible`` False (with ``reason``) where no
    engine speed meets throttle <= 1, the redline and the generator torque cap, or a motor limit fails (D5).
    ``battery_fraction``: the battery's share of P_esc,in (None: battery off), as in :func:`cruise_point`.
    """
    forces, v_i, v_t = blocks.fixed_pitch_trim_numeric(mass, speed, design["disk_area"], branch.n_rotors, P,
                                                       induced_equation=induced_equation, drag_in_lb=drag_in_lb)
    if not math.isfinite(v_t):
        return {"feasible": False, "reason": "rotor cannot trim", "fuel_flow": math.nan}
    c = {k: float(v) for k, v in cruise_point(design, forces, v_i, v_t, speed, design["gear_ratio_II"], branch,
                                              P, battery_fraction).items()}
    p_g = c["generator_power_required"]
    rp = matching.running_point(design_match(design), p_g, P, cap_generator_torque=cap_torque, refine=refine)
    reasons = []
    if cap_torque and c["motor_torque"] > design["motor_torque_max"] * (1 + 1e-9):
        reasons.append("motor torque")
    if c["motor_current"] > P.motor_current_max:
        reasons.append("motor current")
    if not rp.feasible:
        reasons.append("no engine speed delivers the cruise power (throttle, redline or generator torque)")
    out = {**c, "induced_velocity": v_i, "tip_speed": v_t, "speed": speed, "mass": mass,
           "engine_speed": rp.engine_speed, "engine_torque": rp.engine_torque, "throttle": rp.throttle,
           "engine_efficiency": rp.engine_efficiency, "fuel_flow": rp.fuel_flow,
           "generator_speed": rp.generator_speed, "generator_torque": rp.generator_torque,
           "engine_speed_min": rp.speed_min, "engine_speed_max": rp.speed_max,
           "virtual_ratio": c["rotor_speed"] / rp.engine_speed if rp.feasible else math.nan,
           "feasible": not reasons, "reason": ", ".join(reasons)}
    return out


def mission_numeric(design: Mapping[str, Any], speeds: float | Sequence[float], branch: Branch,
                    P: Parameters = DeSmidt2020, *, n_nodes: int = 5, **variants: Any) -> dict[str, Any]:
    """Range [m] of a closed design: the hover segment at the design point, then cruise over K fuel nodes at
    ``speeds`` (one, or one per node) integrated over the fuel burned (Eq 74, D7, D11)."""
    vs = [float(speeds)] * n_nodes if np.isscalar(speeds) else [float(v) for v in speeds]
    m_fh, m_f0 = design["hover.fuel_burned"], design["fuel_mass"]
    if m_fh > m_f0:
        return {"feasible": False, "reason": "fuel runs out in the hover segment", "range": math.nan, "nodes": []}
    nodes = [cruise_numeric(design, node_mass(design["gross_mass"], m_f0, m_fh, k, n_nodes), vs[k], branch, P,
                            **variants) for k in range(n_nodes)]
    bad = [n["reason"] for n in nodes if not n["feasible"]]
    if bad:
        return {"feasible": False, "reason": bad[0], "range": math.nan, "nodes": nodes}
    flows = [n["fuel_flow"] for n in nodes]
    return {"feasible": True, "reason": "", "nodes": nodes, "range": float(blocks.fuel_range(vs, flows, m_f0 - m_fh)),
            "flight_time": float(blocks.fuel_range([1.0] * n_nodes, flows, m_f0 - m_fh))}


def node_limits(design: Mapping[str, Any], mass: float, speed: float, branch: Branch, P: Parameters = DeSmidt2020,
                *, cap_torque: bool = True, induced_equation: str = "derived", drag_in_lb: bool = False
                ) -> list[tuple[str, float]]:
    """Which D5 limit a cruise node of a closed design cannot meet at ``speed``, as (constraint group suffix,
    amount): ``throttle_limit`` (least throttle over the engine speeds below the redline, minus 1),
    ``generator_torque_limit`` (least excess over TQ_g,max among throttle-feasible speeds), ``motor_*``.
    Empty if the node is feasible. Numeric (Eqs 5/14, 110, 115, 75)."""
    forces, v_i, v_t = blocks.fixed_pitch_trim_numeric(mass, speed, design["disk_area"], branch.n_rotors, P,
                                                       induced_equation=induced_equation, drag_in_lb=drag_in_lb)
    if not math.isfinite(v_t):
        return [("trim", math.inf)]
    c = {k: float(v) for k, v in cruise_point(design, forces, v_i, v_t, speed, design["gear_ratio_II"], branch,
                                              P).items()}
    out: list[tuple[str, float]] = []
    if cap_torque and c["motor_torque"] > design["motor_torque_max"] * (1 + 1e-6):
        out.append(("motor_torque_limit", c["motor_torque"] - design["motor_torque_max"]))
    if c["motor_current"] > P.motor_current_max:
        out.append(("motor_current_limit", c["motor_current"] - P.motor_current_max))
    m = design_match(design)
    om_hi = float(engine.redline_speed(m.engine_displacement, v_max=P.piston_speed_redline,
                                       stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders))
    op = matching.operating_points(m, c["generator_power_required"], np.linspace(1e-3 * om_hi, om_hi, 2000), P)
    beta = np.where(np.isfinite(op["generator_torque"]), op["throttle"], np.inf)
    if not np.any(beta <= 1 + 1e-9):
        out.append(("throttle_limit", float(np.min(beta)) - 1.0))
    elif cap_torque:
        excess = np.where(beta <= 1 + 1e-9, op["generator_torque"] - m.generator_torque, np.inf)
        if np.min(excess) > 0:
            out.append(("generator_torque_limit", float(np.min(excess))))
    return out


def diagnose(design: Mapping[str, Any], payload: float, branch: Branch, P: Parameters = DeSmidt2020,
             options: Options | None = None, speeds: Sequence[float] | None = None) -> list[tuple[str, float]]:
    """Named reasons why the vehicle with these design values cannot fly its mission (numeric, no IPOPT).

    The design closes by the Fig 43 fixed point (generator speed as given, or by the Fig 47 search under the
    ``min_egg`` rule); then the hover fuel (``mission.hover_fuel``) and, at the cruise speed given or, if none,
    at the best of a speed scan, each fuel node's D5 limits (``cruise.{k}.throttle_limit`` etc., by
    :func:`node_limits`). Returns (constraint group name, amount) pairs; empty if a feasible mission exists.
    """
    o = options or Options()
    dv = _design_values(design, payload, branch)
    om = dv["generator_speed"] if o.generator_speed_rule == "free" else None
    d = close_design(dv["fuel_mass"], payload, dv["gear_ratio_I"], dv["gear_ratio_II"], dv["battery_power_fraction"],
                     dv["hover_time"], branch, P, generator_speed=om,
                     search="min_egg" if o.generator_speed_rule == "min_egg" else "start")
    if not d["converged"]:
        return [("hover.engine_sizing" if "engine" in d.get("reason", "") else "closure", math.inf)]
    if d["hover.fuel_burned"] > d["fuel_mass"]:
        return [("mission.hover_fuel", d["hover.fuel_burned"] - d["fuel_mass"])]
    K = o.fuel_nodes
    vs = [design["cruise_speed"]] if design.get("cruise_speed") else list(speeds or np.linspace(5.0, 60.0, 23))
    best: list[tuple[str, float]] | None = None
    for v in vs:
        found = []
        for k in range(K):
            mk = node_mass(d["gross_mass"], d["fuel_mass"], d["hover.fuel_burned"], k, K)
            found += [(f"cruise.{k}.{n}", a) for n, a in node_limits(
                d, mk, float(v), branch, P, cap_torque=o.cap_cruise_motor_torque,
                induced_equation=o.induced_velocity_equation, drag_in_lb=(o.drag_area_mass_unit == "lb"))]
        if not found:
            return []
        if best is None or sum(a for _, a in found) < sum(a for _, a in best):
            best = found
    return best or []


# starting values of the NLP ------------------------------------------------------------------------------
def _design_values(design: Mapping[str, Any], payload: float, branch: Branch) -> dict[str, Any]:
    def get(name: str, default: float | None) -> float | None:
        v = design.get(name)
        return default if v is None or (isinstance(v, float) and math.isnan(v)) else float(v)

    return {"fuel_mass": get("fuel_mass", default_initial("fuel_mass", payload)),
            "gear_ratio_I": get("gear_ratio_I", 2.0) if branch.geared_I else 1.0,
            "gear_ratio_II": get("gear_ratio_II", 0.3) if branch.geared_II else 1.0,
            "battery_power_fraction": get("battery_power_fraction", 0.0), "hover_time": get("hover_time", 0.0),
            "generator_speed": get("generator_speed", None), "cruise_speed": get("cruise_speed", 30.0),
            "first_mass": get(FIRST_MASS, None)}


def _closed_numeric(dv: Mapping[str, Any], payload: float, branch: Branch, P: Parameters) -> dict[str, Any]:
    """The numeric closed design at the design values ``dv`` (:func:`_design_values`; Fig 43 fixed point at
    the given generator speed) or, where none closes, a start that is poor but never missing
    (:func:`_fallback_numeric`). A copy of one computation per (design values, payload, branch, parameters):
    a mission's build asks for it twice (the design block's start and the points' design), a branch's starts
    again."""
    return dict(_closed_of(tuple(sorted(dv.items())), float(payload), branch, P))


@functools.lru_cache(maxsize=256)
def _closed_of(dv_items: tuple[tuple[str, Any], ...], payload: float, branch: Branch, P: Parameters
               ) -> dict[str, Any]:
    dv = dict(dv_items)
    args = (dv["fuel_mass"], payload, dv["gear_ratio_I"], dv["gear_ratio_II"], dv["battery_power_fraction"],
            dv["hover_time"], branch, P)
    d = close_design(*args, generator_speed=dv["generator_speed"], first_mass=dv.get("first_mass"))
    if not d["converged"]:
        d = _fallback_numeric(dv, payload, branch, P)
        carried = payload + dv["fuel_mass"]
        if not d.get("gross_mass", math.nan) > carried:  # a fallback of a smaller vehicle: it must still carry
            d = {**d, "gross_mass": 2.5 * carried + 40.0}  # the payload and the fuel (the rough closure mass)
    return {**d, "gear_ratio_I": d.get("gear_ratio_I", dv["gear_ratio_I"]), "gear_ratio_II": dv["gear_ratio_II"],
            "fuel_mass": dv["fuel_mass"]}


def _fallback_numeric(dv: Mapping[str, Any], payload: float, branch: Branch, P: Parameters) -> dict[str, Any]:
    """A start where no design closes at ``dv`` (a start, not a design). In order: one sizing pass at a rough
    mass relaxing what fails (battery share, hover time, generator speed, then a geared stage I ratio for the
    subsystem: with stage I direct a heavy vehicle may have no engine at any speed); the closed design at a
    smaller payload (a homotopy in payload: the NLP then grows it); the report's own design (Table 7: 400 lb,
    15 lb fuel, 2.0 / 0.3) at the default parameters, which closes by construction. Never raises."""
    m_f = dv["fuel_mass"]
    trials = [(dv["gear_ratio_I"], dv["battery_power_fraction"], dv["hover_time"], dv["generator_speed"]),
              (dv["gear_ratio_I"], 0.0, 0.0, None), (2.0, 0.0, 0.0, None)]
    for n1, gam, th, om in trials:
        for m in (2.5 * (payload + m_f) + 40.0, 4.0 * (payload + m_f) + 80.0):
            d = _sized(m, m_f, payload, n1, dv["gear_ratio_II"], gam, th, branch, P, om, "start")
            if d["feasible"] and math.isfinite(d["mass_sum"]):
                return {**d, "gross_mass": d["mass_sum"], "converged": False, "start": "one sizing pass"}
    for frac in (0.7, 0.45, 0.25, 0.1):
        d = close_design(m_f, frac * payload, dv["gear_ratio_I"], dv["gear_ratio_II"], 0.0, 0.0, branch, P)
        if d["converged"]:
            return {**d, "converged": False, "start": f"closed design at {frac:g} x the payload"}
    ref = Branch(n_rotors=branch.n_rotors)
    d = close_design(15 * units.LB, 400 * units.LB, 2.0, 0.3, 0.0, 0.0, ref, DeSmidt2020)
    return {**d, "converged": False, "start": "the report's design (Table 7) at the default parameters"}


def _point_start(design: Mapping[str, Any], ratio_I: float, mass: float, speed: float, branch: Branch,
                 P: Parameters, o: Options, battery_fraction: float | None = None, refine: bool = True
                 ) -> dict[str, float]:
    """Starting values of one operating point of a numeric design, as :func:`point_block` reads them: the
    numeric trim and running-line point (:func:`cruise_numeric`; ``refine=False``: the best grid point of its
    scan, which serves the range NLP's cruise nodes as well and costs a fraction; a mission's points keep the
    refined point, their NLP is more sensitive to it); where the point cannot be flown, the hover generator
    speed, the Eq 110 torque and the Eq 75 throttle (clipped) instead; plus the scales."""
    c = cruise_numeric(design, mass, speed, branch, P, induced_equation=o.induced_velocity_equation,
                       cap_torque=o.cap_cruise_motor_torque, drag_in_lb=(o.drag_area_mass_unit == "lb"),
                       battery_fraction=battery_fraction, refine=refine)
    if math.isfinite(c.get("tip_speed", math.nan)):
        v_i, v_t, p_g = c["induced_velocity"], c["tip_speed"], c["generator_power_required"]
    else:
        v_i, v_t = 5.0, P.tip_speed_hover
        p_g = 0.6 * design["hover.generator_power"]
    if math.isfinite(c.get("fuel_flow", math.nan)):
        om_g, tq_g, beta = c["generator_speed"], c["generator_torque"], c["throttle"]
    else:  # no feasible running-line point: start at the hover speed, Eq 110 torque, Eq 75 throttle (clipped)
        om_g = max(design["generator_speed"], 1.05 * float(electric_machine.generator_min_speed(
            p_g, copper_coeff=P.generator_copper_coeff)))
        tq_g = float(electric_machine.generator_torque(p_g, om_g, copper_coeff=P.generator_copper_coeff))
        st = matching.stage_one(tq_g, om_g, ratio_I, design["gear_efficiency_I"])
        beta = float(engine.throttle_for_torque(st["engine_torque"], st["engine_speed"], design["engine_displacement"],
                                                **blocks.engine_kwargs(P)))
        beta = min(max(beta, 0.05), 1.9) if math.isfinite(beta) else 0.9
    flow = c.get("fuel_flow", math.nan)
    p_b = c.get("battery_power", 0.0)
    return {"v_i": v_i, "v_t": v_t, "thrust": mass * P.g / branch.n_rotors, "generator_speed": om_g,
            "generator_torque": tq_g, "throttle": beta, "power_scale": max(p_g, 1e3),
            "engine_torque_scale": design["hover.engine_torque"], "motor_torque_scale": design["motor_torque_max"],
            "generator_torque_scale": design["generator_torque_max"],
            "fuel_flow": flow if math.isfinite(flow) and flow > 0 else design["hover.fuel_flow"],
            "battery_power": p_b if math.isfinite(p_b) else 0.0}


def initial_guess(design: Mapping[str, Any], payload: float, branch: Branch, P: Parameters = DeSmidt2020,
                  options: Options | None = None) -> dict[str, float]:
    """Starting values of every NLP unknown (SI, by NLP name) from the numeric fixed point, the numeric node
    trims and the running-line scan of each node, plus ``scale.*`` magnitudes for the build.

    Computed once per (design values, payload, branch, parameters, options) and reused (a copy each call):
    the build and the first solve of a problem ask for the same start."""
    o = options or Options()
    dv = _design_values(design, payload, branch)
    return dict(_guess_of(tuple(dv.items()), float(payload), branch, P, o))


@functools.lru_cache(maxsize=256)
def _guess_of(dv_items: tuple[tuple[str, Any], ...], payload: float, branch: Branch, P: Parameters,
              o: Options) -> dict[str, float]:
    dv = dict(dv_items)
    d = _closed_numeric(dv, payload, branch, P)
    g: dict[str, float] = {
        "gross_mass": d["gross_mass"], "fuel_mass": dv["fuel_mass"], "gear_ratio_I": dv["gear_ratio_I"],
        "gear_ratio_II": dv["gear_ratio_II"], "battery_power_fraction": dv["battery_power_fraction"],
        "hover_time": dv["hover_time"], "generator_speed": d["generator_speed"],
        "hover.generator_torque": d["generator_torque_max"], "engine_displacement": d["engine_displacement"],
        "scale.hover_power": max(d["hover.generator_power"], 1e3), "scale.engine_torque": d["hover.engine_torque"],
        "scale.motor_torque": d["motor_torque_max"], "scale.fuel_flow": d["hover.fuel_flow"],
    }
    K = o.fuel_nodes
    v = dv["cruise_speed"]
    m_fh = min(d["hover.fuel_burned"], 0.99 * dv["fuel_mass"])
    design_num = {**d, "hover.fuel_burned": m_fh}
    variants = {"induced_equation": o.induced_velocity_equation, "cap_torque": o.cap_cruise_motor_torque,
                "drag_in_lb": (o.drag_area_mass_unit == "lb"), "refine": False}
    if d.get("feasible") and not cruise_numeric(design_num, d["gross_mass"] - m_fh, v, branch, P,
                                                **variants)["feasible"]:
        # the start speed cannot be flown: start at the best feasible speed of a coarse scan instead
        scan = [(s, cruise_numeric(design_num, d["gross_mass"] - m_fh, s, branch, P, **variants))
                for s in np.linspace(5.0, 60.0, 12)]
        ok = [(s, s / c["fuel_flow"]) for s, c in scan if c["feasible"]]
        v = max(ok, key=lambda t: t[1])[0] if ok else v
    for k in range(K):
        tag = f"cruise.{k}"
        pg = _point_start(design_num, dv["gear_ratio_I"], node_mass(d["gross_mass"], dv["fuel_mass"], m_fh, k, K), v,
                          branch, P, o, refine=False)
        g[f"{tag}.induced_velocity"], g[f"{tag}.tip_speed"] = pg["v_i"], pg["v_t"]
        g[f"{tag}.generator_speed"], g[f"{tag}.generator_torque"] = pg["generator_speed"], pg["generator_torque"]
        g[f"{tag}.throttle"], g[f"{tag}.cruise_speed"] = pg["throttle"], v
        g[f"scale.{tag}.power"], g[f"scale.{tag}.thrust"] = pg["power_scale"], pg["thrust"]
    g["cruise_speed"] = v
    return g


def default_guess(branch: Branch) -> dict[str, float]:
    """Starting design values when a problem gives none (SI; the generator speed is chosen by
    :func:`matching.start_generator_speed`)."""
    return {"fuel_mass": 15 * units.LB, "gear_ratio_I": 2.0 if branch.geared_I else 1.0,
            "gear_ratio_II": 0.3 if branch.geared_II else 1.0, "battery_power_fraction": 0.0, "hover_time": 0.0,
            "cruise_speed": 30.0, "payload_mass": 400 * units.LB}


def design_guess(branch: Branch, g0: Mapping[str, Any], params: Parameters, options: Options) -> dict[str, Any]:
    """The numeric closed design at starting values (Fig 43 fixed point; a rough design where none closes), with
    the design variables and ``fuel_capacity``: the starting values of mission points (:func:`point_guess`)."""
    g = {**default_guess(branch), **{k: v for k, v in g0.items() if v is not None}}
    dv = _design_values(g, g["payload_mass"], branch)
    d = _closed_numeric(dv, g["payload_mass"], branch, params)
    return {**d, "battery_power_fraction": dv["battery_power_fraction"], "hover_time": dv["hover_time"],
            "fuel_capacity": dv["fuel_mass"]}


def point_guess(design: Mapping[str, Any], mass: float, speed: float, branch: Branch, params: Parameters,
                options: Options) -> dict[str, float]:
    """Starting values of a mission operating point of a numeric design (:func:`design_guess`): trim, running
    line, fuel flow, battery power and a segment-time guess. A point at speed 0 is taken as a hover (battery
    share gamma, as :func:`point_block` in mode 'hover'), any other as cruise (battery off)."""
    hover = speed <= 0.0
    pg = _point_start(design, design["gear_ratio_I"], mass, speed, branch, params, options,
                      design["battery_power_fraction"] if hover else None)
    tank_time = design["fuel_capacity"] / pg["fuel_flow"]
    return {**pg, "time_guess": min(600.0, 0.25 * tank_time) if hover else 0.5 * tank_time,
            "battery_mass": design["battery_mass"]}


def start_point(branch: Branch, design: Mapping[str, float], payload: float, params: Parameters = DeSmidt2020,
                options: Options | None = None) -> dict[str, float]:
    """SI starting values of every NLP unknown at the given design values (numeric fixed point and trims)."""
    g = initial_guess(design, payload, branch, params, options)
    return {k: v for k, v in g.items() if not k.startswith("scale.")}
