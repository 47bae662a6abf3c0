"""Rotor aeromechanics: momentum and blade-element theory, power, hover sizing, mass (ARL-CR-0850 Sec 2.1.1-2.1.3).

Uniform inflow, linearly twisted blades. ``v_i`` is the induced velocity, ``v_t`` the tip speed,
``alpha`` the disk tilt (Eq 2-a). Misprints fixed here (MODEL_NOTES): E1 (Eq 5, ``v_v^2 v_i^2``), E2 (Eq 10's
leading factor is the induced inflow ``v_i/v_t`` and Eq 11 uses the total inflow of Eq 9; profile power in
Eq 12 uses ``v_t^3`` and ``mu^2``), E3 (Eq 14 is the square of a quadratic in ``v_t``; we solve/pose the
quadratic).
"""

from __future__ import annotations

import math

import numpy as np

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util import units
from hybridopt.util.elementary import Scalar, cos, sin, sqrt


def disk_area(radius: Scalar) -> Scalar:
    """Disk area A_r = pi R^2 [m^2] (Eq 8). radius [m]."""
    return math.pi * radius**2


def radius_from_area(area: Scalar) -> Scalar:
    """Rotor radius R = sqrt(A/pi) [m] (Eq 18). area [m^2]."""
    return sqrt(area / math.pi)


def momentum_thrust(v_i: Scalar, area: Scalar, speed: Scalar, alpha: Scalar, *, rho: float = _P.rho) -> Scalar:
    """Momentum-theory thrust T = 2 rho A v_i sqrt(v^2 + 2 v v_i sin(alpha) + v_i^2) [N] (Eq 4).

    v_i [m/s], area [m^2], speed v_v [m/s], alpha [rad], rho [kg/m^3].
    """
    return 2 * rho * area * v_i * sqrt(speed**2 + 2 * speed * v_i * sin(alpha) + v_i**2)


INDUCED_EQUATIONS = ("derived", "as_printed", "total_inflow")


def _check_equation(equation: str) -> None:
    if equation not in INDUCED_EQUATIONS:
        raise ValueError(f"equation must be one of {INDUCED_EQUATIONS} (MODEL_NOTES V1/V8), got {equation!r}")


def induced_velocity_residual(v_i: Scalar, thrust: Scalar, area: Scalar, speed: Scalar, alpha: Scalar, *,
                              rho: float = _P.rho, equation: str = "derived") -> Scalar:
    """Residual of the induced-velocity quartic [m^4/s^4] (Eq 5; zero at the momentum solution).

    v_i^4 + 2 v v_i^3 sin(alpha) + v^2 v_i^2 - T^2/(4 rho^2 A^2), with the E1 fix (``v^2 v_i^2``; the report
    prints ``v v_i^2``). ``equation="as_printed"`` is MODEL_NOTES variant V1. ``equation="total_inflow"`` is
    variant V8 (Eq 10 read with the total inflow lambda as its leading factor, the reading behind the printed
    Eq 14/56 coefficients): u^2 (v^2 cos^2 alpha + u^2) - T^2/(4 rho^2 A^2) with u = v sin(alpha) + v_i.
    thrust T per rotor [N].
    """
    _check_equation(equation)
    if equation == "total_inflow":
        u = speed * sin(alpha) + v_i
        return u**2 * ((speed * cos(alpha)) ** 2 + u**2) - thrust**2 / (4 * rho**2 * area**2)
    vv = speed**2 if equation == "derived" else speed
    return v_i**4 + 2 * speed * v_i**3 * sin(alpha) + vv * v_i**2 - thrust**2 / (4 * rho**2 * area**2)


#: Leishman's fit of the measured induced velocity in descent, v_i/v_h = k + k1 x + k2 x^2 + k3 x^3 + k4 x^4,
#: x = V_c/v_h in [-2, 0] (Principles of Helicopter Aerodynamics, 2nd ed. 2006, Sec 2.14.3), with k = 1: the
#: report's hover (momentum theory, no induced-power factor) at x = 0
DESCENT_FIT = (1.0, -1.125, -1.372, -1.718, -0.655)


