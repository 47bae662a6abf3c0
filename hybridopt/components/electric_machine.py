"""Permanent-magnet DC machine, one model for motors and generators (ARL-CR-0850 Secs 2.1.4, 4.1.5).

Steady state: torque TQ = K i, back-EMF K Omega, armature resistance R. The copper loss is R i^2 =
a TQ^2 with ``a = R/K^2`` [1/(J s)] (MODEL_NOTES E6: the report's Eq 111 value 658 is inconsistent with its
Table 6; a = 0.25 for motors and generator; variant V5 reads B_R in milliohms, a_m = 0.658).

Misprint found here (recorded in docs/model.md as E12): Eq 89 prints the generator voltage as
``V_g = R_g i_g + K_g Omega_g`` (the motor's Eq 21); with that sign Eq 95 (P_out = P_in - R i^2) does not
follow. The generator terminal voltage is ``V_g = K_g Omega_g - R_g i_g``.
"""

from __future__ import annotations

import math

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util import units
from hybridopt.util.elementary import Scalar, sqrt


def mass(torque_max: Scalar, *, coeff: float = _P.machine_mass_coeff, exponent: float = _P.machine_mass_exp
         ) -> Scalar:
    """Machine mass [kg] from its maximum design torque [N m] (Eqs 23/91: m = 0.137 TQ_max^0.8587)."""
    return coeff * torque_max**exponent


def speed_constant(mass_: Scalar, *, b_k: float = _P.machine_kv_coeff) -> Scalar:
    """Speed constant K_v [(rad/s)/V] from machine mass [kg] (Eqs 24/92: K_v[RPM/V] = B_K/m, B_K = 170)."""
    return b_k / mass_ * units.RPM


def torque_constant(mass_: Scalar, *, b_k: float = _P.machine_kv_coeff) -> Scalar:
    """Torque constant K = 1/K_v [N m/A] from machine mass [kg] (Eqs 22/24, 90/92: K = 30 m/(pi B_K))."""
    return 1 / speed_constant(mass_, b_k=b_k)


def resistance(torque_const: Scalar, *, copper_coeff: float = _P.motor_copper_coeff) -> Scalar:
    """Armature resistance R = a K^2 [ohm] (Eqs 25/93 through a = R/K^2, MODEL_NOTES E6).

    torque_const K [N m/A], copper_coeff a [1/(J s)].
    """
    return copper_coeff * torque_const**2


def copper_loss(torque: Scalar, *, copper_coeff: float = _P.motor_copper_coeff) -> Scalar:
    """Copper loss R i^2 = a TQ^2 [W] (Eqs 27/95). torque [N m], copper_coeff a [1/(J s)]."""
    return copper_coeff * torque**2


def current(torque: Scalar, torque_const: Scalar) -> Scalar:
    """Armature current i = TQ/K [A] (Eqs 21/89). torque [N m], torque_const [N m/A]."""
    return torque / torque_const


def motor_voltage(current_: Scalar, omega: Scalar, torque_const: Scalar, resistance_: Scalar) -> Scalar:
    """Motor terminal voltage V_m = R_m i_m + K_m Omega_m [V] (Eq 21). current [A], omega [rad/s]."""
    return resistance_ * current_ + torque_const * omega


def generator_voltage(current_: Scalar, omega: Scalar, torque_const: Scalar, resistance_: Scalar) -> Scalar:
    """Generator terminal voltage V_g = K_g Omega_g - R_g i_g [V] (Eq 89 with the sign fixed, E12)."""
    return torque_const * omega - resistance_ * current_


def motor_input_power(torque: Scalar, omega: Scalar, *, copper_coeff: float = _P.motor_copper_coeff
                      ) -> Scalar:
    """Electrical input power of a motor P_m,in = TQ Omega + a TQ^2 [W] (Eqs 26-27). torque [N m], omega [rad/s]."""
    return torque * omega + copper_loss(torque, copper_coeff=copper_coeff)


def motor_efficiency(torque: Scalar, omega: Scalar, *, copper_coeff: float = _P.motor_copper_coeff) -> Scalar:
    """Motor efficiency eta_m = P_out/P_in [-] (Eq 28)."""
    return torque * omega / motor_input_power(torque, omega, copper_coeff=copper_coeff)


def generator_output_power(torque: Scalar, omega: Scalar, *,
                           copper_coeff: float = _P.generator_copper_coeff) -> Scalar:
    """Electrical output power of a generator P_g,out = TQ_g Omega_g - a_g TQ_g^2 [W] (Eqs 94-95, 109)."""
    return torque * omega - copper_loss(torque, copper_coeff=copper_coeff)


def generator_efficiency(torque: Scalar, omega: Scalar, *,
                         copper_coeff: float = _P.generator_copper_coeff) -> Scalar:
    """Generator efficiency eta_g = P_g,out/P_g,in [-] (Eq 96)."""
    return generator_output_power(torque, omega, copper_coeff=copper_coeff) / (torque * omega)


def generator_torque(power_out: Scalar, omega: Scalar, *, copper_coeff: float = _P.generator_copper_coeff
                     ) -> Scalar:
    """Generator input torque [N m] delivering ``power_out`` [W] at ``omega`` [rad/s] (Eq 110, lower root).

    TQ_g = Omega/(2a) - sqrt(Omega^2/(4a^2) - P/a); real only above :func:`generator_min_speed`.
    """
    a = copper_coeff
    return omega / (2 * a) - sqrt(omega**2 / (4 * a**2) - power_out / a)


def generator_min_speed(power_out: Scalar, *, copper_coeff: float = _P.generator_copper_coeff) -> Scalar:
    """Minimum generator speed Omega_g,min = 2 sqrt(a P_out) [rad/s] that can deliver ``power_out`` (Eq 112)."""
    return 2 * sqrt(copper_coeff * power_out)


def copper_coeff_from_b_r(b_r: float = 60000.0, *, milliohm: bool = False) -> float:
    """a = R/K^2 [1/(J s)] implied by Eq 25's B_R [V^2 ohm/RPM^2] (Eq 111: a = B_R (pi/30)^2).

    As printed this is 658 (MODEL_NOTES E6); ``milliohm=True`` reads B_R in milliohm (variant V5: 0.658).
    """
    return b_r * (math.pi / 30) ** 2 * (1e-3 if milliohm else 1.0)
