"""Single-stage spur gearbox: kinematics, efficiency and AGMA contact-stress mass (ARL-CR-0850 Sec 2.1.5).

Ratio convention (Eqs 29/30, 97/98 with MODEL_NOTES E5): ``n = output speed / input speed``, so a reduction
has ``n < 1``; ``TQ_out = eta TQ_in / n``.
"""

from __future__ import annotations

import math

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.components.parameters import Parameters
from hybridopt.util.elementary import Scalar, cos, sin, sqrt


def contact_coefficient(modulus: float = _P.gear_modulus, poisson: float = _P.gear_poisson) -> Scalar:
    """Hertzian contact stress coefficient C_p [sqrt(Pa)] (Eq 34).

    modulus: elastic modulus E [Pa]; poisson: Poisson's ratio nu [-].
    """
    return sqrt(modulus / (2 * math.pi * (1 - poisson**2)))


def gear_mass_constant(*, density: float = _P.gear_density, modulus: float = _P.gear_modulus,
                       poisson: float = _P.gear_poisson,
                       contact_strength: float = _P.gear_contact_strength * _P.gear_strength_modifier,
                       pressure_angle: float = _P.pressure_angle,
                       service_factor: float = _P.gear_service_factor) -> Scalar:
    """rho_g pi kappa [kg/(N m)]: mass of a gear pair per unit input torque (Eqs 32-37, MODEL_NOTES E7).

    kappa = C_p^2 / (sbar_fc^2 cos(phi) sin(phi)) Ko Kd Ks Kf Cf. density rho_g [kg/m^3], modulus E [Pa],
    poisson nu [-], contact_strength modified contact strength sbar_fc (Eq 36) [Pa], pressure_angle phi
    [rad], service_factor Ko Kd Ks Kf Cf [-]. The report's parameters give 0.01123 kg/(N m).
    """
    cp2 = modulus / (2 * math.pi * (1 - poisson**2))
    kappa = cp2 / (contact_strength**2 * cos(pressure_angle) * sin(pressure_angle)) * service_factor
    return density * math.pi * kappa



def mass_constant_of(params: Parameters) -> float:
    """rho_g pi kappa [kg/(N m)] of :func:`gear_mass_constant` for the gear parameters of ``params`` (Eqs
    37/77/78/99/100, MODEL_NOTES E7): 0.01123 for the report's."""
    return float(gear_mass_constant(
        density=params.gear_density, modulus=params.gear_modulus, poisson=params.gear_poisson,
        contact_strength=params.gear_contact_strength * params.gear_strength_modifier,
        pressure_angle=params.pressure_angle, service_factor=params.gear_service_factor))


_K_GEAR = gear_mass_constant()


def stage_mass(torque_in: Scalar, ratio: Scalar, *, k_gear: float = _K_GEAR) -> Scalar:
    """Mass [kg] of a single spur-gear stage of ratio ``ratio`` carrying input torque ``torque_in`` (Eq 37).

    m_gb = rho_g pi kappa (1 + n)(1 + 1/n^2) TQ_in. torque_in [N m] (the stage's design input torque),
    ratio n [-] (output/input speed), k_gear rho_g pi kappa [kg/(N m)]. A ratio of exactly 1 is no gearbox
    (mass dropout, Eq 37 second line, MODEL_NOTES D4): callers model that as a separate branch instead of
    calling this function, so that the formula stays smooth for the NLP.
    """
    return k_gear * (1 + ratio) * (1 + 1 / ratio**2) * torque_in


def stage_mass_or_dropout(torque_in: float, ratio: float, *, k_gear: float = _K_GEAR) -> float:
    """Eq 37 with its exact-1 dropout for numeric use: 0 kg if ``ratio == 1`` else :func:`stage_mass`."""
    return 0.0 * torque_in if ratio == 1 else stage_mass(torque_in, ratio, k_gear=k_gear)


def stage_efficiency(ratio: float, *, eta: float = _P.gear_efficiency,
                     eta_unit: float = _P.unit_ratio_efficiency) -> float:
    """Efficiency of a stage [-]: ``eta`` (0.97, Table 2) for a real gearbox, ``eta_unit`` (1, D4) if ratio == 1."""
    return eta_unit if ratio == 1 else eta


def output_speed(speed_in: Scalar, ratio: Scalar) -> Scalar:
    """Output speed [rad/s] = n * input speed [rad/s] (Eqs 29/76/97-E5/98-E5)."""
    return ratio * speed_in


def output_torque(torque_in: Scalar, ratio: Scalar, eta: Scalar = _P.gear_efficiency) -> Scalar:
    """Output torque [N m] = eta TQ_in / n (Eqs 30/97/98). torque_in [N m], ratio [-], eta [-]."""
    return eta * torque_in / ratio


def input_torque(torque_out: Scalar, ratio: Scalar, eta: Scalar = _P.gear_efficiency) -> Scalar:
    """Input torque [N m] needed for output torque ``torque_out`` [N m]: n TQ_out / eta (Eq 30 inverted)."""
    return ratio * torque_out / eta
