"""Hand-written CasADi ``nlpsol`` versions of two shipped problems: the baseline of ``benchmarks/run.py``.

The series hybrid of ``problems/hybrid_400lb.yaml`` (branch 2.0 / 0.3, 15 lb fuel, gamma 0, t_h 0, range over
cruise speed and hover generator speed) and the IC engine of ``problems/ic_engine_400lb.yaml`` (H-type,
15 lb fuel, range over the overall ratio, its stage split and the cruise speed), written flat the way one
would without hybridopt: plain ``ca.SX`` unknowns, the fixed design values and every model parameter as
constants, the payload the only NLP parameter, one ``nlpsol`` (plus one with IPOPT's warm-start options).
No ``NLP`` class, no ``*_block`` function: the physics comes from the pure compositions of
``hybridopt.components`` and the architectures' model modules (which take floats or symbols), the
equations, bounds and scales are written here. The start is hybridopt's numeric start (the same start for
both), computed once at build. ``tests/test_benchmarks.py`` checks that both give hybridopt's optimum.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from hybridopt.architectures import blocks
from hybridopt.architectures.ic_engine import model as icm
from hybridopt.architectures.ic_engine import numeric as icn
from hybridopt.architectures.series_hybrid import model as shm
from hybridopt.architectures.series_hybrid import numeric as shn
from hybridopt.components import electric_machine, engine, rotor, transmission
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.util import units

IPOPT = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "show_eval_warnings": False,
         "calc_lam_p": False, "ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7, "ipopt.max_iter": 500,
         "ipopt.mu_strategy": "adaptive", "ipopt.bound_relax_factor": 0.0, "ipopt.honor_original_bounds": "yes"}
WARM = {**IPOPT, "ipopt.warm_start_init_point": "yes", "ipopt.mu_init": 1e-6, "ipopt.warm_start_bound_push": 1e-9,
        "ipopt.warm_start_mult_bound_push": 1e-9, "ipopt.warm_start_slack_bound_push": 1e-9,
        "ipopt.mu_strategy": "monotone"}
FUEL = 15 * units.LB
PAYLOAD = 400 * units.LB


@dataclass
class Hand:
    """A hand-written NLP: scaled unknowns x, payload parameter p, bounds, start; ``solve`` returns
    (range [m], result dict of nlpsol, success)."""

    cold: Any
    warm: Any
    x0: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    range_scale: float
    names: list[str] = field(default_factory=list)
    stats: dict[str, Any] = field(default_factory=dict)
    call_s: float = 0.0

    def solve(self, payload: float, start: dict[str, Any] | None = None) -> tuple[float, dict[str, Any], bool]:
        """Cold from the build's start (``start`` None) or warm from a previous result dict."""
        args = {"p": payload, "lbx": self.lbx, "ubx": self.ubx, "lbg": self.lbg, "ubg": self.ubg}
        t0 = time.perf_counter()
        if start is None:
            res, solver = self.cold(x0=self.x0, **args), self.cold
        else:
            res, solver = self.warm(x0=start["x"], lam_g0=start["lam_g"], lam_x0=start["lam_x"], **args), self.warm
        self.call_s = time.perf_counter() - t0  # the nlpsol call alone (the rest is this function's overhead)
        self.stats = solver.stats()
        return -float(res["f"]) * self.range_scale, res, bool(self.stats["success"])


class _Vars:
    """Scaled unknowns in declaration order (value = scale * symbol)."""

    def __init__(self) -> None:
        self.sym: list[Any] = []
        self.x0: list[float] = []
        self.lb: list[float] = []
        self.ub: list[float] = []
        self.names: list[str] = []

    def add(self, name: str, init: float, lb: float, ub: float, scale: float | None = None) -> Any:
        s = float(scale if scale is not None else max(abs(init), 1e-12))
        x = ca.SX.sym(name)
        self.sym.append(x)
        self.names.append(name)
        self.x0.append(init / s)
        self.lb.append(lb / s)
        self.ub.append(ub / s)
        return s * x