def climb_induced_velocity(thrust: Scalar, area: Scalar, climb_rate: Scalar, *, rho: float = _P.rho) -> Scalar:
    """Induced velocity in a vertical climb, v_i = -V_c/2 + sqrt((V_c/2)^2 + v_h^2) [m/s] (axial momentum
    theory, Leishman 2006 Sec 2.14.1, Eq 2.134; v_h = sqrt(T/(2 rho A)), the hover value at V_c = 0).
    thrust T [N], area A [m^2], climb_rate V_c >= 0 [m/s], rho [kg/m^3]."""
    v_h = hover_induced_velocity(thrust, area, rho=rho)
    return -climb_rate / 2 + sqrt(climb_rate**2 / 4 + v_h**2)


def descent_induced_velocity(thrust: Scalar, area: Scalar, climb_rate: Scalar, *, rho: float = _P.rho) -> Scalar:
    """Induced velocity in a vertical descent, -2 v_h <= V_c <= 0 (vortex-ring and turbulent-wake states, where
    momentum theory has no valid solution): v_h times :data:`DESCENT_FIT` at x = V_c/v_h [m/s] (Leishman 2006
    Sec 2.14.3). thrust T [N], area A [m^2], climb_rate V_c <= 0 [m/s], rho [kg/m^3]."""
    v_h = hover_induced_velocity(thrust, area, rho=rho)
    x = climb_rate / v_h
    k0, k1, k2, k3, k4 = DESCENT_FIT
    return v_h * (k0 + k1 * x + k2 * x**2 + k3 * x**3 + k4 * x**4)


def induced_velocity(thrust: float, area: float, speed: float, alpha: float, *, rho: float = _P.rho,
                     equation: str = "derived") -> float:
    """Induced velocity v_i [m/s]: the positive real root of Eq 5 (numeric, floats only).

    Same arguments as :func:`induced_velocity_residual`. In hover (speed 0) this is sqrt(T/(2 rho A)).
    NaN where Eq 5 has no positive real root or an argument is not finite (a numeric start then treats the
    flight condition as not flyable instead of failing).
    """
    _check_equation(equation)
    args = (thrust, area, speed, alpha, rho)
    if any(np.iscomplexobj(x) for x in args) or not all(math.isfinite(float(x)) for x in args) or area <= 0:
        return math.nan
    c = thrust**2 / (4 * rho**2 * area**2)
    if equation == "total_inflow":  # biquadratic in u = v sin(alpha) + v_i: closed form
        cx2 = (speed * math.cos(alpha)) ** 2
        u = math.sqrt((-cx2 + math.sqrt(cx2**2 + 4 * c)) / 2)
        return u - speed * math.sin(alpha)
    vv = speed**2 if equation == "derived" else speed
    roots = np.roots([1.0, 2 * speed * math.sin(alpha), vv, 0.0, -c])
    real = roots[(abs(roots.imag) < 1e-9 * max(1.0, abs(roots).max())) & (roots.real > 0)].real
    return float(real.min()) if real.size else math.nan


def hover_induced_velocity(thrust: Scalar, area: Scalar, *, rho: float = _P.rho) -> Scalar:
    """Hover induced velocity v_i = sqrt(T/(2 rho A)) [m/s] (Eq 4 with v_v = 0)."""
    return sqrt(thrust / (2 * rho * area))


def thrust_coefficient(thrust: Scalar, area: Scalar, tip_speed: Scalar, *, rho: float = _P.rho) -> Scalar:
    """C_T = T/(rho A v_t^2) [-] (Eq 6). thrust [N], area [m^2], tip_speed [m/s]."""
    return thrust / (rho * area * tip_speed**2)


def inflow_ratio(v_i: Scalar, tip_speed: Scalar, speed: Scalar, alpha: Scalar) -> Scalar:
    """Total inflow ratio lambda = (v sin(alpha) + v_i)/v_t [-] (Eq 9)."""
    return (speed * sin(alpha) + v_i) / tip_speed


def advance_ratio(tip_speed: Scalar, speed: Scalar, alpha: Scalar) -> Scalar:
    """Advance ratio mu = v cos(alpha)/v_t [-] (Eq 9)."""
    return speed * cos(alpha) / tip_speed


