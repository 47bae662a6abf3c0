"""Building blocks shared by the architectures: parameters as NLP symbols, rotor operating points,
the electric drive chain and the battery discharge, each as a pure composition of components.

Every block has a pure part (``*_performance``: explicit formulas, floats or symbols) used by both the NLP and
the numeric reference procedure, and an NLP part (``*_block``) that declares the block's own unknowns and
equalities in an :class:`~hybridopt.optimizer.nlp.NLP`. Mission segments of later issues instantiate the same blocks.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Any

from hybridopt.architectures.vocabulary import (  # noqa: F401 (options_vocabulary: used as blocks.*)
    DEPRECATED_OPTIONS,
    expression_output,
    options_vocabulary,
)
from hybridopt.architectures.vocabulary import constraint_tuple as _constraint_tuple
from hybridopt.architectures.vocabulary import objective_tuple as _objective_tuple
from hybridopt.components import airframe, atmosphere, battery, electric_machine, esc, gears, rotor
from hybridopt.components.parameters import Parameters
from hybridopt.optimizer.nlp import NLP
from hybridopt.util.quantities import kind_of_unit

Params = Any  # a Parameters instance (floats) or a namespace of CasADi symbols with the same names


def declare_parameters(nlp: NLP, params: Parameters) -> SimpleNamespace:
    """Declare every model parameter as an NLP parameter (so sensitivities to all of them exist), plus the
    air at the design condition (``air_density``, ``engine_lapse``, ``speed_of_sound``) as expressions of the
    parameters ``rho``, ``altitude``, ``temperature_offset`` and ``engine_flat_rating_altitude``: a sweep over
    the altitude or the temperature offset is new parameter values for one built solver."""
    ns = {name: nlp.parameter(name, getattr(params, name), kind=kind_of_unit(params.info(name)["unit"]),
                              doc=params.info(name)["doc"]) for name in params.names()}
    # the pack (issue 25): a cell's share of the pack mass m_c / f_pack and its usable charge Q_c DoD (1, 1: the report)
    ns.update(cell_mass=ns["cell_mass"] / ns["pack_cell_fraction"],
              cell_capacity=ns["cell_capacity"] * ns["usable_depth_of_discharge"])
    return at_condition(SimpleNamespace(**ns))


def at_condition(P: Params, altitude: Any = None, temperature_offset: Any = None,
                 battery_temperature: Any = None, *, vertical: bool = False) -> Any:
    """The parameter set ``P`` (floats or symbols) at a flight condition [m, K, K] (None: ``P``'s own).

    A :class:`Parameters` instance is returned replaced (its condition properties follow; the numeric starts).
    A symbol namespace is copied with the condition attributes recomputed from the rated values:
    ``air_density``, ``engine_lapse``, ``speed_of_sound`` (:func:`atmosphere.flight_condition`) and the cell's
    ``cell_capacity`` / ``cell_resistance`` corrected to ``battery_temperature`` (:func:`battery.capacity_factor`,
    :func:`battery.resistance_factor`; the rated values stay as ``cell_capacity_rated`` /
    ``cell_resistance_rated``). ``vertical`` marks a vertical climb or descent point: its ``speed`` is the
    climb rate (negative: descent; :func:`flight_forces`). The model constants are shared, so a segment flown
    at its own condition differs from the design condition in the air, the cell and the flight path only.
    """
    h = P.altitude if altitude is None else altitude
    dt = P.temperature_offset if temperature_offset is None else temperature_offset
    tb = P.battery_temperature if battery_temperature is None else battery_temperature
    if isinstance(P, Parameters):
        return P.replace(altitude=float(h), temperature_offset=float(dt), battery_temperature=float(tb))
    ns = vars(P)
    q0, r0 = ns.get("cell_capacity_rated", P.cell_capacity), ns.get("cell_resistance_rated", P.cell_resistance)
    kw = {"reference": P.cell_reference_temperature}
    cell = {"cell_capacity_rated": q0, "cell_resistance_rated": r0,
            "cell_capacity": q0 * battery.capacity_factor(tb, coeff=P.cell_capacity_temperature_coeff, **kw),
            "cell_resistance": r0 * battery.resistance_factor(tb, coeff=P.cell_resistance_temperature_coeff, **kw)}
    air = atmosphere.flight_condition(P.rho, h, dt, P.engine_flat_rating_altitude)
    return SimpleNamespace(**{**ns, "altitude": h, "temperature_offset": dt, "battery_temperature": tb, **air,
                              **cell, "vertical_flight": vertical})


def gear_constant(P: Params) -> Any:
    """rho_g pi kappa [kg/(N m)] from the parameter set (Eq 37, E7), symbolic-safe."""
    return gears.gear_mass_constant(density=P.gear_density, modulus=P.gear_modulus, poisson=P.gear_poisson,
                                    contact_strength=P.gear_contact_strength * P.gear_strength_modifier,
                                    pressure_angle=P.pressure_angle, service_factor=P.gear_service_factor)


# rotor --------------------------------------------------------------------------------------------------
def hover_rotor(mass: Any, n_rotors: int, P: Params) -> dict[str, Any]:
    """Rotor sized at hover (Sec 2.1.3, Eqs 16-20): area, radius, hover speed, torque, power and mass."""
    area = rotor.hover_disk_area(mass, n_rotors, P.tip_speed_hover, theta_75=P.theta_75, g=P.g, rho=P.air_density,
                                 lift_slope=P.lift_slope, solidity=P.solidity)
    radius = rotor.radius_from_area(area)
    omega = P.tip_speed_hover / radius
    tq = rotor.hover_torque(mass, n_rotors, radius, P.tip_speed_hover, g=P.g, rho=P.air_density, solidity=P.solidity,
                            cd0=P.cd0)
    return {"disk_area": area, "rotor_radius": radius, "rotor_speed": omega, "rotor_torque": tq,
            "rotor_power": tq * omega, "thrust": mass * P.g / n_rotors,
            "rotor_mass": rotor.mass(radius, p1=P.rotor_mass_p1, p2=P.rotor_mass_p2, p3=P.rotor_mass_p3)}


def is_vertical(P: Params) -> bool:
    """Whether ``P`` is the condition of a vertical climb/descent point (:func:`at_condition`)."""
    return bool(vars(P).get("vertical_flight", False)) if isinstance(P, SimpleNamespace) else False


def flight_forces(mass: Any, speed: Any, n_rotors: int, P: Params, *, drag_in_lb: bool = False
                  ) -> dict[str, Any]:
    """Trim forces of level flight (Eqs 2-3): thrust per rotor, tilt and drag.

    At a vertical point (:func:`is_vertical`; ``speed`` the climb rate V_c, negative in descent) the disk
    faces the axial flow (tilt pi/2: V sin(tilt) = V_c, V cos(tilt) = 0 in Eqs 4-12) and the thrust carries
    the weight plus the vertical drag D_v = 1/2 rho V_c |V_c| f (Eq 3's f; upward in descent); ``drag`` is
    then N T, so that Eq 12's parasite term D v/N is the climb power T V_c.
    """
    if is_vertical(P):
        f = airframe.drag_area(mass, coeff=P.drag_area_coeff, mass_in_lb=drag_in_lb)
        thrust = (mass * P.g + 0.5 * P.air_density * speed * abs(speed) * f) / n_rotors
        return {"thrust": thrust, "tilt": math.pi / 2 + 0 * thrust, "drag": n_rotors * thrust}
    thrust, alpha, drag = airframe.trim(mass, speed, n_rotors, g=P.g, rho=P.air_density, coeff=P.drag_area_coeff,
                                        mass_in_lb=drag_in_lb)
    return {"thrust": thrust, "tilt": alpha, "drag": drag}


def momentum_residual(v_i: Any, f: Mapping[str, Any], area: Any, speed: Any, P: Params, induced_equation: str
                      ) -> Any:
    """The induced-velocity equality of a point [m^4/s^4]: Eq 5 (E1), which at a vertical climb point is axial
    momentum theory v_i (v_i + V_c) = v_h^2; at a vertical descent (V_c < 0) the measured curve
    (:func:`rotor.descent_induced_velocity`) posed as (v_i - v_fit) v_i^3."""
    if is_vertical(P) and isinstance(speed, int | float) and speed < 0:
        fit = rotor.descent_induced_velocity(f["thrust"], area, speed, rho=P.air_density)
        return (v_i - fit) * v_i**3
    return rotor.induced_velocity_residual(v_i, f["thrust"], area, speed, f["tilt"], rho=P.air_density,
                                           equation=induced_equation)


def rotor_performance(forces: dict[str, Any], v_i: Any, tip_speed: Any, area: Any, radius: Any, speed: Any,
                      n_rotors: int, P: Params) -> dict[str, Any]:
    """Rotor power, speed and torque at a trimmed point (Eqs 7, 12-13)."""
    p_r = rotor.power(forces["thrust"], v_i, tip_speed, area, speed, forces["tilt"], forces["drag"], n_rotors,
                      rho=P.air_density, solidity=P.solidity, cd0=P.cd0, mu_coeff=P.profile_mu_coeff)
    omega = tip_speed / radius
    return {"rotor_power": p_r, "rotor_speed": omega, "rotor_torque": p_r / omega, "tip_speed": tip_speed,
            "induced_velocity": v_i, "advance_ratio": rotor.advance_ratio(tip_speed, speed, forces["tilt"])}


def fixed_pitch_trim_numeric(mass: float, speed: float, area: float, n_rotors: int, P: Parameters, *,
                             induced_equation: str = "derived", drag_in_lb: bool = False
                             ) -> tuple[dict[str, float], float, float]:
    """Numeric trim of a fixed-pitch rotor (Eqs 5 and 14 solved): (forces, v_i, v_t)."""
    f = flight_forces(mass, speed, n_rotors, P, drag_in_lb=drag_in_lb)
    v_i = rotor.induced_velocity(f["thrust"], area, speed, f["tilt"], rho=P.air_density, equation=induced_equation)
    v_t = rotor.fixed_pitch_tip_speed(f["thrust"], v_i, area, speed, f["tilt"], theta_75=P.theta_75, rho=P.air_density,
                                      lift_slope=P.lift_slope, solidity=P.solidity)
    return f, v_i, v_t


def fixed_pitch_trim_block(nlp: NLP, tag: str, mass: Any, speed: Any, area: Any, n_rotors: int, P: Params,
                           guess: dict[str, float], *, induced_equation: str = "derived",
                           drag_in_lb: bool = False, limits: bool = False) -> dict[str, Any]:
    """Trim unknowns and equalities of a variable-RPM, fixed-pitch rotor at one flight condition.

    Unknowns ``{tag}.induced_velocity`` and ``{tag}.tip_speed``; equalities ``{tag}.momentum`` (Eq 5, E1)
    and ``{tag}.trim`` (Eqs 10/11 equated, E2/E3); the branch condition ``{tag}.trim_branch``.
    ``drag_in_lb`` is variant V6 (Eq 3 evaluated with the mass in lb).
    """
    f = flight_forces(mass, speed, n_rotors, P, drag_in_lb=drag_in_lb)
    v_i = nlp.variable(f"{tag}.induced_velocity", guess["v_i"], lb=1e-3, ub=200.0, kind="speed",
                       doc="rotor induced velocity")
    v_t = nlp.variable(f"{tag}.tip_speed", guess["v_t"], lb=1.0, ub=600.0, kind="tip_speed", doc="blade tip speed")
    nlp.equal(f"{tag}.momentum", momentum_residual(v_i, f, area, speed, P, induced_equation),
              scale=guess["v_i"] ** 4, doc="momentum theory (Eq 5 with E1; axial at a vertical point)")
    nlp.equal(f"{tag}.trim", rotor.trim_residual(f["thrust"], v_t, P.theta_75, v_i, area, speed, f["tilt"],
                                                 rho=P.air_density, lift_slope=P.lift_slope, solidity=P.solidity),
              scale=guess["thrust"], doc="blade-element thrust = required thrust (Eqs 10/11/14)")
    nlp.bound(f"{tag}.trim_branch", rotor.trim_branch_margin(v_t, v_i, speed, f["tilt"], theta_75=P.theta_75),
              lb=0.0, scale=guess["v_t"], doc="physical (hover-continuous) root of Eq 14")
    lim = rotor_limits_block(nlp, tag, f["thrust"], area, v_t, speed, f["tilt"], P, limits)
    return {**f, "induced_velocity": v_i, "tip_speed": v_t, **lim}


def rotor_limits_block(nlp: NLP, tag: str, thrust: Any, area: Any, tip_speed: Any, speed: Any, tilt: Any,
                       P: Params, pose: bool = True) -> dict[str, Any]:
    """Rotor operating limits at one point, at its flight condition: the advancing-tip Mach number
    ``{tag}.tip_mach_limit`` (M_at <= ``tip_mach_max``, with the condition's speed of sound) and the blade
    loading ``{tag}.blade_loading_limit`` (C_T/sigma <= ``blade_loading_max``). The defaults are far from every
    point of the report's problems (the report poses neither). ``pose`` False returns the two values without
    posing the rows (``options.rotor_limits``: a problem without ``conditions`` keeps the report's NLP row for
    row, so even its infeasible solves end where they did)."""
    mach = rotor.advancing_tip_mach(tip_speed, speed, tilt, P.speed_of_sound)
    ct_s = rotor.blade_loading(thrust, area, tip_speed, rho=P.air_density, solidity=P.solidity)
    if pose:
        nlp.bound(f"{tag}.tip_mach_limit", P.tip_mach_max - mach, lb=0.0, scale=1.0,
                  doc="advancing-tip Mach number <= tip_mach_max")
        nlp.bound(f"{tag}.blade_loading_limit", P.blade_loading_max - ct_s, lb=0.0, scale=0.1,
                  doc="blade loading C_T/sigma <= blade_loading_max")
    return {"advancing_tip_mach": mach, "blade_loading": ct_s}


def design_hover_limits(nlp: NLP, d: Mapping[str, Any], P: Params, pose: bool) -> None:
    """The rotor limits at the hover sizing point (tip speed ``tip_speed_hover``, at the design condition), with
    their values as outputs ``hover.advancing_tip_mach`` and ``hover.blade_loading``."""
    lim = rotor_limits_block(nlp, "hover", d["hover.thrust"], d["disk_area"], P.tip_speed_hover, 0.0, 0.0, P, pose)
    for k, v in lim.items():
        nlp.output(f"hover.{k}", v + 0 * d["disk_area"], "dimensionless")


# electric drive -----------------------------------------------------------------------------------------
def electric_drive(rotor_torque: Any, rotor_speed: Any, ratio: Any, gear_efficiency: Any, n_rotors: int,
                   P: Params) -> dict[str, Any]:
    """Motor, gearbox and ESC power chain of an electric rotor drive (Eqs 21-31, 49-51, 102)."""
    tq_m = gears.input_torque(rotor_torque, ratio, gear_efficiency)
    om_m = rotor_speed / ratio
    p_in = electric_machine.motor_input_power(tq_m, om_m, copper_coeff=P.motor_copper_coeff)
    p_out = esc.output_power(p_in, n_rotors)
    return {"motor_torque": tq_m, "motor_speed": om_m, "motor_input_power": p_in,
            "motor_efficiency": tq_m * om_m / p_in, "esc_output_power": p_out,
            "esc_input_power": esc.input_power(p_out, efficiency=P.esc_efficiency)}


def electric_drive_sizing(motor_torque_max: Any, motor_speed: Any, ratio: Any, geared: bool,
                          esc_output_power: Any, P: Params) -> dict[str, Any]:
    """Masses of the hover-sized electric drive: motor (Eq 23) with its K_v/K_m (Eqs 22/24) and hover
    electrics, the motor/rotor gearbox (Eq 37/100, exactly 0 for direct drive) and the ESC (Eq 52)."""
    m_m = electric_machine.mass(motor_torque_max, coeff=P.machine_mass_coeff, exponent=P.machine_mass_exp)
    k_m = electric_machine.torque_constant(m_m, b_k=P.machine_kv_coeff)
    elec = motor_electrics(motor_torque_max, motor_speed, k_m, P)
    m_gb = gears.stage_mass(motor_torque_max, ratio, k_gear=gear_constant(P)) if geared else 0.0 * m_m
    return {"motor_mass": m_m, "motor_torque_constant": k_m, "motor_current": elec["motor_current"],
            "motor_voltage": elec["motor_voltage"], "gearbox_mass": m_gb,
            "esc_mass": esc.mass(esc_output_power, slope=P.esc_mass_slope, offset=P.esc_mass_offset)}


def motor_electrics(motor_torque: Any, motor_speed: Any, torque_constant: Any, P: Params) -> dict[str, Any]:
    """Motor current and terminal voltage (Eq 21; R_m = a_m K_m^2, E6)."""
    i = electric_machine.current(motor_torque, torque_constant)
    r = electric_machine.resistance(torque_constant, copper_coeff=P.motor_copper_coeff)
    return {"motor_current": i, "motor_voltage": electric_machine.motor_voltage(i, motor_speed, torque_constant, r)}


def motor_limits_block(nlp: NLP, tag: str, motor_torque: Any, motor_current: Any, torque_max: Any,
                       P: Params, torque_scale: float, cap_torque: bool = True) -> None:
    """Operating limits of the hover-sized motors at another point (MODEL_NOTES D5; V7 drops the torque cap).

    The cap carries a relative tolerance of 1e-6 (far below any model accuracy): a mission hover at the design
    mass reproduces the sizing point exactly, and an exactly-tight copy of the sizing condition would make the
    constraint Jacobian rank-deficient (non-unique multipliers, wrong sensitivities, slow IPOPT).
    """
    if cap_torque:
        nlp.bound(f"{tag}.motor_torque_limit", (1 + 1e-6) * torque_max - motor_torque, lb=0.0, scale=torque_scale,
                  doc="motor torque <= its hover-sized maximum (D5)")
    nlp.bound(f"{tag}.motor_current_limit", P.motor_current_max - motor_current, lb=0.0, scale=100.0,
              doc="motor current <= i_m,max (Table 2)")


# battery ------------------------------------------------------------------------------------------------
def battery_block(nlp: NLP, tag: str, power: Any, battery_mass: Any, P: Params, guess_current: float,
                  *, c_rate_limit: bool = True, min_current: float = 1e-6) -> dict[str, Any]:
    """Constant-power discharge of the battery at one operating point (Eqs 41-48 per cell, D6/E4/E11).

    Unknown ``{tag}.cell_current`` (>= ``min_current``); equality ``{tag}.battery`` (Eq 41 per cell);
    bounds: lower root and ``{tag}.c_rate`` (C_rate <= C_rate,max, Eq 48). Returns the discharge time
    t_d = Q_c/i_c and C-rate. ``min_current`` 0 is for a power that may be exactly 0 (a mission point of a
    hybrid without battery): the C-rate is then posed as 3600 i_c/Q_c (Eq 47 with t_d = Q_c/i_c), finite at
    i_c = 0.
    """
    i_c = nlp.variable(f"{tag}.cell_current", guess_current, lb=min_current, kind="current",
                       doc="current of one cell")
    p_cell = power * P.cell_mass / battery_mass
    nlp.equal(f"{tag}.battery", battery.cell_power_residual(i_c, p_cell, cell_voltage=P.cell_voltage,
                                                            cell_resistance=P.cell_resistance),
              scale=3.7 * max(guess_current, 1.0), doc="cell power = U_c i_c - R_c i_c^2 (Eq 41)")
    nlp.bound(f"{tag}.battery_root", P.cell_voltage / (2 * P.cell_resistance) - i_c, lb=0.0,
              scale=100.0, doc="lower current root (E11); power below U^2/(4R) (Eq 42)")
    t_d = P.cell_capacity / i_c
    rate = battery.c_rate(t_d) if min_current > 0 else 3600.0 * i_c / P.cell_capacity
    if c_rate_limit:
        nlp.bound(f"{tag}.c_rate", P.c_rate_max - rate, lb=0.0, scale=10.0, doc="C-rate <= 10 (Eq 48, E4)")
    return {"discharge_time": t_d, "c_rate": rate, "cell_current": i_c}


# constant-speed, collective-pitch rotor (IC engine) ----------------------------------------------------------
def collective_trim_numeric(mass: float, speed: float, area: float, tip_speed: float, n_rotors: int,
                            P: Parameters, *, induced_equation: str = "derived", drag_in_lb: bool = False
                            ) -> tuple[dict[str, float], float, float]:
    """Numeric trim of a constant-tip-speed rotor (Eq 5 root, Eq 56 solved): (forces, v_i, theta_75)."""
    f = flight_forces(mass, speed, n_rotors, P, drag_in_lb=drag_in_lb)
    v_i = rotor.induced_velocity(f["thrust"], area, speed, f["tilt"], rho=P.air_density, equation=induced_equation)
    theta = rotor.collective_pitch(f["thrust"], v_i, tip_speed, area, speed, f["tilt"], rho=P.air_density,
                                   lift_slope=P.lift_slope, solidity=P.solidity)
    return f, v_i, float(theta)


def collective_trim_block(nlp: NLP, tag: str, mass: Any, speed: Any, area: Any, tip_speed: Any, n_rotors: int,
                          P: Params, guess: dict[str, float], *, induced_equation: str = "derived",
                          drag_in_lb: bool = False, limits: bool = False) -> dict[str, Any]:
    """Trim unknowns and equalities of a constant-speed, collective-pitch rotor at one flight condition.

    Unknowns ``{tag}.induced_velocity`` and ``{tag}.collective``; equalities ``{tag}.momentum`` (Eq 5, E1)
    and ``{tag}.trim`` (Eq 56 posed as blade-element thrust = required thrust, E2).
    """
    f = flight_forces(mass, speed, n_rotors, P, drag_in_lb=drag_in_lb)
    v_i = nlp.variable(f"{tag}.induced_velocity", guess["v_i"], lb=1e-3, ub=200.0, kind="speed",
                       doc="rotor induced velocity")
    theta = nlp.variable(f"{tag}.collective", guess["theta"], scale=0.2, lb=-0.5, ub=0.8, kind="angle",
                         doc="blade collective pitch theta_75")
    nlp.equal(f"{tag}.momentum", momentum_residual(v_i, f, area, speed, P, induced_equation),
              scale=guess["v_i"] ** 4, doc="momentum theory (Eq 5 with E1; axial at a vertical point)")
    nlp.equal(f"{tag}.trim", rotor.trim_residual(f["thrust"], tip_speed, theta, v_i, area, speed, f["tilt"],
                                                 rho=P.air_density, lift_slope=P.lift_slope, solidity=P.solidity),
              scale=guess["thrust"], doc="blade-element thrust = required thrust (Eqs 10/11/56)")
    lim = rotor_limits_block(nlp, tag, f["thrust"], area, tip_speed, speed, f["tilt"], P, limits)
    return {**f, "induced_velocity": v_i, "collective": theta, "tip_speed": tip_speed, **lim}


# piston engine ----------------------------------------------------------------------------------------------
def engine_kwargs(P: Params) -> dict[str, Any]:
    """The engine-map constants of the parameter set at its flight condition, as keyword arguments of the torque
    map of :mod:`components.engine` (the power density lapsed by ``P.engine_lapse``)."""
    # the full-throttle lapse scales the map's power (torque) at the flight condition; the efficiency map keeps
    # the rated P_e,max (fuel per unit power unchanged, as the issue asks: no documented altitude model of it)
    return {"v_tq": P.piston_speed_torque, "v_p": P.piston_speed_power,
            "power_density": P.engine_power_density * P.engine_lapse,
            "stroke_bore": P.stroke_bore, "n_cylinders": P.n_cylinders}


def engine_sizing_block(nlp: NLP, torque: Any, omega: Any, P: Params, guess_displacement: float,
                        torque_scale: float) -> dict[str, Any]:
    """The engine sized at the hover point (Fig 28 as NLP equalities, MODEL_NOTES D1).

    Unknown ``engine_displacement``; equality ``hover.engine_sizing`` (map torque at throttle beta_h =
    required torque, Eq 67) and inequality ``hover.engine_rising_branch`` (the smaller, rising-branch engine).
    """
    from hybridopt.components import engine

    kw = engine_kwargs(P)
    v = nlp.variable("engine_displacement", guess_displacement, lb=1e-6, ub=0.1, kind="volume",
                     doc="engine displacement V_disp")
    nlp.equal("hover.engine_sizing", engine.sizing_residual(v, torque, omega, P.throttle_hover, **kw),
              scale=torque_scale, doc="engine delivers the hover torque at throttle beta_h (Eq 67, Fig 28)")
    nlp.bound("hover.engine_rising_branch",
              engine.rising_branch_margin(v, omega, P.throttle_hover, v_tq=P.piston_speed_torque,
                                          stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders),
              lb=0.0, scale=10.0, doc="smaller engine: map torque rising with displacement (D1)")
    return {"engine_displacement": v,
            "engine_mass": engine.engine_mass(v, mass_density=P.engine_mass_density * P.engine_installation_factor),
            "engine_max_power": engine.max_power(v, power_density=P.engine_power_density),
            "engine_stroke": engine.stroke(v, stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders)}


def engine_point_block(nlp: NLP, tag: str, torque: Any, omega: Any, displacement: Any, P: Params,
                       guess_throttle: float, torque_scale: float) -> dict[str, Any]:
    """A sized engine at an operating point: throttle, efficiency and fuel flow (Eqs 62-75, D2/D3/D5).

    Unknown ``{tag}.throttle``; equality ``{tag}.engine_torque`` (Eq 67: the map gives the required torque;
    its unique positive root is Eq 75); inequalities ``{tag}.throttle_limit`` (beta <= 1) and
    ``{tag}.engine_redline`` (mean piston speed <= v_max).
    """
    from hybridopt.components import engine

    kw = engine_kwargs(P)
    beta = nlp.variable(f"{tag}.throttle", guess_throttle, scale=1.0, lb=0.02, ub=2.0, kind="dimensionless",
                        doc="engine throttle beta")
    nlp.equal(f"{tag}.engine_torque", engine.torque(omega, beta, displacement, **kw) - torque,
              scale=torque_scale, doc="engine map torque = required torque (Eq 67/75)")
    nlp.bound(f"{tag}.throttle_limit", 1.0 - beta, lb=0.0, scale=1.0, doc="throttle <= 1 (WOT, D5)")
    s = engine.stroke(displacement, stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders)
    v_pst = engine.piston_speed(omega, s)
    nlp.bound(f"{tag}.engine_redline", P.piston_speed_redline - v_pst, lb=0.0, scale=10.0,
              doc="mean piston speed <= redline v_max")
    eta = engine.efficiency(omega, torque, displacement, v_tq=P.piston_speed_torque,
                            power_density=P.engine_power_density, stroke_bore=P.stroke_bore,
                            n_cylinders=P.n_cylinders)
    p_e = torque * omega
    return {"throttle": beta, "engine_efficiency": eta, "engine_power": p_e, "engine_speed": omega,
            "engine_torque": torque, "piston_speed": v_pst,
            "fuel_flow": engine.fuel_flow(p_e, eta, lhv=P.fuel_lhv)}


def fuel_range(speeds: list[Any], fuel_flows: list[Any], fuel_burned: Any) -> Any:
    """Range [m] = integral of v/mdot over the fuel burned (Eq 74, MODEL_NOTES D7), on equally spaced nodes.

    ``speeds`` [m/s] and ``fuel_flows`` [kg/s] at K >= 2 nodes spanning the fuel burned [kg] from the first
    to the last node; composite Simpson for odd K, trapezoid otherwise.
    """
    k = len(speeds)
    if k < 2 or len(fuel_flows) != k:
        raise ValueError("need at least two nodes with a speed and a fuel flow each")
    f = [v / q for v, q in zip(speeds, fuel_flows, strict=True)]
    h = fuel_burned / (k - 1)
    if k % 2 == 1 and k >= 3:
        w = [1.0] + [4.0 if i % 2 else 2.0 for i in range(1, k - 1)] + [1.0]
        return h / 3 * sum(wi * fi for wi, fi in zip(w, f, strict=True))
    return h * (sum(f) - 0.5 * (f[0] + f[-1]))


# options ----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BaseOptions:
    """What every architecture's build takes: the objective, extra constraints, the custom (Python API)
    objective and constraints, epsilon constraints (Pareto fronts) and the variants all share (V1/V8, V6).
    Each architecture subclasses it with its own variants; instances are hashable (the solver-cache key)."""

    objective: str | tuple[str, str] = "range"
    constraints: tuple[tuple[str, str, float], ...] = ()  # (output name, ">=" | "<=" | "==", SI value)
    # the variants carry their problem-file names (variants.<key>); the old Python names still work,
    # with a DeprecationWarning (see options_vocabulary)
    induced_velocity_equation: str = "derived"  # V1: "as_printed"; V8: "total_inflow"
    drag_area_mass_unit: str = "kg"  # V6: "lb"
    rotor_limits: bool = False  # pose the tip-Mach and blade-loading rows (blocks.rotor_limits_block)
    custom_objective: Callable[[Mapping[str, Any]], Any] | None = field(default=None, compare=False)
    custom_scale: float = 1.0  # typical magnitude of the custom objective (SI), for scaling
    epsilon: tuple[tuple[str, str], ...] = ()  # (quantity, ">=" | "<="): bounds set per solve (Pareto fronts)
    custom_constraints: tuple[tuple[str, Callable[[Mapping[str, Any]], Any], float, float], ...] = field(
        default=(), compare=False)

    def __post_init__(self) -> None:
        # the user-input forms of the Python API: constraints as problem-file strings ("range >= 500 mi",
        # units checked) and the objective as {"maximize" | "minimize": quantity or expression}
        cons = tuple(_constraint_tuple(c) for c in self.constraints)
        object.__setattr__(self, "constraints", cons)
        if isinstance(self.objective, Mapping):
            object.__setattr__(self, "objective", _objective_tuple(self.objective))
        if self.drag_area_mass_unit not in ("kg", "lb"):
            raise ValueError(f"drag_area_mass_unit must be 'kg' or 'lb', got {self.drag_area_mass_unit!r}")

    @property
    def needs_cruise(self) -> bool:
        """Whether the objective or a constraint involves forward flight (else the cruise block is left out)."""
        names = [self.objective if isinstance(self.objective, str) else self.objective[0]]
        names += [c[0] for c in self.constraints]
        # an expression (range / gross_mass) needs cruise if any name in it does
        names = [n for text in names for n in re.findall(r"[A-Za-z_][A-Za-z0-9_.]*", text)]
        return (self.custom_objective is not None or bool(self.custom_constraints)
                or any(n == "range" or n.startswith("cruise") for n in names))


def variant_values(variants_table: Mapping[str, Sequence[Any]], given: Mapping[str, Any] | None) -> dict[str, Any]:
    """Problem-file variants completed with each switch's default (the first allowed value)."""
    return {k: vals[0] for k, vals in variants_table.items()} | dict(given or {})


def objective_spec(objective: str, sense: str | None, objectives: Mapping[str, tuple[str, float]]
                   ) -> tuple[str, str]:
    """(name, sense) of an objective, the sense defaulting to the named objective's own."""
    return objective, sense or objectives.get(objective, ("max",))[0]


# objective and constraints ----------------------------------------------------------------------------------
def epsilon_parameter(name: str) -> str:
    """Name of the NLP parameter holding the epsilon-constraint bound on quantity ``name``."""
    return f"epsilon.{name}"


def objective_and_constraints(nlp: NLP, options: Any, objectives: Mapping[str, tuple[str, float]],
                              kind_of: Callable[[str], str]) -> None:
    """Objective by name (or a custom function of the named quantities) and the problem's extra constraints.

    ``options`` provides ``objective`` (name or (name, sense)), ``constraints`` ((name, op, SI value), ...),
    ``custom_objective``/``custom_scale``/``custom_constraints`` and ``epsilon`` ((name, ">=" | "<="), ...):
    epsilon constraints whose bound is an NLP parameter ``epsilon.<name>``, so that a Pareto front is a sweep
    of parameter values on one built solver.
    """
    q = {k: nlp[k] for k in nlp.outputs}
    if "payload_mass" in nlp:
        q.setdefault("payload_mass", nlp["payload_mass"])
    if options.custom_objective is not None:
        sense = options.objective[1] if isinstance(options.objective, tuple) else "max"
        nlp.set_objective(options.custom_objective(q), sense=sense, scale=options.custom_scale, name="custom")
    else:
        name, sense = (options.objective, None) if isinstance(options.objective, str) else options.objective
        expression_output(nlp, name, q)
        if name not in nlp.outputs:
            raise KeyError(f"unknown objective {name!r}; allowed: {sorted(nlp.outputs)}")
        default_sense, scale = objectives.get(name, ("max", 1.0))
        nlp.set_objective(nlp[name], sense=sense or default_sense, scale=scale, name=name, kind=kind_of(name))
    for name, op, value in options.constraints:
        expression_output(nlp, name, q)
        if name not in nlp.outputs:
            raise KeyError(f"unknown quantity {name!r} in a constraint; allowed: {sorted(nlp.outputs)}")
        scale = max(abs(value), 1e-6)
        label = f"user: {name} {op} {value:g}"
        if op == ">=":
            nlp.bound(label, nlp[name], lb=value, scale=scale)
        elif op == "<=":
            nlp.bound(label, nlp[name], ub=value, scale=scale)
        elif op == "==":
            nlp.equal(label, nlp[name] - value, scale=scale)
        else:
            raise ValueError(f"constraint operator must be >=, <= or ==, got {op!r}")
    for label, fun, lb, ub in options.custom_constraints:
        nlp.bound(f"user: {label}", fun(q), lb=lb, ub=ub,
                  scale=max(abs(lb) if math.isfinite(lb) else 1.0, abs(ub) if math.isfinite(ub) else 1.0))
    for name, op in options.epsilon:
        if name not in nlp.outputs:
            raise KeyError(f"unknown quantity {name!r} for an epsilon constraint; allowed: {sorted(nlp.outputs)}")
        scale = objectives.get(name, ("max", 1.0))[1]
        eps = nlp.parameter(epsilon_parameter(name), -1e30 if op == ">=" else 1e30, kind=kind_of(name),
                            doc=f"epsilon bound: {name} {op} epsilon")
        margin = nlp[name] - eps if op == ">=" else eps - nlp[name]
        nlp.bound(f"epsilon: {name} {op} bound", margin, lb=0.0, scale=scale)
