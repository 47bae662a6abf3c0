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