class _Cons:
    def __init__(self) -> None:
        self.g: list[Any] = []
        self.lb: list[float] = []
        self.ub: list[float] = []

    def eq(self, expr: Any, scale: float) -> None:
        self.g.append(expr / scale)
        self.lb.append(0.0)
        self.ub.append(0.0)

    def ge0(self, expr: Any, scale: float) -> None:
        self.g.append(expr / scale)
        self.lb.append(0.0)
        self.ub.append(math.inf)


def _finish(v: _Vars, c: _Cons, objective: Any, range_scale: float, p: Any) -> Hand:
    nlp = {"x": ca.vertcat(*v.sym), "p": p, "f": -objective / range_scale, "g": ca.vertcat(*c.g)}
    return Hand(ca.nlpsol("hand", "ipopt", nlp, IPOPT), ca.nlpsol("hand_warm", "ipopt", nlp, WARM),
                np.array(v.x0), np.array(v.lb), np.array(v.ub), np.array(c.lb), np.array(c.ub), range_scale, v.names)


def series_hybrid(P: Parameters = DeSmidt2020, payload: float = PAYLOAD) -> Hand:
    """The series hybrid, N_r = 4, stage I 2.0 and stage II 0.3 geared, range over cruise speed and the hover
    generator speed (Eqs 88-118; the same equations as hybridopt's NLP, written out)."""
    br = shm.Branch(n_rotors=4, stage_I="geared", stage_II="geared")
    n1, n2, K = 2.0, 0.3, 5
    gs = shn.initial_guess({"fuel_mass": FUEL, "gear_ratio_I": n1, "gear_ratio_II": n2, "battery_power_fraction": 0.0,
                            "hover_time": 0.0, "cruise_speed": 30.0}, payload, br, P, shm.Options())
    v, c = _Vars(), _Cons()
    m_p = ca.SX.sym("payload")
    kw = blocks.engine_kwargs(P)
    m = v.add("gross_mass", gs["gross_mass"], 1.0, 1e5)
    om_g = v.add("generator_speed", gs["generator_speed"], 1000 * units.RPM, 40000 * units.RPM)
    tq_g = v.add("hover.generator_torque", gs["hover.generator_torque"], 1e-6, 1e5)
    vd = v.add("engine_displacement", gs["engine_displacement"], 1e-6, 0.1)
    # hover sizing point: the engine behind stage I sized at throttle beta_h on its rising branch (Fig 28, D1)
    hov = shm.hover_point(m, n2, 0.0, br, P)
    d = shm.design_point(m, FUEL, m_p, n1, n2, 0.0, 0.0, om_g, tq_g, vd, br, P, hover=hov)
    om_e, tq_e = d["hover.engine_speed"], d["hover.engine_torque"]
    c.eq(engine.sizing_residual(vd, tq_e, om_e, P.throttle_hover, **kw), gs["scale.engine_torque"])
    c.ge0(engine.rising_branch_margin(vd, om_e, P.throttle_hover, v_tq=P.piston_speed_torque,
                                      stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders), 10.0)
    c.eq(m - d["mass_sum"], gs["gross_mass"])
    c.eq(d["residual.generator_power"], gs["scale.hover_power"])
    c.ge0(om_g / (2 * P.generator_copper_coeff) - tq_g, gs["hover.generator_torque"])
    c.ge0(P.motor_current_max - d["hover.motor_current"], 100.0)
    # cruise nodes from full to empty tank (D7), battery off (Eq 108), generator at a free speed (virtual CVT)
    vc = v.add("cruise_speed", gs["cruise_speed"], 1.0, 100.0, scale=30.0)
    speeds, flows = [], []
    for k in range(K):
        t = f"cruise.{k}"
        mk = shm.node_mass(m, FUEL, 0.0, k, K)
        f = blocks.flight_forces(mk, vc, br.n_rotors, P)
        vi = v.add(f"{t}.induced_velocity", gs[f"{t}.induced_velocity"], 1e-3, 200.0)
        vt = v.add(f"{t}.tip_speed", gs[f"{t}.tip_speed"], 1.0, 600.0)
        c.eq(rotor.induced_velocity_residual(vi, f["thrust"], d["disk_area"], vc, f["tilt"], rho=P.rho),
             gs[f"{t}.induced_velocity"] ** 4)
        c.eq(rotor.trim_residual(f["thrust"], vt, P.theta_75, vi, d["disk_area"], vc, f["tilt"], rho=P.rho,
                                 lift_slope=P.lift_slope, solidity=P.solidity), gs[f"scale.{t}.thrust"])
        c.ge0(rotor.trim_branch_margin(vt, vi, vc, f["tilt"], theta_75=P.theta_75), gs[f"{t}.tip_speed"])
        cp = shm.cruise_point(d, f, vi, vt, vc, n2, br, P)
        om = v.add(f"{t}.generator_speed", gs[f"{t}.generator_speed"], 1.0, 1e4)
        tq = v.add(f"{t}.generator_torque", gs[f"{t}.generator_torque"], 1e-6, 1e5)
        beta = v.add(f"{t}.throttle", gs[f"{t}.throttle"], 0.02, 2.0, scale=1.0)
        p_out = electric_machine.generator_output_power(tq, om, copper_coeff=P.generator_copper_coeff)
        c.eq(p_out - cp["generator_power_required"], gs[f"scale.{t}.power"])
        c.ge0(om / (2 * P.generator_copper_coeff) - tq, gs[f"{t}.generator_torque"])
        w_e, q_e = om / n1, n1 * tq / P.gear_efficiency  # Eq 97 with E5, Eq 115
        c.eq(engine.torque(w_e, beta, vd, **kw) - q_e, gs["scale.engine_torque"])
        c.ge0(1.0 - beta, 1.0)
        c.ge0(P.piston_speed_redline - engine.piston_speed(w_e, d["engine_stroke"]), 10.0)
        c.ge0((1 + 1e-6) * d["motor_torque_max"] - cp["motor_torque"], gs["scale.motor_torque"])
        c.ge0(P.motor_current_max - cp["motor_current"], 100.0)
        c.ge0(d["generator_torque_max"] - tq, gs["hover.generator_torque"])
        eta = engine.efficiency(w_e, q_e, vd, v_tq=P.piston_speed_torque, power_density=P.engine_power_density,
                                stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders)
        speeds.append(vc)
        flows.append(engine.fuel_flow(q_e * w_e, eta, lhv=P.fuel_lhv))
    rng = blocks.fuel_range(speeds, flows, FUEL)  # Eq 74, Simpson over the fuel nodes
    return _finish(v, c, rng, shm.OBJECTIVES["range"][1], m_p)


