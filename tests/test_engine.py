"""Tests of hybridopt.components.engine against the report's equations (ARL-CR-0850 Sec 3.1.4)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from hybridopt.components import engine as e
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.util import units

V_100HP = 100 * units.HP / P.engine_power_density  # the Fig 26/27 engine: P_e,max = 100 hp (Eq 69)
OMEGA = 4000 * units.RPM


def _golden_max(f, lo: float, hi: float, tol: float = 1e-10) -> float:
    """Argmax of a unimodal f on [lo, hi] by golden-section search (no scipy)."""
    r = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - r * (b - a), a + r * (b - a)
    while b - a > tol * (abs(a) + abs(b)):
        if f(c) > f(d):
            b, d = d, c
            c = b - r * (b - a)
        else:
            a, c = c, d
            d = a + r * (b - a)
    return 0.5 * (a + b)


def _bisect(f, lo: float, hi: float, n: int = 200) -> float:
    """Root of an increasing f on [lo, hi] by bisection."""
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


# --- float vs CasADi ----------------------------------------------------------------------------------------

# (function, positional arguments) at a representative operating point
CASES = [
    (e.max_power, (V_100HP,)),
    (e.engine_mass, (V_100HP,)),
    (e.stroke, (V_100HP,)),
    (e.displacement_for_stroke, (0.07,)),
    (e.piston_speed, (OMEGA, 0.07)),
    (e.engine_speed, (9.0, 0.07)),
    (e.redline_speed, (V_100HP,)),
    (e.max_cylinder_pressure, (V_100HP,)),
    (e.wot_torque, (OMEGA, V_100HP)),
    (e.torque, (OMEGA, 0.8, V_100HP)),
    (e.output_power, (OMEGA, 0.8, V_100HP)),
    (e.throttle_for_torque, (120.0, OMEGA, V_100HP)),
    (e.efficiency_map, (1.5, 0.7)),
    (e.efficiency, (OMEGA, 120.0, V_100HP)),
    (e.fuel_flow, (50e3, 0.3)),
    (e.fuel_flow_at, (OMEGA, 120.0, V_100HP)),
    (e.sizing_residual, (V_100HP, 120.0, OMEGA, 0.95)),
    (e.rising_branch_margin, (V_100HP, OMEGA, 0.95)),
    (e.peak_displacement, (OMEGA, 0.95)),
    (e.peak_torque, (OMEGA, 0.95)),
]


def _casadi_value(fun, args, sym):
    xs = [sym.sym(f"x{i}") for i in range(len(args))]
    return float(ca.Function("f", xs, [fun(*xs)])(*args))


@pytest.mark.parametrize(("fun", "args"), CASES, ids=[c[0].__name__ for c in CASES])
def test_float_equals_sx(fun, args):
    # same formula evaluated twice: agreement to round-off (rel 1e-12)
    assert _casadi_value(fun, args, ca.SX) == pytest.approx(float(fun(*args)), rel=1e-12)


@pytest.mark.parametrize(("fun", "args"), [c for c in CASES if c[0] in (e.torque, e.throttle_for_torque,
                                                                         e.efficiency, e.peak_torque)])
def test_float_equals_mx(fun, args):
    assert _casadi_value(fun, args, ca.MX) == pytest.approx(float(fun(*args)), rel=1e-12)  # round-off


def test_numpy_arrays_elementwise():
    omega = np.array([2000.0, 4000.0, 6000.0]) * units.RPM
    tq = e.torque(omega, 0.9, V_100HP)
    assert tq.shape == (3,)
    assert tq[1] == pytest.approx(e.torque(omega[1], 0.9, V_100HP), rel=1e-15)  # same arithmetic


# --- geometry and fits: hand numbers ------------------------------------------------------------------------


def test_100hp_engine_by_hand():
    v_litre = 100 / 86.7  # Eq 69: 1.153403 L
    assert V_100HP / units.LITRE == pytest.approx(v_litre, rel=1e-12)
    assert e.engine_mass(V_100HP) == pytest.approx(37.53 * v_litre, rel=1e-12)  # Eq 70: 43.287 kg
    # Eq 61, SB = 1, N_cyl = 4: S^3 = V/pi -> (1.153403e-3/pi)^(1/3) = 0.0716051 m
    assert e.stroke(V_100HP) == pytest.approx(0.0716051, rel=1e-6)  # 7 digits written above
    assert e.displacement_for_stroke(e.stroke(V_100HP)) == pytest.approx(V_100HP, rel=1e-14)
    # Sec 3.1.4 text: "about 1.05 Hp/lb" (two decimals quoted -> abs 0.005)
    hp_per_lb = e.max_power(V_100HP) / units.HP / (e.engine_mass(V_100HP) / units.LB)
    assert hp_per_lb == pytest.approx(1.05, abs=0.005)


def test_piston_speed_inverse_and_redline():
    s = e.stroke(V_100HP)
    assert e.engine_speed(e.piston_speed(OMEGA, s), s) == pytest.approx(OMEGA, rel=1e-15)  # round-off
    assert e.piston_speed(e.redline_speed(V_100HP), s) == pytest.approx(20.0, rel=1e-15)  # v_max = 20 m/s


# --- WOT map (Eqs 57-68) ------------------------------------------------------------------------------------


def test_wot_max_torque_at_v_tq():
    s = e.stroke(V_100HP)
    omega_star = _golden_max(lambda w: e.wot_torque(w, V_100HP), 10.0, 2000.0)
    # golden search to rel 1e-10 on a smooth maximum: argmax good to ~sqrt(eps) -> rel 1e-6
    assert e.piston_speed(omega_star, s) == pytest.approx(P.piston_speed_torque, rel=1e-6)
    # Eq 68 with Eq 60/62: TQ_max = p_cyl,max V_disp / (4 pi) (177.05 N m); algebraic identity -> rel 1e-12
    tq_max = e.wot_torque(e.engine_speed(P.piston_speed_torque, s), V_100HP)
    assert tq_max == pytest.approx(e.max_cylinder_pressure(V_100HP) * V_100HP / (4 * math.pi), rel=1e-12)
    assert tq_max == pytest.approx(177.046, rel=1e-5)  # 6 digits of the value above


def test_wot_max_power_at_v_p_is_p_emax():
    s = e.stroke(V_100HP)
    omega_star = _golden_max(lambda w: e.output_power(w, 1.0, V_100HP), 10.0, 2000.0)
    # Eq 65: v_P = 2 v_TQ = 12 m/s; argmax of a smooth maximum -> rel 1e-6
    assert e.piston_speed(omega_star, s) == pytest.approx(2 * P.piston_speed_torque, rel=1e-6)
    assert e.piston_speed(omega_star, s) == pytest.approx(P.piston_speed_power, rel=1e-6)
    # Eq 68: P = P_e,max = 100 hp at Omega_P (5027 RPM); exact up to round-off
    omega_p = e.engine_speed(P.piston_speed_power, s)
    assert e.output_power(omega_p, 1.0, V_100HP) == pytest.approx(100 * units.HP, rel=1e-12)
    assert omega_p / units.RPM == pytest.approx(5027.58, rel=1e-6)  # 6 digits of pi*12/S_e


def test_eq64_equals_eq67_at_wot_for_any_v_p():
    # the two printed forms negate numerator and denominator: identical even for v_P != 2 v_TQ
    omega = np.linspace(100, 1000, 19)
    for v_p in (12.0, 14.0, 16.0):
        a = e.wot_torque(omega, V_100HP, v_p=v_p)
        b = e.torque(omega, 1.0, V_100HP, v_p=v_p)
        np.testing.assert_allclose(a, b, rtol=1e-12)  # round-off


def test_d3_partial_throttle_identity():
    omega = np.linspace(50, 1200, 40)
    for beta in (0.05, 0.3, 0.7, 0.95, 1.0):
        lhs = e.torque(omega, beta, V_100HP)
        rhs = beta * e.wot_torque(omega / beta, V_100HP)  # Eq 66 applied to Eq 64
        np.testing.assert_allclose(lhs, rhs, rtol=1e-12, atol=1e-12)  # round-off


def test_map_torque_increases_with_throttle():
    betas = np.linspace(0.05, 1.0, 50)
    tq = e.torque(OMEGA, betas, V_100HP)
    assert np.all(np.diff(tq) > 0)  # dTQ/dbeta = K (4 pi^2 v_TQ^2 + S^2 Omega^2/beta^2) > 0


# --- Eq 75 (throttle) ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("v_litre", [0.2, 1.0, 3.0])
def test_eq75_matches_bisection_of_eq67(v_litre):
    v = v_litre * units.LITRE
    s = e.stroke(v)
    for v_pst in np.linspace(1.0, 20.0, 9):
        omega = e.engine_speed(v_pst, s)
        tq_wot = e.wot_torque(omega, v)
        for tq in np.linspace(-0.5, 1.0, 7) * tq_wot:
            beta_num = _bisect(lambda b, tq=tq, omega=omega: e.torque(omega, b, v) - tq, 1e-9, 10.0)
            beta = e.throttle_for_torque(tq, omega, v)
            assert beta > 0
            assert beta == pytest.approx(beta_num, rel=1e-9)  # bisection to ~1e-15, closed form round-off
        # WOT torque -> throttle exactly 1 (D2: exact inverse)
        assert e.throttle_for_torque(tq_wot, omega, v) == pytest.approx(1.0, rel=1e-12)


def test_eq75_round_trip():
    rng = np.random.default_rng(0)
    v = rng.uniform(0.1, 5.0, 200) * units.LITRE
    beta = rng.uniform(0.02, 1.0, 200)
    omega = e.engine_speed(rng.uniform(0.5, 20.0, 200), e.stroke(v))
    tq = e.torque(omega, beta, v)
    np.testing.assert_allclose(e.throttle_for_torque(tq, omega, v), beta, rtol=1e-9)  # cancellation margin
    tq2 = rng.uniform(1.0, 300.0, 200)
    b2 = e.throttle_for_torque(tq2, omega, v)
    np.testing.assert_allclose(e.torque(omega, b2, v), tq2, rtol=1e-9)  # torque(throttle(TQ)) == TQ


# --- efficiency and fuel (Eqs 71-73, D2) --------------------------------------------------------------------


def test_efficiency_at_named_points():
    s = e.stroke(V_100HP)
    w_tq, w_p = e.engine_speed(P.piston_speed_torque, s), e.engine_speed(P.piston_speed_power, s)
    # (vbar, pbar) = (1, 1): 0.08 + 0.019 + 0.615 - 0.003 + 0.003 - 0.34 = 0.374 (Eq 71 by hand)
    assert e.efficiency(w_tq, e.wot_torque(w_tq, V_100HP), V_100HP) == pytest.approx(0.374, rel=1e-12)
    # (2, 0.8): 0.08 + 0.038 + 0.492 - 0.012 + 0.0048 - 0.2176 = 0.3852 (Eq 71 by hand)
    assert e.efficiency(w_p, e.wot_torque(w_p, V_100HP), V_100HP) == pytest.approx(0.3852, rel=1e-12)
    # fuel flow at max power: 74570 W / (0.3852 * 43.71e6 J/kg) = 4.4290e-3 kg/s (Eq 72/73 by hand)
    tq_p = e.wot_torque(w_p, V_100HP)
    assert e.fuel_flow_at(w_p, tq_p, V_100HP) == pytest.approx(74570 / (0.3852 * 43.71e6), rel=1e-12)
    assert e.fuel_flow_at(w_p, tq_p, V_100HP) == pytest.approx(4.4290e-3, rel=1e-4)  # 5 digits above


def _useful_map_grid():
    """(omega, torque, V) over 0.1-5 L, v_pst 0.5-20 m/s, beta 0.05-1, positive torque only."""
    v, v_pst, beta = np.meshgrid(np.geomspace(0.1, 5.0, 12) * units.LITRE, np.linspace(0.5, 20.0, 40),
                                 np.linspace(0.05, 1.0, 20), indexing="ij")
    omega = e.engine_speed(v_pst, e.stroke(v))
    tq = e.torque(omega, beta, v)
    keep = tq > 0
    return omega[keep], tq[keep], v[keep]


def test_efficiency_and_fuel_flow_over_useful_map():
    omega, tq, v = _useful_map_grid()
    assert omega.size > 1000
    eta = e.efficiency(omega, tq, v)
    # Eq 71 peaks at 0.40 (vbar 3.63, pbar 0.92); positive for vbar <= 20/6, 0 <= pbar <= 1
    assert np.all(eta > 0) and np.all(eta < 0.5)
    assert np.all(e.fuel_flow_at(omega, tq, v) > 0)


@settings(max_examples=300, deadline=None)
@given(v_litre=st.floats(0.05, 10.0), v_pst=st.floats(0.1, 20.0), beta=st.floats(0.01, 1.0))
def test_efficiency_property_feasible_map(v_litre, v_pst, beta):
    v = v_litre * units.LITRE
    omega = e.engine_speed(v_pst, e.stroke(v))
    tq = e.torque(omega, beta, v)
    assume(tq > 0)
    eta = e.efficiency(omega, tq, v)
    assert 0 < eta <= 1
    assert omega * tq <= e.fuel_flow_at(omega, tq, v) * P.fuel_lhv * (1 + 1e-12)  # P_e <= P_fuel, round-off


# --- sizing (Fig 28, D1) ------------------------------------------------------------------------------------


def test_sizing_recovers_the_100hp_engine():
    s = e.stroke(V_100HP)
    for v_pst in (P.piston_speed_torque, P.piston_speed_power):  # both < 16 m/s: rising branch
        omega = e.engine_speed(v_pst, s)
        r = e.size_displacement(float(e.wot_torque(omega, V_100HP)), float(omega), 1.0)
        assert r.feasible and r.reason == ""
        assert r.displacement == pytest.approx(V_100HP, rel=1e-10)  # bisection rtol 1e-13, slope O(1)
        assert r.max_power == pytest.approx(100 * units.HP, rel=1e-10)
        assert r.mass == pytest.approx(e.engine_mass(V_100HP), rel=1e-10)
        assert r.stroke == pytest.approx(s, rel=1e-10)


@pytest.mark.parametrize(("tq", "rpm", "beta"), [(10.0, 3000, 0.95), (100.0, 5000, 0.95), (150.0, 2000, 0.5),
                                                 (500.0, 1500, 1.0), (0.01, 12000, 0.3)])
def test_sizing_reproduces_torque_and_is_smaller_root(tq, rpm, beta):
    omega = rpm * units.RPM
    r = e.size_displacement(tq, omega, beta)
    assert r.feasible
    assert e.torque(omega, beta, r.displacement) == pytest.approx(tq, rel=1e-9)  # bisection rtol 1e-13
    assert abs(e.sizing_residual(r.displacement, tq, omega, beta)) < 1e-9 * tq
    assert e.rising_branch_margin(r.displacement, omega, beta) >= 0
    # the other (falling-branch) root lies above the peak; map torque < 0 at 8x the peak displacement
    v_peak = e.peak_displacement(omega, beta)
    assert e.torque(omega, beta, 8 * v_peak) < 0
    v_big = _bisect(lambda x: tq - e.torque(omega, beta, x), v_peak, 8 * v_peak)
    assert e.torque(omega, beta, v_big) == pytest.approx(tq, rel=1e-9)
    assert r.displacement < v_peak < v_big
    assert e.rising_branch_margin(v_big, omega, beta) < 0


def test_peak_torque_is_the_map_maximum_over_displacement():
    omega, beta = 5000 * units.RPM, 0.95
    v_star = _golden_max(lambda x: e.torque(omega, beta, x), 1e-5, 1e-1)
    # D1: v_pst/beta = 16 m/s at the peak (8/3 v_TQ)
    v_peak = e.peak_displacement(omega, beta)
    assert e.piston_speed(omega, e.stroke(v_peak)) / beta == pytest.approx(16.0, rel=1e-12)  # round-off
    assert e.rising_branch_margin(v_peak, omega, beta) == pytest.approx(0, abs=1e-12)
    assert v_star == pytest.approx(v_peak, rel=1e-5)  # golden-search argmax good to ~sqrt(tol)
    assert e.peak_torque(omega, beta) == pytest.approx(e.torque(omega, beta, v_star), rel=1e-10)


def test_sizing_at_the_peak_and_infeasible_points():
    omega, beta = 5000 * units.RPM, 0.95
    tq_peak = float(e.peak_torque(omega, beta))  # 196.7 N m
    r = e.size_displacement(tq_peak, omega, beta)
    assert r.feasible
    # flat maximum: relative displacement error ~ sqrt(round-off) -> rel 1e-5
    assert r.displacement == pytest.approx(e.peak_displacement(omega, beta), rel=1e-5)
    # just above the peak: no engine of any size gives this torque at this speed (D1)
    bad = e.size_displacement(1.01 * tq_peak, omega, beta)
    assert not bad.feasible and "exceeds" in bad.reason
    assert all(math.isnan(x) for x in (bad.displacement, bad.stroke, bad.max_power, bad.mass))
    # high torque at high speed: 100 N m at 8000 RPM (the largest engine gives 30 N m there)
    assert not e.size_displacement(100.0, 8000 * units.RPM, 0.95).feasible
    # high torque at low speed IS feasible (peak torque ~ 1/omega^4): a big slow engine
    assert e.size_displacement(2000.0, 1000 * units.RPM, 0.95).feasible
    assert not e.size_displacement(0.0, omega, beta).feasible
    assert not e.size_displacement(-5.0, omega, beta).feasible


def test_peak_torque_scales_as_inverse_fourth_power_of_speed():
    # TQ_peak ~ beta S*^4 with S* ~ beta/omega (Eqs 61, 62, 67, 69): omega^-4 beta^5; exact, round-off
    ratio = e.peak_torque(2000.0 * units.RPM, 0.9) / e.peak_torque(4000.0 * units.RPM, 0.9)
    assert ratio == pytest.approx(16.0, rel=1e-12)
    assert e.peak_torque(OMEGA, 0.5) / e.peak_torque(OMEGA, 1.0) == pytest.approx(0.5**5, rel=1e-12)


@pytest.mark.parametrize(("tq", "omega", "beta"), [(10.0, 0.0, 0.9), (10.0, 300.0, 0.0), (10.0, 300.0, 1.2),
                                                   (math.nan, 300.0, 0.9)])
def test_sizing_rejects_invalid_inputs(tq, omega, beta):
    with pytest.raises(ValueError):
        e.size_displacement(tq, omega, beta)
