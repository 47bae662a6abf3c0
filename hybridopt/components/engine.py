"""Four-stroke piston engine: geometry, torque map, throttle, efficiency, sizing (ARL-CR-0850 Sec 3.1.4).

The model (Eqs 57-75) is the polynomial BMEP engine of the report: the WOT mean effective pressure is a
quadratic in mean piston speed (Eq 57), which gives maximum torque at ``v_pst = v_TQ`` and maximum power
``P_e,max`` at ``v_pst = v_P = 2 v_TQ`` (Eqs 65, 68). ``v_P`` is therefore not a free parameter: the printed
Eqs 64/67 carry it symbolically, but Eq 60 (used for the efficiency) assumes ``v_P = 2 v_TQ``; keep the
default unless you mean to break that consistency. Engine size enters through the displacement ``V_disp``
alone (Eqs 61, 69, 70). Partial throttle follows MODEL_NOTES D3, efficiency D2, sizing D1.

Every symbolic-capable function takes floats, numpy arrays and CasADi SX/MX. :func:`size_displacement` is
numeric only (bisection, the report's Fig 28).

Misprints found
---------------
None new in Secs 3.1.4/3.1.6 (besides MODEL_NOTES E8 for the Table 5 values). Checked algebraically:

- Eq 64 and Eq 67 (at beta = 1) differ only by negating both numerator and denominator, so they are the same
  curve for any ``v_P``; with ``v_P = 2 v_TQ`` the denominators are -4 v_TQ^2 (64) and +4 v_TQ^2 (67), and
  ``TQ = P S (4 pi^2 v_TQ^2 + 2 pi S Omega v_TQ - S^2 Omega^2) / (8 pi^3 v_TQ^3)``: positive, maximal at
  ``v_pst = v_TQ`` and equal to ``p_cyl,max V_disp/(4 pi)`` with Eq 60 there.
- Eq 66 applied to Eq 64 gives Eq 67 exactly (D3).
- Eq 75 is exactly the positive root of Eq 67 solved for beta: Eq 67 times beta is a quadratic in beta whose
  root product is ``-S^2 Omega^2/(4 pi^2 v_TQ^2) < 0``, so the "+" root is the only positive one. The
  printed line break ("... +") joins the two halves of that single root.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util.elementary import Scalar, power, sqrt

# Map torque rises with displacement at fixed (Omega, beta) only while v_pst/beta < 8/3 v_TQ (D1): with
# P ~ V ~ S^3, Eq 67 is TQ ~ S^4 (4 v_TQ^2 beta + 2 u v_TQ - u^2/beta), u = S Omega/pi; dTQ/dS = 0 gives
# 3 w^2 - 5 w v_TQ - 8 v_TQ^2 = 0 for w = u/beta, i.e. w = 8/3 v_TQ (16 m/s for v_TQ = 6 m/s).
RISING_BRANCH_RATIO = 8.0 / 3.0


# --- geometry and size fits --------------------------------------------------------------------------------


def max_power(displacement: Scalar, *, power_density: float = _P.engine_power_density) -> Scalar:
    """Maximum (WOT) engine power P_e,max [W] of a displacement [m^3] (Eq 69: 86.7 hp/L).

    displacement V_disp [m^3], power_density [W/m^3].
    """
    return power_density * displacement


def engine_mass(displacement: Scalar, *, mass_density: float = _P.engine_mass_density,
                installation_factor: float = _P.engine_installation_factor) -> Scalar:
    """Installed engine mass m_e [kg] of a displacement [m^3] (Eq 70: 37.53 kg/L, times k_inst).

    displacement V_disp [m^3], mass_density [kg/m^3], installation_factor k_inst [-] (installed over dry
    mass: cooling, exhaust, mounts; 1 in the report, issue 25).
    """
    return installation_factor * mass_density * displacement


def stroke(displacement: Scalar, *, stroke_bore: float = _P.stroke_bore,
           n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Piston stroke S_e [m] = (4 V_disp SB^2 / (N_cyl pi))^(1/3) (Eq 61).

    displacement V_disp [m^3], stroke_bore SB [-], n_cylinders N_cyl [-].
    """
    return power(4 * displacement * stroke_bore**2 / (n_cylinders * math.pi), 1.0 / 3.0)