def ic_engine(P: Parameters = DeSmidt2020, payload: float = PAYLOAD) -> Hand:
    """The IC engine, H-type transmission, range over the overall ratio, its three-stage split and the cruise
    speed (Eqs 55-81; the same equations as hybridopt's NLP, written out)."""
    br = icm.Branch(layout="H")
    K = 5
    gs = icn.initial_guess(FUEL, payload, 0.45, 30.0, br, P, icm.Options())
    v, c = _Vars(), _Cons()
    m_p = ca.SX.sym("payload")
    kw = blocks.engine_kwargs(P)
    m_zf = v.add("zero_fuel_mass", gs["zero_fuel_mass"], 1.0, 1e5)
    m = m_zf + FUEL
    n = v.add("overall_ratio", 0.45, 0.2, 1.0, scale=0.5)
    lo, hi = P.stage_ratio_min, P.stage_ratio_max
    n_i = v.add("stage_ratio_I", gs["stage_ratio_I"], lo, hi, scale=1.0)
    n_ii = v.add("stage_ratio_II", gs["stage_ratio_II"], lo, hi, scale=1.0)
    n_iii = v.add("stage_ratio_III", gs["stage_ratio_III"], lo, hi, scale=1.0)
    c.eq(transmission.ratio_split_residual(n, n_i, n_ii, n_iii), 0.5)
    hov = icm.hover_point(m, n, br, P)
    tq_h, om_h = hov["engine_torque"], hov["engine_speed"]
    vd = v.add("engine_displacement", gs["engine_displacement"], 1e-6, 0.1)
    res = engine.sizing_residual(vd, tq_h, om_h, P.throttle_hover, **kw)
    c.eq(res, gs["hover.engine_torque"])
    c.ge0(engine.rising_branch_margin(vd, om_h, P.throttle_hover, v_tq=P.piston_speed_torque,
                                      stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders), 10.0)
    d = icm.design_point(m, FUEL, m_p, n, (n_i, n_ii, n_iii), vd, br, P)
    c.eq(m - d["mass_sum"], gs["gross_mass"])
    # the stable root of the closure (d(mass_sum)/dm <= 1 along the engine sizing), as in Fig 24's iteration
    zs, vs = v.sym[0], v.sym[5]
    f_m = ca.jacobian(d["mass_sum"], zs) / gs["zero_fuel_mass"]
    f_v = ca.jacobian(d["mass_sum"], vs) / gs["engine_displacement"]
    r_m = ca.jacobian(res, zs) / gs["zero_fuel_mass"]
    r_v = ca.jacobian(res, vs) / gs["engine_displacement"]
    c.ge0(r_v * (1 - f_m) + f_v * r_m, gs["hover.engine_torque"] / gs["engine_displacement"])
    vc = v.add("cruise_speed", 30.0, 1.0, 100.0, scale=30.0)
    flows = []
    for k, mk in enumerate(icm.node_masses(m, FUEL, K)):
        t = f"cruise.{k}"
        f = blocks.flight_forces(mk, vc, br.n_rotors, P)
        vi = v.add(f"{t}.induced_velocity", gs[f"{t}.induced_velocity"], 1e-3, 200.0)
        th = v.add(f"{t}.collective", gs[f"{t}.collective"], -0.5, 0.8, scale=0.2)
        c.eq(rotor.induced_velocity_residual(vi, f["thrust"], d["disk_area"], vc, f["tilt"], rho=P.rho),
             gs[f"{t}.induced_velocity"] ** 4)
        c.eq(rotor.trim_residual(f["thrust"], P.tip_speed_hover, th, vi, d["disk_area"], vc, f["tilt"], rho=P.rho,
                                 lift_slope=P.lift_slope, solidity=P.solidity), gs[f"{t}.thrust"])
        cp = icm.cruise_performance(d, f, vi, vc, br, P)
        beta = v.add(f"{t}.throttle", gs[f"{t}.throttle"], 0.02, 2.0, scale=1.0)
        c.eq(engine.torque(cp["engine_speed"], beta, vd, **kw) - cp["engine_torque"], gs["hover.engine_torque"])
        c.ge0(1.0 - beta, 1.0)
        stroke = engine.stroke(vd, stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders)
        c.ge0(P.piston_speed_redline - engine.piston_speed(cp["engine_speed"], stroke), 10.0)
        eta = engine.efficiency(cp["engine_speed"], cp["engine_torque"], vd, v_tq=P.piston_speed_torque,
                                power_density=P.engine_power_density, stroke_bore=P.stroke_bore,
                                n_cylinders=P.n_cylinders)
        flows.append(engine.fuel_flow(cp["engine_torque"] * cp["engine_speed"], eta, lhv=P.fuel_lhv))
    rng = blocks.fuel_range([vc] * K, flows, FUEL)
    return _finish(v, c, rng, icm.OBJECTIVES["range"][1], m_p)

