"""Electronic speed controller (ARL-CR-0850 Sec 2.1.7 and 4.1.9, Eqs 49-52, 101)."""

from __future__ import annotations

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util.elementary import Scalar


def output_power(motor_input_power: Scalar, n_rotors: Scalar) -> Scalar:
    """ESC output power P_esc,out = N_r P_m,in [W] (Eq 49). motor_input_power [W] per motor."""
    return n_rotors * motor_input_power


def input_power(power_out: Scalar, *, efficiency: float = _P.esc_efficiency) -> Scalar:
    """ESC input power P_esc,in = P_esc,out / eta_esc [W] (Eq 50). power_out [W], efficiency [-]."""
    return power_out / efficiency


def mass(power_out: Scalar, *, slope: float = _P.esc_mass_slope, offset: float = _P.esc_mass_offset) -> Scalar:
    """ESC mass [kg] from its design output power [W] (Eq 52: m[g] = 0.052 P[W] + 5.747)."""
    return (slope * power_out + offset) * 1e-3
