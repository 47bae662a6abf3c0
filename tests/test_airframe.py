"""Tests of hybridopt.components.{airframe, esc, structure} (ARL-CR-0850 Eqs 2-3, 49-53, 86, 104)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from helpers import assert_float_equals_casadi
from hypothesis import given, settings
from hypothesis import strategies as st

from hybridopt.components import airframe as af
from hybridopt.components import esc
from hybridopt.components import structure as st_
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.util import units

M = 500.0  # kg

# --- drag area (Eq 3, V6) -----------------------------------------------------------------------------------


def test_eq3_drag_area_500kg_by_hand():
    f = 0.015 * 0.6 * 500 ** (2 / 3)  # Eq 3, m in kg -> m^2
    assert af.drag_area(M) == pytest.approx(f, rel=1e-14)  # same arithmetic
    assert af.drag_area(M) == pytest.approx(0.0009 * 10 * 500 ** (2 / 3), rel=1e-14)
    assert af.drag_area(M) == pytest.approx(0.56696, rel=1e-5)  # 0.009 * 62.996 = 0.56696 m^2, 5 digits


def test_v6_drag_area_mass_in_lb():
    # V6: the fit evaluated with the mass in lb (1102.3 lb), result still used as m^2
    m_lb = M / 0.45359237
    assert af.drag_area(M, mass_in_lb=True) == pytest.approx(0.009 * m_lb ** (2 / 3), rel=1e-14)
    # ratio is (1/0.45359237)^(2/3) = 1.69391 for every mass (exact algebra)
    assert af.drag_area(M, mass_in_lb=True) / af.drag_area(M) == pytest.approx(
        (1 / units.LB) ** (2 / 3), rel=1e-14)
    assert (1 / units.LB) ** (2 / 3) == pytest.approx(1.69391, rel=1e-5)  # 6 digits


def test_drag_area_scaling():
    assert af.drag_area(8 * M) == pytest.approx(4 * af.drag_area(M), rel=1e-14)  # m^(2/3): 8 -> 4


# --- trim (Eq 2) --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("speed", [1.0, 10.0, 30.0, 60.0, 100.0])
@pytest.mark.parametrize(("mass", "n"), [(500.0, 4), (100.0, 4), (1500.0, 8)])
def test_trim_by_hand(speed, mass, n):
    w = mass * 9.81  # Eq 2-b
    d = 0.5 * 1.225 * 0.009 * mass ** (2 / 3) * speed**2  # Eq 2-c with Eq 3
    t, alpha, drag = af.trim(mass, speed, n)
    # Eq 2-a by hand: same arithmetic, round-off 1e-13
    assert drag == pytest.approx(d, rel=1e-13)
    assert t == pytest.approx(math.sqrt(w**2 + d**2) / n, rel=1e-13)
    assert alpha == pytest.approx(math.atan(d / w), rel=1e-13)
    # force balance of the tilted thrust: vertical = W, horizontal = D
    assert n * t * math.cos(alpha) == pytest.approx(w, rel=1e-13)
    assert n * t * math.sin(alpha) == pytest.approx(d, rel=1e-13)


def test_trim_at_zero_speed():
    t, alpha, d = af.trim(M, 0.0, 4)
    assert d == 0.0
    assert alpha == 0.0
    assert t == pytest.approx(M * 9.81 / 4, rel=1e-15)  # T = mg/N (Eq 16): 1226.25 N
    assert t == pytest.approx(1226.25, rel=1e-15)


def test_trim_components():
    assert af.weight(M) == pytest.approx(4905.0, rel=1e-15)  # Eq 2-b
    assert af.drag(30.0, 0.5) == pytest.approx(0.5 * 1.225 * 0.5 * 900, rel=1e-15)  # Eq 2-c
    assert af.rotor_thrust(3.0, 4.0, 5) == pytest.approx(1.0, rel=1e-15)  # sqrt(9+16)/5
    assert af.tilt_angle(1.0, 1.0) == pytest.approx(math.pi / 4, rel=1e-15)


def test_trim_v6_uses_larger_drag():
    _, a0, d0 = af.trim(M, 40.0, 4)
    _, a1, d1 = af.trim(M, 40.0, 4, mass_in_lb=True)
    assert d1 / d0 == pytest.approx((1 / units.LB) ** (2 / 3), rel=1e-13)  # V6 factor 1.6939
    assert a1 > a0


@settings(max_examples=200, deadline=None)
@given(mass=st.floats(1.0, 5000.0), speed=st.floats(0.0, 150.0), n=st.sampled_from([4, 6, 8]))
def test_trim_property(mass, speed, n):
    t, alpha, d = af.trim(mass, speed, n)
    assert t * n >= mass * P.g * (1 - 1e-15)  # thrust never below weight
    assert 0 <= alpha < math.pi / 2
    assert d >= 0


# --- ESC (Eqs 49-52) ----------------------------------------------------------------------------------------


def test_esc_mass_eq52_by_hand():
    # 10 kW: 0.052 * 10000 + 5.747 = 525.747 g (Eq 52)
    assert esc.mass(10e3) == pytest.approx((0.052 * 10000 + 5.747) * 1e-3, rel=1e-14)
    assert esc.mass(10e3) == pytest.approx(0.525747, rel=1e-14)
    assert esc.mass(0.0) == pytest.approx(5.747e-3, rel=1e-15)  # offset


def test_esc_input_and_output_power():
    assert esc.input_power(10e3) == pytest.approx(10e3 / 0.85, rel=1e-15)  # Eq 50, eta_esc = 0.85
    assert esc.input_power(10e3, efficiency=0.9) == pytest.approx(10e3 / 0.9, rel=1e-15)
    assert esc.output_power(2500.0, 4) == pytest.approx(10e3, rel=1e-15)  # Eq 49: N_r P_m,in
    # chain Eq 49 -> 50: P_b = N_r P_m,in / eta_esc (Eq 51-a)
    assert esc.input_power(esc.output_power(2500.0, 4)) == pytest.approx(4 * 2500 / 0.85, rel=1e-15)


# --- structure (Eqs 53/86/104) ------------------------------------------------------------------------------


def test_structural_mass_fraction():
    assert P.structural_fraction == 0.25  # Table 2
    assert st_.structural_mass(400.0) == pytest.approx(100.0, rel=1e-15)  # 0.25 * carried mass
    assert st_.structural_mass(400.0, fraction=1.0) == 400.0  # Sec 2.1.8 range 0.25..1.0
    # Eq 53 bracket by hand: (m_r + m_gb + m_m) N_r + m_esc + m_p + m_b
    bracket = (1.2 + 0.0 + 7.1) * 4 + 0.53 + 181.44 + 226.8
    assert st_.structural_mass(bracket) == pytest.approx(0.25 * bracket, rel=1e-15)


# --- float vs CasADi ----------------------------------------------------------------------------------------

CASES = [
    (af.drag_area, (M,)),
    (lambda m: af.drag_area(m, mass_in_lb=True), (M,)),
    (af.drag, (30.0, 0.57)),
    (af.weight, (M,)),
    (af.rotor_thrust, (4905.0, 300.0, 4)),
    (af.tilt_angle, (4905.0, 300.0)),
    (esc.output_power, (2500.0, 4)),
    (esc.input_power, (10e3,)),
    (esc.mass, (10e3,)),
    (st_.structural_mass, (400.0,)),
]
IDS = [getattr(c[0], "__name__", "f") + f"_{i}" for i, c in enumerate(CASES)]


@pytest.mark.parametrize("sym", [ca.SX, ca.MX], ids=["SX", "MX"])
@pytest.mark.parametrize(("fun", "args"), CASES, ids=IDS)
def test_float_equals_casadi(fun, args, sym):
    assert_float_equals_casadi(fun, args, sym)


@pytest.mark.parametrize("sym", [ca.SX, ca.MX], ids=["SX", "MX"])
@pytest.mark.parametrize("mass_in_lb", [False, True])
def test_trim_float_equals_casadi(sym, mass_in_lb):
    m, v, n = sym.sym("m"), sym.sym("v"), sym.sym("n")
    f = ca.Function("f", [m, v, n], list(af.trim(m, v, n, mass_in_lb=mass_in_lb)))
    for got, ref in zip(f(M, 35.0, 4.0), af.trim(M, 35.0, 4, mass_in_lb=mass_in_lb), strict=True):
        assert float(got) == pytest.approx(float(ref), rel=1e-12)  # round-off


def test_trim_numpy_arrays():
    speeds = np.array([0.0, 20.0, 40.0])
    t, alpha, d = af.trim(M, speeds, 4)
    assert t.shape == alpha.shape == d.shape == (3,)
    assert t[1] == pytest.approx(af.trim(M, 20.0, 4)[0], rel=1e-15)
