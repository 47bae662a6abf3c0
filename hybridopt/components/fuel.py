"""Fuel tank volume and mass (ARL-CR-0850 Sec 3.1.6, Eqs 84-85; shared by the IC-engine and hybrid UAVs)."""

from __future__ import annotations

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util import units
from hybridopt.util.elementary import Scalar

_GRAM = 1e-3  # kg; Eq 85 is a fit in grams


def tank_volume(fuel_mass: Scalar, *, density: float = _P.fuel_density) -> Scalar:
    """Fuel tank volume V_ft = m_f,0 / rho_f [m^3] (Eq 84). fuel_mass m_f,0 [kg], density rho_f [kg/m^3]."""
    return fuel_mass / density


def tank_mass(fuel_mass: Scalar, *, density: float = _P.fuel_density, slope: float = _P.tank_mass_slope,
              offset: float = _P.tank_mass_offset) -> Scalar:
    """Fuel tank mass m_ft [kg] for a maximum fuel load (Eqs 84-85: m_ft[g] = 42.72 V_ft[L] + 30.65).

    fuel_mass m_f,0 [kg], density rho_f [kg/m^3], slope [g/L], offset [g] (the fit's own units). A zero
    fuel load still gives the 30.65 g offset: callers without a tank do not call this.
    """
    return (slope * tank_volume(fuel_mass, density=density) / units.LITRE + offset) * _GRAM