def advancing_tip_mach(tip_speed: Scalar, speed: Scalar, alpha: Scalar, speed_of_sound: Scalar) -> Scalar:
    """Advancing-blade tip Mach number M_at = (v_t + v cos(alpha))/a = v_t (1 + mu)/a [-] (Leishman,
    *Principles of Helicopter Aerodynamics*, 2nd ed. 2006, Sec 5.4 / 7.2). tip_speed v_t [m/s], speed v [m/s],
    alpha disk tilt [rad], speed_of_sound a [m/s]."""
    return (tip_speed + speed * cos(alpha)) / speed_of_sound


def blade_loading(thrust: Scalar, area: Scalar, tip_speed: Scalar, *, rho: float = _P.rho,
                  solidity: float = _P.solidity) -> Scalar:
    """Blade loading C_T/sigma [-] (Eq 6 over the solidity; Leishman 2006 Sec 5.4: stall near 0.12-0.14).
    thrust [N], area [m^2], tip_speed [m/s], rho [kg/m^3], solidity sigma [-]."""
    return thrust_coefficient(thrust, area, tip_speed, rho=rho) / solidity


def momentum_thrust_coefficient(v_i: Scalar, tip_speed: Scalar, speed: Scalar, alpha: Scalar) -> Scalar:
    """Momentum C_T = 2 (v_i/v_t) sqrt(mu^2 + lambda^2) [-] (Eq 10 with E2: leading factor is v_i/v_t)."""
    mu = advance_ratio(tip_speed, speed, alpha)
    lam = inflow_ratio(v_i, tip_speed, speed, alpha)
    return 2 * (v_i / tip_speed) * sqrt(mu**2 + lam**2)


def blade_element_thrust_coefficient(theta_75: Scalar, mu: Scalar, lam: Scalar, *,
                                     lift_slope: float = _P.lift_slope,
                                     solidity: float = _P.solidity) -> Scalar:
    """Blade-element C_T = a_L sigma/2 [theta_75/3 (1 + 3/2 mu^2) - lambda/2] [-] (Eq 11).

    theta_75 [rad], mu and lambda (total inflow, Eq 9) [-].
    """
    return lift_slope * solidity / 2 * (theta_75 / 3 * (1 + 1.5 * mu**2) - lam / 2)


def blade_element_thrust(tip_speed: Scalar, theta_75: Scalar, v_i: Scalar, area: Scalar, speed: Scalar,
                         alpha: Scalar, *, rho: float = _P.rho, lift_slope: float = _P.lift_slope,
                         solidity: float = _P.solidity) -> Scalar:
    """Blade-element thrust [N]: Eq 11 times rho A v_t^2, multiplied out so it is polynomial in v_t.

    T = a_L sigma/2 rho A [theta_75/3 (v_t^2 + 3/2 v^2 cos^2 alpha) - (v sin alpha + v_i) v_t/2].
    tip_speed [m/s], theta_75 [rad], v_i [m/s], area [m^2], speed [m/s], alpha [rad].
    """
    vx = speed * cos(alpha)
    vz = speed * sin(alpha) + v_i
    return lift_slope * solidity / 2 * rho * area * (theta_75 / 3 * (tip_speed**2 + 1.5 * vx**2)
                                                     - vz * tip_speed / 2)


def trim_residual(thrust: Scalar, tip_speed: Scalar, theta_75: Scalar, v_i: Scalar, area: Scalar,
                  speed: Scalar, alpha: Scalar, *, rho: float = _P.rho, lift_slope: float = _P.lift_slope,
                  solidity: float = _P.solidity) -> Scalar:
    """Rotor trim residual [N]: blade-element thrust minus required thrust (Eqs 10/11 equated; E2/E3).

    For fixed-pitch rotors (Sec 2.1.2) the unknown is ``tip_speed`` (Eq 14); for collective-pitch rotors
    (Sec 3.1.2) it is ``theta_75`` (Eq 56). Together with :func:`induced_velocity_residual` (or
    :func:`momentum_thrust`) this is the NLP equality of one trimmed operating point.
    """
    return blade_element_thrust(tip_speed, theta_75, v_i, area, speed, alpha, rho=rho,
                                lift_slope=lift_slope, solidity=solidity) - thrust


