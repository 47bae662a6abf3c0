"""Structural mass (ARL-CR-0850 Eqs 53, 86, 104): a fixed fraction of everything the structure carries."""

from __future__ import annotations

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util.elementary import Scalar


def structural_mass(carried_mass: Scalar, *, fraction: float = _P.structural_fraction) -> Scalar:
    """m_s = f_sm * (sum of the non-structural masses incl. payload, battery and fuel) [kg].

    carried_mass [kg]: the bracket of Eq 53 (battery-electric), Eq 86 (IC engine) or Eq 104 (hybrid);
    fraction f_sm [-] (0.25, Tables 2/5/6).
    """
    return fraction * carried_mass


def equipment_mass(n_rotors: Scalar, *, fixed: float = _P.fixed_equipment_mass,
                   per_rotor: float = _P.arm_mass_per_rotor) -> Scalar:
    """m_eq = m_fe + N_r m_arm [kg]: the fixed equipment (avionics, landing gear, payload interface) and the
    arms/booms that the report's model has no mass for (issue 25; 0 with the report's parameters).

    n_rotors N_r [-]; fixed m_fe [kg]; per_rotor m_arm [kg per rotor]. The structure carries it: it is added
    to the bracket of Eqs 53/86/104 and to the empty mass.
    """
    return fixed + n_rotors * per_rotor