def displacement_for_stroke(stroke: Scalar, *, stroke_bore: float = _P.stroke_bore,
                            n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Displacement V_disp [m^3] = N_cyl pi S_e^3 / (4 SB^2) of a stroke [m] (Eq 61 inverted).

    stroke S_e [m], stroke_bore SB [-], n_cylinders N_cyl [-].
    """
    return n_cylinders * math.pi * stroke**3 / (4 * stroke_bore**2)


def piston_speed(omega: Scalar, stroke: Scalar) -> Scalar:
    """Mean piston speed v_pst [m/s] = S_e Omega_e / pi (Eq 62). omega [rad/s], stroke S_e [m]."""
    return stroke * omega / math.pi


def engine_speed(piston_speed: Scalar, stroke: Scalar) -> Scalar:
    """Engine speed Omega_e [rad/s] = v_pst pi / S_e (Eq 62). piston_speed v_pst [m/s], stroke S_e [m]."""
    return piston_speed * math.pi / stroke


def redline_speed(displacement: Scalar, *, v_max: float = _P.piston_speed_redline,
                  stroke_bore: float = _P.stroke_bore, n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Redline engine speed [rad/s] where v_pst = v_max (Sec 3.1.4: 18-20 m/s; Eq 62).

    displacement V_disp [m^3], v_max [m/s], stroke_bore SB [-], n_cylinders N_cyl [-].
    """
    return engine_speed(v_max, stroke(displacement, stroke_bore=stroke_bore, n_cylinders=n_cylinders))


def max_cylinder_pressure(displacement: Scalar, *, v_tq: float = _P.piston_speed_torque,
                          power_density: float = _P.engine_power_density,
                          stroke_bore: float = _P.stroke_bore, n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Maximum mean effective cylinder pressure p_cyl,max [Pa] = 5 P_e,max S_e / (2 v_TQ V_disp) (Eq 60).

    displacement V_disp [m^3], v_tq v_TQ [m/s], power_density [W/m^3], stroke_bore SB [-],
    n_cylinders N_cyl [-]. Assumes v_P = 2 v_TQ (Eq 65), as Eq 57 implies.
    """
    s = stroke(displacement, stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    return 5 * max_power(displacement, power_density=power_density) * s / (2 * v_tq * displacement)


# --- torque map ---------------------------------------------------------------------------------------------


def _map_constant(displacement: Scalar, s: Scalar, v_tq: float, v_p: float, power_density: float) -> Scalar:
    # common factor of Eqs 64/67/75: P_e,max S_e / (pi^3 v_P (4 v_TQ^2 + 2 v_P v_TQ - v_P^2)) [N m s^2/m^2]
    return max_power(displacement, power_density=power_density) * s / (
        math.pi**3 * v_p * (4 * v_tq**2 + 2 * v_p * v_tq - v_p**2))


def wot_torque(omega: Scalar, displacement: Scalar, *, v_tq: float = _P.piston_speed_torque,
               v_p: float = _P.piston_speed_power, power_density: float = _P.engine_power_density,
               stroke_bore: float = _P.stroke_bore, n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Wide-open-throttle torque TQ_e,WOT [N m] at engine speed ``omega`` (Eq 64, printed form).

    TQ = P_e,max S_e/(pi^3 v_P) (S^2 Omega^2 - 2 pi S Omega v_TQ - 4 pi^2 v_TQ^2)
    / (v_P^2 - 2 v_P v_TQ - 4 v_TQ^2).
    omega Omega_e [rad/s], displacement V_disp [m^3], v_tq v_TQ [m/s], v_p v_P [m/s], power_density [W/m^3],
    stroke_bore SB [-], n_cylinders N_cyl [-].
    """
    s = stroke(displacement, stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    p_max = max_power(displacement, power_density=power_density)
    num = s**2 * omega**2 - 2 * math.pi * s * omega * v_tq - 4 * math.pi**2 * v_tq**2
    return p_max * s / (math.pi**3 * v_p) * num / (v_p**2 - 2 * v_p * v_tq - 4 * v_tq**2)


def torque(omega: Scalar, throttle: Scalar, displacement: Scalar, *, v_tq: float = _P.piston_speed_torque,
           v_p: float = _P.piston_speed_power, power_density: float = _P.engine_power_density,
           stroke_bore: float = _P.stroke_bore, n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Part-throttle engine torque TQ_e(Omega_e, beta) [N m] = beta TQ_WOT(Omega_e/beta) (Eqs 66/67, D3).

    TQ = P_e,max S_e/(pi^3 v_P) (4 pi^2 v_TQ^2 beta + 2 pi S Omega v_TQ - S^2 Omega^2/beta)
    / (4 v_TQ^2 + 2 v_P v_TQ - v_P^2). omega Omega_e [rad/s], throttle beta [-] (0 < beta <= 1),
    displacement V_disp [m^3], v_tq v_TQ [m/s], v_p v_P [m/s], power_density [W/m^3], stroke_bore SB [-],
    n_cylinders N_cyl [-]. Negative where the throttle is too small for the speed (no motoring model).
    """
    s = stroke(displacement, stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    k = _map_constant(displacement, s, v_tq, v_p, power_density)
    return k * (4 * math.pi**2 * v_tq**2 * throttle + 2 * math.pi * s * omega * v_tq
                - s**2 * omega**2 / throttle)


_map_torque = torque  # for functions whose ``torque`` argument shadows this function


def output_power(omega: Scalar, throttle: Scalar, displacement: Scalar, *,
                 v_tq: float = _P.piston_speed_torque, v_p: float = _P.piston_speed_power,
                 power_density: float = _P.engine_power_density, stroke_bore: float = _P.stroke_bore,
                 n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Engine output power P_e [W] = TQ_e Omega_e on the map (Eqs 63, 67).

    omega [rad/s], throttle beta [-], displacement [m^3]; constants as in :func:`torque`.
    """
    return omega * torque(omega, throttle, displacement, v_tq=v_tq, v_p=v_p, power_density=power_density,
                          stroke_bore=stroke_bore, n_cylinders=n_cylinders)


def throttle_for_torque(torque: Scalar, omega: Scalar, displacement: Scalar, *,
                        v_tq: float = _P.piston_speed_torque, v_p: float = _P.piston_speed_power,
                        power_density: float = _P.engine_power_density, stroke_bore: float = _P.stroke_bore,
                        n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Throttle beta [-] giving ``torque`` at ``omega`` (Eq 75, the exact inverse of Eq 67, MODEL_NOTES D2).

    beta = b + sqrt(S^2 Omega^2/(4 pi^2 v_TQ^2) + b^2), b = (pi^3 TQ v_P (4 v_TQ^2 + 2 v_P v_TQ - v_P^2)
    - 2 pi S^2 v_TQ Omega P_e,max) / (8 pi^2 P_e,max S v_TQ^2): the only positive root (Eq 67 is increasing
    in beta). torque TQ_e [N m], omega Omega_e [rad/s], displacement V_disp [m^3]; constants as in
    :func:`torque`. The point is feasible iff the result is <= 1 (D5).
    """
    s = stroke(displacement, stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    p_max = max_power(displacement, power_density=power_density)
    b = (math.pi**3 * torque * v_p * (4 * v_tq**2 + 2 * v_p * v_tq - v_p**2)
         - 2 * math.pi * s**2 * v_tq * omega * p_max) / (8 * math.pi**2 * p_max * s * v_tq**2)
    return b + sqrt(s**2 * omega**2 / (4 * math.pi**2 * v_tq**2) + b**2)


# --- efficiency and fuel ------------------------------------------------------------------------------------


def efficiency_map(vbar: Scalar, pbar: Scalar) -> Scalar:
    """Engine efficiency eta_e [-] from normalised piston speed and cylinder pressure (Eq 71).

    eta = 0.08 + 0.019 vbar + 0.615 pbar - 0.003 vbar^2 + 0.003 vbar pbar - 0.34 pbar^2.
    vbar = v_pst/v_TQ [-], pbar = p_cyl/p_cyl,max [-] (D2).
    """
    return 0.08 + 0.019 * vbar + 0.615 * pbar - 0.003 * vbar**2 + 0.003 * vbar * pbar - 0.34 * pbar**2


def efficiency(omega: Scalar, torque: Scalar, displacement: Scalar, *, v_tq: float = _P.piston_speed_torque,
               power_density: float = _P.engine_power_density, stroke_bore: float = _P.stroke_bore,
               n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Engine efficiency eta_e [-] at an operating point (Eq 71 with D2; Eqs 58-62).

    vbar = v_pst/v_TQ with v_pst = S_e Omega_e/pi (the actual, not the WOT-equivalent, piston speed);
    pbar = p_cyl/p_cyl,max with p_cyl = 4 pi TQ_e/V_disp (four-stroke, Eq 62) and p_cyl,max from Eq 60.
    omega Omega_e [rad/s], torque TQ_e [N m], displacement V_disp [m^3], v_tq v_TQ [m/s],
    power_density [W/m^3], stroke_bore SB [-], n_cylinders N_cyl [-].
    """
    s = stroke(displacement, stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    vbar = piston_speed(omega, s) / v_tq
    p_max = max_cylinder_pressure(displacement, v_tq=v_tq, power_density=power_density,
                                  stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    pbar = 4 * math.pi * torque / displacement / p_max
    return efficiency_map(vbar, pbar)


def fuel_flow(power: Scalar, efficiency: Scalar, *, lhv: float = _P.fuel_lhv) -> Scalar:
    """Fuel mass flow mdot_f [kg/s] = P_e / (eta_e LHV) (Eqs 72/73).

    power P_e [W], efficiency eta_e [-], lhv lower heating value [J/kg].
    """
    return power / (efficiency * lhv)


def fuel_flow_at(omega: Scalar, torque: Scalar, displacement: Scalar, *, v_tq: float = _P.piston_speed_torque,
                 power_density: float = _P.engine_power_density, stroke_bore: float = _P.stroke_bore,
                 n_cylinders: float = _P.n_cylinders, lhv: float = _P.fuel_lhv) -> Scalar:
    """Fuel mass flow mdot_f [kg/s] at an operating point (Eqs 63, 71-73 with D2).

    omega Omega_e [rad/s], torque TQ_e [N m], displacement V_disp [m^3]; constants as in :func:`efficiency`,
    lhv [J/kg].
    """
    eta = efficiency(omega, torque, displacement, v_tq=v_tq, power_density=power_density,
                     stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    return fuel_flow(omega * torque, eta, lhv=lhv)


# --- sizing (Fig 28, D1) ------------------------------------------------------------------------------------


def sizing_residual(displacement: Scalar, torque: Scalar, omega: Scalar, throttle: Scalar, *,
                    v_tq: float = _P.piston_speed_torque, v_p: float = _P.piston_speed_power,
                    power_density: float = _P.engine_power_density, stroke_bore: float = _P.stroke_bore,
                    n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Map torque minus required torque [N m] (Eq 67): zero for an engine sized for the point (Fig 28).

    Use as an NLP equality together with ``rising_branch_margin >= 0`` (D1). displacement V_disp [m^3],
    torque TQ_e [N m], omega Omega_e [rad/s], throttle beta [-]; constants as in :func:`torque`.
    """
    return _map_torque(omega, throttle, displacement, v_tq=v_tq, v_p=v_p, power_density=power_density,
                       stroke_bore=stroke_bore, n_cylinders=n_cylinders) - torque


def rising_branch_margin(displacement: Scalar, omega: Scalar, throttle: Scalar, *,
                         v_tq: float = _P.piston_speed_torque, stroke_bore: float = _P.stroke_bore,
                         n_cylinders: float = _P.n_cylinders) -> Scalar:
    """beta 8/3 v_TQ - v_pst [m/s]: >= 0 iff map torque still rises with displacement (D1; Eqs 61, 62, 67).

    Equivalent to v_pst/beta <= 8/3 v_TQ (16 m/s) but polynomial in beta, for an NLP inequality.
    displacement V_disp [m^3], omega Omega_e [rad/s], throttle beta [-], v_tq v_TQ [m/s], stroke_bore SB [-],
    n_cylinders N_cyl [-].
    """
    s = stroke(displacement, stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    return RISING_BRANCH_RATIO * v_tq * throttle - piston_speed(omega, s)


def peak_displacement(omega: Scalar, throttle: Scalar, *, v_tq: float = _P.piston_speed_torque,
                      stroke_bore: float = _P.stroke_bore, n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Displacement [m^3] giving the most map torque at (omega, beta): v_pst = 8/3 v_TQ beta (D1; Eqs 61, 62).

    omega Omega_e [rad/s], throttle beta [-], v_tq v_TQ [m/s], stroke_bore SB [-], n_cylinders N_cyl [-].
    """
    s = engine_speed(RISING_BRANCH_RATIO * v_tq * throttle, omega)  # Eq 62 solved for the stroke
    return displacement_for_stroke(s, stroke_bore=stroke_bore, n_cylinders=n_cylinders)


def peak_torque(omega: Scalar, throttle: Scalar, *, v_tq: float = _P.piston_speed_torque,
                v_p: float = _P.piston_speed_power, power_density: float = _P.engine_power_density,
                stroke_bore: float = _P.stroke_bore, n_cylinders: float = _P.n_cylinders) -> Scalar:
    """Largest torque [N m] any engine of the family gives at (omega, beta): Eq 67 at the D1 peak.

    Scales as 1/omega^4: a bigger engine has a longer stroke and so a higher piston speed. omega [rad/s],
    throttle beta [-]; constants as in :func:`torque`.
    """
    v = peak_displacement(omega, throttle, v_tq=v_tq, stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    return torque(omega, throttle, v, v_tq=v_tq, v_p=v_p, power_density=power_density,
                  stroke_bore=stroke_bore, n_cylinders=n_cylinders)


@dataclass(frozen=True)
class EngineSize:
    """Result of :func:`size_displacement` (Fig 28 outputs); NaN values and ``reason`` if infeasible."""

    displacement: float  # V_disp [m^3]
    stroke: float  # S_e [m]
    max_power: float  # P_e,max [W]
    mass: float  # m_e [kg]
    feasible: bool
    reason: str = ""


def size_displacement(torque: float, omega: float, throttle: float, *, v_tq: float = _P.piston_speed_torque,
                      v_p: float = _P.piston_speed_power, power_density: float = _P.engine_power_density,
                      mass_density: float = _P.engine_mass_density, stroke_bore: float = _P.stroke_bore,
                      n_cylinders: float = _P.n_cylinders, rtol: float = 1e-13) -> EngineSize:
    """Smallest engine giving ``torque`` at ``omega`` and throttle ``beta`` (Fig 28 bisection; Eqs 61, 67-70).

    Numeric only (floats). At fixed (omega, beta) the map torque rises from 0 with V_disp up to
    :func:`peak_torque` at :func:`peak_displacement` and falls after it, so the rising-branch root (D1) is
    bracketed in (0, V_peak] and found by bisection to relative width ``rtol``. A torque above the peak, or
    not positive, has no engine: returned as ``feasible=False`` with NaNs and a reason, not raised.
    torque TQ_e [N m], omega Omega_e [rad/s] (> 0), throttle beta [-] (0 < beta <= 1, else ValueError);
    constants as in :func:`torque`, mass_density [kg/m^3]. Returns displacement [m^3], stroke [m],
    max_power [W], mass [kg].
    """
    if not (math.isfinite(torque) and math.isfinite(omega) and omega > 0):
        raise ValueError(f"need finite torque and omega > 0, got torque={torque!r}, omega={omega!r}")
    if not 0 < throttle <= 1:
        raise ValueError(f"throttle must be in (0, 1], got {throttle!r}")
    nan = float("nan")
    if torque <= 0:
        return EngineSize(nan, nan, nan, nan, False, f"torque {torque:.6g} N m is not positive")
    geo = dict(stroke_bore=stroke_bore, n_cylinders=n_cylinders)
    kw = dict(v_tq=v_tq, v_p=v_p, power_density=power_density, **geo)
    hi = float(peak_displacement(omega, throttle, v_tq=v_tq, **geo))
    tq_peak = float(peak_torque(omega, throttle, **kw))
    if torque > tq_peak * (1 + 1e-12):  # relative slack so that the peak itself is feasible
        return EngineSize(nan, nan, nan, nan, False,
                          f"torque {torque:.6g} N m exceeds the most any engine gives at {omega:.6g} rad/s "
                          f"and throttle {throttle:.4g}: {tq_peak:.6g} N m")
    lo = 0.0
    for _ in range(2000):  # bisection halves the width; the cap only guards against a non-terminating loop
        mid = 0.5 * (lo + hi)
        if float(sizing_residual(mid, torque, omega, throttle, **kw)) < 0:
            lo = mid
        else:
            hi = mid
        if hi - lo <= rtol * hi:
            break
    v = 0.5 * (lo + hi)
    return EngineSize(v, float(stroke(v, stroke_bore=stroke_bore, n_cylinders=n_cylinders)),
                      float(max_power(v, power_density=power_density)),
                      float(engine_mass(v, mass_density=mass_density)), True)
