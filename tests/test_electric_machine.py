"""Tests of hybridopt.components.electric_machine (ARL-CR-0850 Eqs 21-28, 89-96, 109-112; MODEL_NOTES E6/V5)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from helpers import assert_float_equals_casadi
from hypothesis import given, settings
from hypothesis import strategies as st

from hybridopt.components import electric_machine as em
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.util import units

A = P.generator_copper_coeff  # 0.25 1/(J s), E6
P_OUT = 100 * units.HP  # Figs 48-50 generator output power


def _bisect(f, lo: float, hi: float, n: int = 200) -> float:
    """Root of an increasing f on [lo, hi] by bisection."""
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


# --- generator torque and minimum speed (Eqs 109-112) -------------------------------------------------------


@pytest.mark.parametrize("p_out", [1e3, 20e3, P_OUT, 300e3])
@pytest.mark.parametrize("speed_factor", [1.0001, 1.1, 2.0, 10.0])
@pytest.mark.parametrize("a", [0.25, 0.658, 0.05])
def test_eq110_solves_eq109(p_out, speed_factor, a):
    omega = speed_factor * em.generator_min_speed(p_out, copper_coeff=a)
    # Eq 109 is increasing in TQ on the lower branch [0, Omega/(2a)]; solve it by bisection there
    tq_num = _bisect(lambda tq: em.generator_output_power(tq, omega, copper_coeff=a) - p_out, 0.0, omega / (2 * a))
    tq = em.generator_torque(p_out, omega, copper_coeff=a)
    # Eq 110 vs Eq 109: exact algebra; cancellation in Omega/2a - sqrt(...) near Omega_min costs ~4 digits
    assert tq == pytest.approx(tq_num, rel=1e-10)
    assert em.generator_output_power(tq, omega, copper_coeff=a) == pytest.approx(p_out, rel=1e-10)
    assert tq <= omega / (2 * a)  # lower root


def test_eq110_by_hand():
    omega = 400.0
    tq = 400 / 0.5 - math.sqrt(400**2 / 0.25 - P_OUT / 0.25)  # Eq 110, a = 0.25
    assert em.generator_torque(P_OUT, omega) == pytest.approx(tq, rel=1e-12)  # same arithmetic
    # the lower root tends to P/Omega as a -> 0 (no copper loss); a = 1e-8: rel 1e-6
    assert em.generator_torque(P_OUT, omega, copper_coeff=1e-8) == pytest.approx(P_OUT / omega, rel=1e-6)


@pytest.mark.parametrize("p_out", [1e3, P_OUT, 300e3])
def test_eq112_min_speed(p_out):
    w_min = em.generator_min_speed(p_out)
    assert w_min == pytest.approx(2 * math.sqrt(0.25 * p_out), rel=1e-14)  # Eq 112 by hand
    # discriminant of Eq 110 is zero there (relative to Omega^2/(4a^2), round-off 1e-12)
    assert w_min**2 / (4 * A**2) - p_out / A == pytest.approx(0, abs=1e-12 * w_min**2 / (4 * A**2))
    # at Omega_min the two roots merge: TQ = Omega/(2a), and the generator efficiency is 1/2
    assert em.generator_torque(p_out, w_min) == pytest.approx(w_min / (2 * A), rel=1e-6)  # sqrt of ~0
    tq = w_min / (2 * A)
    assert em.generator_output_power(tq, w_min) == pytest.approx(p_out, rel=1e-12)
    assert em.generator_efficiency(tq, w_min) == pytest.approx(0.5, rel=1e-12)


def test_eq112_below_min_speed_is_nan_or_complex():
    p_out = P_OUT
    w = 0.9 * em.generator_min_speed(p_out)
    with np.errstate(invalid="ignore"):
        assert math.isnan(em.generator_torque(p_out, w))
    x = ca.SX.sym("w")
    assert math.isnan(float(ca.Function("f", [x], [em.generator_torque(p_out, x)])(w)))
    # the discriminant itself is negative: no real torque delivers P_out at this speed
    assert w**2 / (4 * A**2) - p_out / A < 0
    # and the maximum output power at this speed, Omega^2/(4a), is below P_out
    assert em.generator_output_power(w / (2 * A), w) < p_out


def test_eq112_min_speed_100hp():
    # 2 sqrt(0.25 * 74570) = 273.08 rad/s = 2607.7 RPM (Figs 48-50 generator); 5 digits
    assert em.generator_min_speed(P_OUT) == pytest.approx(273.0751, rel=1e-6)
    assert em.generator_min_speed(P_OUT) / units.RPM == pytest.approx(2607.67, rel=1e-5)


# --- machine constants (Eqs 22-25, 90-93, E6, V5) -----------------------------------------------------------


@pytest.mark.parametrize("m", [0.5, 1.0, 3.2, 10.0])
def test_torque_constant_from_mass(m):
    # Eq 24: K_v = 170/m RPM/V; Eq 22: K = 1/K_v -> K = 30 m/(pi 170) N m/A (exact algebra, round-off)
    assert em.torque_constant(m) == pytest.approx(30 * m / (math.pi * 170), rel=1e-14)
    assert em.speed_constant(m) / units.RPM == pytest.approx(170 / m, rel=1e-14)
    assert em.speed_constant(m) * em.torque_constant(m) == pytest.approx(1.0, rel=1e-14)


def test_machine_mass_eq23():
    # Eq 23: 0.137 TQ^0.8587, by hand for 100 N m: 0.137 * 100^0.8587 = 7.14695 kg
    assert em.mass(100.0) == pytest.approx(0.137 * 100**0.8587, rel=1e-14)
    assert em.mass(100.0) == pytest.approx(7.14695, rel=1e-5)  # 6 digits of the value above
    assert em.mass(1.0) == pytest.approx(0.137, rel=1e-15)


@pytest.mark.parametrize(("k", "a", "tq"), [(0.0562, 0.25, 80.0), (0.2, 0.658, 150.0), (1.0, 0.05, 10.0)])
def test_resistance_and_copper_loss(k, a, tq):
    res = em.resistance(k, copper_coeff=a)
    assert res == pytest.approx(a * k**2, rel=1e-15)  # a = R/K^2 (E6)
    i = em.current(tq, k)
    assert i == pytest.approx(tq / k, rel=1e-15)  # Eq 21: TQ = K i
    # R i^2 = a K^2 (TQ/K)^2 = a TQ^2: exact algebra, round-off 1e-13
    assert res * i**2 == pytest.approx(em.copper_loss(tq, copper_coeff=a), rel=1e-13)
    assert em.copper_loss(tq, copper_coeff=a) == pytest.approx(a * tq**2, rel=1e-15)


def test_copper_coeff_from_b_r_e6_v5():
    # Eq 111 as printed: a = B_R (pi/30)^2 = 60000 * 0.0109662 = 657.97 (E6 quotes "658", 3 digits -> abs 0.5)
    assert em.copper_coeff_from_b_r() == pytest.approx(658.0, abs=0.5)
    assert em.copper_coeff_from_b_r() == pytest.approx(60000 * (math.pi / 30) ** 2, rel=1e-15)
    # V5: B_R read in milliohm -> 0.658 (same 3 digits -> abs 5e-4)
    assert em.copper_coeff_from_b_r(milliohm=True) == pytest.approx(0.658, abs=5e-4)
    assert em.copper_coeff_from_b_r(milliohm=True) == pytest.approx(em.copper_coeff_from_b_r() / 1000, rel=1e-15)
    # Eq 111 follows from Eq 25 and Eq 22 for any mass: R = B_R/K_v[RPM/V]^2, K = 30/(pi K_v[RPM/V])
    kv_rpm = 170 / 2.5
    r_ohm = 60000 / kv_rpm**2
    k = 30 / (math.pi * kv_rpm)
    assert r_ohm / k**2 == pytest.approx(em.copper_coeff_from_b_r(), rel=1e-13)  # exact algebra


def test_default_copper_coefficients():
    assert P.motor_copper_coeff == 0.25 and P.generator_copper_coeff == 0.25  # E6


# --- voltages and power balance (Eqs 21, 26-28, 89, 94-96, E12) ---------------------------------------------


@pytest.mark.parametrize(("m", "tq", "omega"), [(3.0, 80.0, 150.0), (1.0, 20.0, 600.0), (8.0, 300.0, 50.0)])
def test_motor_voltage_times_current_is_input_power(m, tq, omega):
    k = em.torque_constant(m)
    res = em.resistance(k)
    i = em.current(tq, k)
    v = em.motor_voltage(i, omega, k, res)
    # Eq 26/27 consistency: V i = TQ Omega + R i^2 = P_in (exact algebra, round-off 1e-12)
    assert v * i == pytest.approx(tq * omega + res * i**2, rel=1e-12)
    assert v * i == pytest.approx(em.motor_input_power(tq, omega), rel=1e-12)
    assert em.motor_efficiency(tq, omega) == pytest.approx(tq * omega / (v * i), rel=1e-12)  # Eq 28


@pytest.mark.parametrize(("m", "tq", "omega"), [(3.0, 80.0, 400.0), (5.0, 150.0, 600.0), (8.0, 30.0, 300.0)])
def test_generator_voltage_times_current_is_output_power(m, tq, omega):
    k = em.torque_constant(m)
    res = em.resistance(k, copper_coeff=P.generator_copper_coeff)
    i = em.current(tq, k)
    v = em.generator_voltage(i, omega, k, res)
    # E12 sign fix: V_g = K Omega - R i, so V i = TQ Omega - R i^2 = P_out (Eq 95); round-off 1e-12
    assert v * i == pytest.approx(em.generator_output_power(tq, omega), rel=1e-12)
    assert v * i == pytest.approx(tq * omega - res * i**2, rel=1e-12)
    # the printed Eq 89 sign (V = R i + K Omega) would give the motor's P_in instead, which is larger
    assert (res * i + k * omega) * i > em.generator_output_power(tq, omega)


@settings(max_examples=300, deadline=None)
@given(tq=st.floats(1e-3, 1e3), omega=st.floats(1.0, 3000.0), a=st.floats(1e-3, 1.0))
def test_motor_efficiency_property(tq, omega, a):
    eta = em.motor_efficiency(tq, omega, copper_coeff=a)
    assert 0 < eta <= 1
    p_in = em.motor_input_power(tq, omega, copper_coeff=a)
    assert p_in >= tq * omega  # P_in = P_out + a TQ^2
    assert p_in - tq * omega == pytest.approx(a * tq**2, rel=1e-9, abs=1e-9 * p_in)  # round-off of P_in


@settings(max_examples=300, deadline=None)
@given(tq=st.floats(1e-3, 1e3), omega=st.floats(1.0, 3000.0), a=st.floats(1e-3, 1.0))
def test_generator_output_below_input_property(tq, omega, a):
    p_out = em.generator_output_power(tq, omega, copper_coeff=a)
    assert p_out <= tq * omega
    if p_out > 0:  # the generator actually generates (TQ < Omega/a)
        assert 0 < em.generator_efficiency(tq, omega, copper_coeff=a) <= 1


def test_motor_efficiency_by_hand():
    # TQ 80 N m, 150 rad/s, a 0.25: 12000 / (12000 + 1600) = 0.882353 (Eq 28)
    assert em.motor_efficiency(80.0, 150.0) == pytest.approx(12000 / 13600, rel=1e-14)


# --- float vs CasADi ----------------------------------------------------------------------------------------

CASES = [
    (em.mass, (100.0,)),
    (em.speed_constant, (3.0,)),
    (em.torque_constant, (3.0,)),
    (em.resistance, (0.0562,)),
    (em.copper_loss, (80.0,)),
    (em.current, (80.0, 0.0562)),
    (em.motor_voltage, (1400.0, 150.0, 0.0562, 7.9e-4)),
    (em.generator_voltage, (1400.0, 400.0, 0.0562, 7.9e-4)),
    (em.motor_input_power, (80.0, 150.0)),
    (em.motor_efficiency, (80.0, 150.0)),
    (em.generator_output_power, (150.0, 600.0)),
    (em.generator_efficiency, (150.0, 600.0)),
    (em.generator_torque, (P_OUT, 600.0)),
    (em.generator_min_speed, (P_OUT,)),
]


@pytest.mark.parametrize("sym", [ca.SX, ca.MX], ids=["SX", "MX"])
@pytest.mark.parametrize(("fun", "args"), CASES, ids=[c[0].__name__ for c in CASES])
def test_float_equals_casadi(fun, args, sym):
    assert_float_equals_casadi(fun, args, sym)
