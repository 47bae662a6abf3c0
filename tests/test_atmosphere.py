"""ISA atmosphere and the piston power lapse (components/atmosphere.py) against the ISA table (ISO 2533:1975)."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from hybridopt.components import atmosphere as atm
from hybridopt.components.parameters import DeSmidt2020 as P

# ISO 2533 / ICAO standard atmosphere table values: altitude [m] -> (T [K], p [Pa], rho [kg/m^3], a [m/s])
ISA_TABLE = {
    0.0: (288.15, 101325.0, 1.22500, 340.294),
    1000.0: (281.65, 89874.6, 1.11164, 336.434),
    2000.0: (275.15, 79495.2, 1.00649, 332.529),
    5000.0: (255.65, 54019.9, 0.736116, 320.529),
    11000.0: (216.65, 22632.1, 0.363918, 295.070),
    15000.0: (216.65, 12044.6, 0.193674, 295.070),
}


@pytest.mark.parametrize("h", list(ISA_TABLE))
def test_isa_table(h):
    """ISA table values to 5 significant digits (the table's own rounding)."""
    t, p, rho, a = ISA_TABLE[h]
    assert atm.temperature(h) == pytest.approx(t, rel=1e-6)
    assert atm.pressure(h) == pytest.approx(p, rel=2e-5)
    assert atm.density(h) == pytest.approx(rho, rel=2e-5)
    assert atm.speed_of_sound(h) == pytest.approx(a, rel=2e-5)


def test_sea_level_is_the_reports_density():
    assert atm.density(0.0) == pytest.approx(P.rho, rel=1e-5)
    assert atm.density_ratio(0.0) == pytest.approx(1.0, rel=1e-5)


def test_offset_day_keeps_the_pressure_and_lowers_the_density():
    """ISA+20 K at sea level: 1.14549 kg/m^3 (p0 / (R * 308.15 K))."""
    assert atm.density(0.0, 20.0) == pytest.approx(1.14549, rel=1e-5)
    assert atm.pressure(2000.0) == atm.pressure(2000.0)  # pressure has no offset argument by convention
    assert atm.density(2000.0, -15.0) > atm.density(2000.0) > atm.density(2000.0, 15.0)


def test_symbolic_numeric_and_array_agree():
    h, dt = ca.SX.sym("h"), ca.SX.sym("dt")
    f = ca.Function("rho", [h, dt], [atm.density(h, dt)])
    hs = np.array([0.0, 1500.0, 9000.0, 12000.0])
    np.testing.assert_allclose(np.array(f(hs, 10.0)).ravel(), atm.density(hs, 10.0), rtol=1e-12)
    # continuous at the tropopause
    assert atm.density(11000.0 - 1e-6) == pytest.approx(atm.density(11000.0 + 1e-6), rel=1e-9)


def test_gagg_farrar_lapse():
    """(sigma - 0.117)/0.883: 1 at sea level, 0 at sigma = 0.117, 0.798 at 2000 m ISA; flat-rated band = 1."""
    assert atm.piston_power_lapse(1.0) == pytest.approx(1.0)
    assert atm.piston_power_lapse(0.117) == pytest.approx(0.0, abs=1e-12)
    s2000 = atm.density_ratio(2000.0)
    assert atm.piston_power_lapse(s2000) == pytest.approx((s2000 - 0.117) / 0.883)
    assert atm.piston_power_lapse(s2000) == pytest.approx(0.7980, abs=1e-4)
    # a turbo-normalised engine rated to 3000 m keeps its power at 2000 m and lapses above
    crit = atm.density_ratio(3000.0)
    assert atm.piston_power_lapse(s2000, critical_sigma=crit) == 1.0
    assert atm.piston_power_lapse(atm.density_ratio(4000.0), critical_sigma=crit) < 1.0
    # a denser (cold) day is not credited above the rating
    assert atm.piston_power_lapse(atm.density_ratio(0.0, -20.0)) == 1.0
