"""Airframe: drag area and forward-flight trim forces (ARL-CR-0850 Sec 2.1.1, Eqs 2-3)."""

from __future__ import annotations

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util import units
from hybridopt.util.elementary import Scalar, arctan, sqrt


def drag_area(mass: Scalar, *, coeff: float = _P.drag_area_coeff, mass_in_lb: bool = False) -> Scalar:
    """Equivalent flat-plate drag area f = C_d S [m^2] from gross mass (Eq 3, after Johnson).

    f = 0.015 * 0.6 * m^(2/3) with mass [kg] (the fit's own units). ``mass_in_lb=True`` is MODEL_NOTES
    variant V6: the same fit evaluated with the mass in lb, the result still used as m^2.
    """
    m = mass / units.LB if mass_in_lb else mass
    return coeff * m ** (2.0 / 3.0)


def drag(speed: Scalar, area: Scalar, *, rho: float = _P.rho) -> Scalar:
    """Aerodynamic drag D = 1/2 rho f v^2 [N] (Eq 2-c). speed v [m/s], area f [m^2], rho [kg/m^3]."""
    return 0.5 * rho * area * speed**2


def weight(mass: Scalar, *, g: float = _P.g) -> Scalar:
    """Weight W = m g [N] (Eq 2-b). mass [kg], g [m/s^2]."""
    return mass * g


def rotor_thrust(weight_: Scalar, drag_: Scalar, n_rotors: Scalar) -> Scalar:
    """Thrust per rotor in trimmed level flight T_r = sqrt(W^2 + D^2)/N_r [N] (Eq 2-a). W, D [N]."""
    return sqrt(weight_**2 + drag_**2) / n_rotors


def tilt_angle(weight_: Scalar, drag_: Scalar) -> Scalar:
    """Vehicle (rotor disk) tilt angle alpha = atan(D/W) [rad] (Eq 2-a). W, D [N]."""
    return arctan(drag_ / weight_)


def trim(mass: Scalar, speed: Scalar, n_rotors: Scalar, *, g: float = _P.g, rho: float = _P.rho,
         coeff: float = _P.drag_area_coeff, mass_in_lb: bool = False) -> tuple[Scalar, Scalar, Scalar]:
    """Trim forces of level flight (Eqs 2-3): (thrust per rotor [N], tilt alpha [rad], drag D [N]).

    mass [kg], speed [m/s], n_rotors [-].
    """
    w = weight(mass, g=g)
    d = drag(speed, drag_area(mass, coeff=coeff, mass_in_lb=mass_in_lb), rho=rho)
    return rotor_thrust(w, d, n_rotors), tilt_angle(w, d), d
