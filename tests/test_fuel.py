"""Tests of hybridopt.components.fuel (ARL-CR-0850 Sec 3.1.6, Eqs 84-85)."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from hybridopt.components import fuel
from hybridopt.util import units


def test_15_lb_tank_by_hand():
    m_f = 15 * units.LB  # 6.80388555 kg
    # Eq 84: 6.80388555 kg / 720 kg/m^3 = 9.449841e-3 m^3 = 9.449841 L
    assert fuel.tank_volume(m_f) == pytest.approx(9.449841e-3, rel=1e-7)  # 7 digits written above
    # Eq 85: 42.72 * 9.449841 + 30.65 = 403.69721 + 30.65 = 434.34721 g
    assert fuel.tank_mass(m_f) == pytest.approx(0.43434721, rel=1e-7)  # 8 digits written above


def test_empty_tank_is_the_offset():
    assert fuel.tank_mass(0.0) == pytest.approx(30.65e-3, rel=1e-15)  # Eq 85 offset, 30.65 g


def test_overrides_and_arrays():
    m = np.array([1.0, 2.0, 4.0])
    np.testing.assert_allclose(fuel.tank_volume(m, density=800.0), m / 800.0, rtol=1e-15)
    # slope 1000 g/L at rho = 1000 kg/m^3: 1 g of tank per g of fuel -> m_ft = m_f + offset
    np.testing.assert_allclose(fuel.tank_mass(m, density=1000.0, slope=1000.0, offset=0.0), m, rtol=1e-12)


@pytest.mark.parametrize("sym", [ca.SX, ca.MX])
@pytest.mark.parametrize("fun", [fuel.tank_volume, fuel.tank_mass])
def test_float_equals_casadi(fun, sym):
    x = sym.sym("m")
    value = float(ca.Function("f", [x], [fun(x)])(6.8))
    assert value == pytest.approx(float(fun(6.8)), rel=1e-14)  # same formula, round-off