def fixed_pitch_tip_speed(thrust: float, v_i: float, area: float, speed: float, alpha: float, *,
                          theta_75: float = _P.theta_75, rho: float = _P.rho,
                          lift_slope: float = _P.lift_slope, solidity: float = _P.solidity) -> float:
    """Trim tip speed v_t [m/s] of a fixed-pitch rotor from the thrust-matching quadratic (Eq 14, E3).

    Numeric (floats). The root taken is the one continuous with hover (where the quadratic has exactly one
    positive root): the larger root, on which thrust rises with tip speed (:func:`trim_branch_margin` >= 0).
    It is the report's "lowest positive root" wherever that root is unique; a second, smaller positive root
    needs 3/2 mu^2 theta alone to exceed the required C_T, which with the Eq 2-3 drag of level flight was not
    found below 400 m/s for 100-1500 kg quads: the choice (and the NLP's branch bound) is a safeguard that
    keeps the solution on the hover branch. NaN if the rotor cannot trim.
    """
    k = lift_slope * solidity / 2 * rho * area
    vx = speed * math.cos(alpha)
    vz = speed * math.sin(alpha) + v_i
    a2, a1, a0 = k * theta_75 / 3, -k * vz / 2, k * theta_75 / 2 * vx**2 - thrust
    disc = a1**2 - 4 * a2 * a0
    if a2 <= 0 or disc < 0:
        return math.nan
    root = (-a1 + math.sqrt(disc)) / (2 * a2)
    return root if root > 0 else math.nan


def trim_branch_margin(tip_speed: Scalar, v_i: Scalar, speed: Scalar, alpha: Scalar, *,
                       theta_75: float = _P.theta_75) -> Scalar:
    """d(blade-element thrust)/d(v_t) up to a positive factor [m/s]: 4 theta_75 v_t - 3 (v sin(alpha) + v_i).

    Non-negative on the physical (hover-continuous) trim branch of a fixed-pitch rotor; an NLP constrains
    it >= 0 so that IPOPT cannot converge to the spurious low-tip-speed root of Eq 14.
    """
    return 4 * theta_75 * tip_speed - 3 * (speed * sin(alpha) + v_i)


def collective_pitch(thrust: Scalar, v_i: Scalar, tip_speed: Scalar, area: Scalar, speed: Scalar,
                     alpha: Scalar, *, rho: float = _P.rho, lift_slope: float = _P.lift_slope,
                     solidity: float = _P.solidity) -> Scalar:
    """Trim collective theta_75 [rad] of a constant-speed rotor (Eq 56 solved; Eq 11 is linear in theta).

    theta_75 = 3 (C_T/(a_L sigma/2) + lambda/2)/(1 + 3/2 mu^2), with C_T from the required thrust [N].
    """
    ct = thrust_coefficient(thrust, area, tip_speed, rho=rho)
    mu = advance_ratio(tip_speed, speed, alpha)
    lam = inflow_ratio(v_i, tip_speed, speed, alpha)
    return 3 * (ct / (lift_slope * solidity / 2) + lam / 2) / (1 + 1.5 * mu**2)


def power(thrust: Scalar, v_i: Scalar, tip_speed: Scalar, area: Scalar, speed: Scalar, alpha: Scalar,
          drag_: Scalar, n_rotors: Scalar, *, rho: float = _P.rho, solidity: float = _P.solidity,
          cd0: float = _P.cd0, mu_coeff: float = _P.profile_mu_coeff) -> Scalar:
    """Power of one rotor P_r [W] = induced + profile + parasite (Eq 12 with the E2 fix).

    P_r = T v_i + sigma Cd0/8 (1 + 4.6 mu^2) rho A v_t^3 + D v/N_r. thrust [N], v_i [m/s], tip_speed [m/s],
    area [m^2], speed [m/s], alpha [rad], drag_ vehicle drag D [N], n_rotors [-].
    """
    mu = advance_ratio(tip_speed, speed, alpha)
    return (thrust * v_i + solidity * cd0 / 8 * (1 + mu_coeff * mu**2) * rho * area * tip_speed**3
            + drag_ * speed / n_rotors)


def torque(power_: Scalar, omega: Scalar) -> Scalar:
    """Rotor torque TQ_r = P_r/Omega_r [N m] (Eq 13). power_ [W], omega [rad/s]."""
    return power_ / omega


def hover_thrust_coefficient(*, theta_75: float = _P.theta_75, lift_slope: float = _P.lift_slope,
                             solidity: float = _P.solidity) -> Scalar:
    """Hover C_T,h [-] solving Eq 15-a: C_T = a_L sigma/2 (theta/3 - sqrt(C_T/2)/2), closed form.

    With s = sqrt(C_T/2): 2 s^2 + (a_L sigma/4) s - a_L sigma theta/6 = 0, positive root. Equivalent to Eq 17.
    """
    k = lift_slope * solidity
    s = (-k / 4 + sqrt(k**2 / 16 + 4 * 2 * k * theta_75 / 6)) / 4
    return 2 * s**2


def hover_disk_area(mass: Scalar, n_rotors: Scalar, tip_speed: Scalar = _P.tip_speed_hover, *,
                    theta_75: float = _P.theta_75, g: float = _P.g, rho: float = _P.rho,
                    lift_slope: float = _P.lift_slope, solidity: float = _P.solidity) -> Scalar:
    """Disk area [m^2] that hovers ``mass`` at ``tip_speed`` with pitch ``theta_75`` (Eq 17, from Eqs 15-16).

    A_r = m g/(rho a_L sigma N_r v_t^2) * 192/(3 a_L sigma + 32 theta - sqrt(a_L sigma (9 a_L sigma + 192 theta))).
    mass [kg], n_rotors [-], tip_speed v_t,h [m/s], theta_75 [rad].
    """
    k = lift_slope * solidity
    return mass * g / (rho * k * n_rotors * tip_speed**2) * (
        192 / (3 * k + 32 * theta_75 - sqrt(k * (9 * k + 192 * theta_75))))


def hover_torque(mass: Scalar, n_rotors: Scalar, radius: Scalar, tip_speed: Scalar = _P.tip_speed_hover, *,
                 g: float = _P.g, rho: float = _P.rho, solidity: float = _P.solidity,
                 cd0: float = _P.cd0) -> Scalar:
    """Rotor torque in hover TQ_r,h [N m] (Eq 19 = Eq 105-b).

    (1/v_t) sqrt(m^3 g^3/(2 rho pi N_r^3)) + sigma Cd0/8 rho pi R^3 v_t^2. mass [kg], radius [m],
    tip_speed [m/s].
    """
    return (sqrt(mass**3 * g**3 / (2 * rho * math.pi * n_rotors**3)) / tip_speed
            + solidity * cd0 / 8 * rho * math.pi * radius**3 * tip_speed**2)


def hover_power(mass: Scalar, n_rotors: Scalar, radius: Scalar, tip_speed: Scalar = _P.tip_speed_hover, *,
                g: float = _P.g, rho: float = _P.rho, solidity: float = _P.solidity,
                cd0: float = _P.cd0) -> Scalar:
    """Rotor power in hover P_r,h [W] (Eq 105-c = Eq 19 times Omega_r,h = v_t/R)."""
    return hover_torque(mass, n_rotors, radius, tip_speed, g=g, rho=rho, solidity=solidity,
                        cd0=cd0) * tip_speed / radius


def mass(radius: Scalar, *, p1: float = _P.rotor_mass_p1, p2: float = _P.rotor_mass_p2,
         p3: float = _P.rotor_mass_p3) -> Scalar:
    """Mass of one rotor [kg] (Eq 20, carbon-fibre blades): m[g] = p1 (2R)^2 + p2 (2R) + p3, 2R in inches.

    radius [m].
    """
    d_in = 2 * radius / units.INCH
    return (p1 * d_in**2 + p2 * d_in + p3) * 1e-3
