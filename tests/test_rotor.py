"""Tests of hybridopt.components.rotor against ARL-CR-0850 Sec 2.1.1-2.1.3 (Eqs 4-20, MODEL_NOTES E1-E3)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from helpers import assert_float_equals_casadi
from hypothesis import given, settings
from hypothesis import strategies as st

from hybridopt.components import airframe as af
from hybridopt.components import rotor as r
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.util import units

M = 500.0  # kg, a medium quad (Sec 2.2 scale)
N = 4
T_H = M * P.g / N  # Eq 16
A_H = r.hover_disk_area(M, N)  # Eq 17: 4.1176 m^2
R_H = r.radius_from_area(A_H)  # Eq 18: 1.1448 m
K_BLADE = P.lift_slope * P.solidity


def _bisect(f, lo: float, hi: float, n: int = 200) -> float:
    """Root of an increasing f on [lo, hi] by bisection."""
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def _eq15_ct(theta: float = P.theta_75) -> float:
    """C_T,h solving Eq 15-a by bisection (f increasing in C_T; root below a_L sigma theta/6)."""
    return _bisect(lambda c: c - K_BLADE / 2 * (theta / 3 - 0.5 * math.sqrt(c / 2)), 0.0, K_BLADE * theta / 6)


def _operating_point(mass: float, speed: float, area: float, n: int = N, equation: str = "derived"):
    """Trimmed fixed-pitch point: (T, alpha, D, v_i, v_t) from Eqs 2-5 and 14."""
    t, alpha, d = af.trim(mass, speed, n)
    vi = r.induced_velocity(t, area, speed, alpha, equation=equation)
    vt = r.fixed_pitch_tip_speed(t, vi, area, speed, alpha)
    return t, alpha, d, vi, vt


# --- hover sizing (Eqs 15-19) -------------------------------------------------------------------------------


@pytest.mark.parametrize(("mass", "n", "theta_deg"), [(500.0, 4, 10.0), (100.0, 4, 10.0), (1200.0, 8, 10.0),
                                                      (500.0, 6, 6.0), (500.0, 4, 14.0)])
def test_eq17_equals_eq15_solved_numerically(mass, n, theta_deg):
    theta = math.radians(theta_deg)
    ct = _eq15_ct(theta)
    area = (mass * P.g / n) / (P.rho * ct * P.tip_speed_hover**2)  # Eq 15-b with Eq 16
    # Eq 17 vs Eq 15: exact algebra; bisection to machine precision -> rel 1e-10
    assert r.hover_disk_area(mass, n, theta_75=theta) == pytest.approx(area, rel=1e-10)
    assert r.hover_thrust_coefficient(theta_75=theta) == pytest.approx(ct, rel=1e-10)


def test_hover_thrust_coefficient_consistent_with_eq17():
    ct = r.hover_thrust_coefficient()
    assert ct == pytest.approx(0.0086506, rel=1e-5)  # 5 digits of the value for Table 2's blade
    # Eq 15-b at the Eq 17 area: exact algebra, round-off 1e-12
    assert r.thrust_coefficient(T_H, A_H, P.tip_speed_hover) == pytest.approx(ct, rel=1e-12)
    # Eq 15-a holds for the closed form (residual at round-off of C_T ~ 1e-2 -> abs 1e-15)
    assert ct - K_BLADE / 2 * (P.theta_75 / 3 - 0.5 * math.sqrt(ct / 2)) == pytest.approx(0, abs=1e-15)


def test_hover_disk_area_scaling():
    # Eq 17 is linear in m/N and ~ 1/v_t^2: exact algebra, round-off 1e-12
    assert r.hover_disk_area(2 * M, N) == pytest.approx(2 * A_H, rel=1e-12)
    assert r.hover_disk_area(M, 2 * N) == pytest.approx(A_H / 2, rel=1e-12)
    assert r.hover_disk_area(M, N, 2 * P.tip_speed_hover) == pytest.approx(A_H / 4, rel=1e-12)
    assert A_H == pytest.approx(4.117576, rel=1e-6)  # 7 digits of the value above
    assert r.disk_area(R_H) == pytest.approx(A_H, rel=1e-14)  # Eq 8 inverts Eq 18


@pytest.mark.parametrize(("mass", "n"), [(500.0, 4), (150.0, 4), (900.0, 8)])
def test_eq19_hover_torque_equals_eqs_12_13(mass, n):
    area = r.hover_disk_area(mass, n)
    radius = r.radius_from_area(area)
    t = mass * P.g / n
    vi = r.hover_induced_velocity(t, area)
    omega = P.tip_speed_hover / radius  # Eq 18
    p = r.power(t, vi, P.tip_speed_hover, area, 0.0, 0.0, 0.0, n)  # Eq 12, speed 0
    # Eq 19 vs Eqs 12-13: exact algebra -> round-off 1e-12
    assert r.hover_torque(mass, n, radius) == pytest.approx(r.torque(p, omega), rel=1e-12)
    assert r.hover_power(mass, n, radius) == pytest.approx(p, rel=1e-12)  # Eq 105-c


def test_hover_power_by_hand():
    # P = T v_i + sigma Cd0/8 rho A v_t^3 with v_i = sqrt(T/(2 rho A)): Eq 12 at hover, by hand (round-off)
    vi = math.sqrt(T_H / (2 * 1.225 * A_H))
    p = T_H * vi + 0.12 * 0.008 / 8 * 1.225 * A_H * 167.64**3
    assert r.hover_power(M, N, R_H) == pytest.approx(p, rel=1e-12)


# --- induced velocity (Eqs 4-5, E1, V1) ---------------------------------------------------------------------


@pytest.mark.parametrize("speed", [0.0, 1.0, 5.0, 15.0, 30.0, 60.0, 100.0])
@pytest.mark.parametrize("alpha_deg", [0.0, 2.0, 10.0, 30.0])
def test_induced_velocity_satisfies_eq4(speed, alpha_deg):
    alpha = math.radians(alpha_deg)
    vi = r.induced_velocity(T_H, A_H, speed, alpha)
    assert vi > 0
    # root of the E1-fixed Eq 5 (np.roots, companion-matrix eigenvalues): rel 1e-10 on the thrust
    assert r.momentum_thrust(vi, A_H, speed, alpha) == pytest.approx(T_H, rel=1e-10)
    scale = T_H**2 / (4 * P.rho**2 * A_H**2)
    assert abs(r.induced_velocity_residual(vi, T_H, A_H, speed, alpha)) < 1e-10 * scale


def test_induced_velocity_in_hover():
    vi = r.induced_velocity(T_H, A_H, 0.0, 0.0)
    # Eq 4 at v = 0: v_i = sqrt(T/(2 rho A)); quartic root of a pure power -> round-off, 1e-12
    assert vi == pytest.approx(math.sqrt(T_H / (2 * P.rho * A_H)), rel=1e-12)
    assert vi == pytest.approx(r.hover_induced_velocity(T_H, A_H), rel=1e-12)
    assert vi == pytest.approx(11.02518, rel=1e-6)  # 7 digits of the value above
    # in hover the as-printed Eq 5 coincides (the misprinted term is multiplied by v = 0)
    assert r.induced_velocity(T_H, A_H, 0.0, 0.0, equation="as_printed") == pytest.approx(vi, rel=1e-12)


def test_induced_velocity_falls_with_speed():
    vis = [r.induced_velocity(T_H, A_H, v, 0.05) for v in np.linspace(0, 80, 17)]
    assert np.all(np.diff(vis) < 0)
    # high-speed limit of Eq 4: v_i -> T/(2 rho A v) (Glauert); 100 m/s is ~9x v_h -> within 2 %
    assert r.induced_velocity(T_H, A_H, 100.0, 0.0) == pytest.approx(T_H / (2 * P.rho * A_H * 100.0), rel=0.02)


def test_as_printed_variant_differs():
    # V1: Eq 5 as printed has v v_i^2 instead of v^2 v_i^2; at 30 m/s the roots differ strongly
    speed, alpha = 30.0, 0.06
    vi_d = r.induced_velocity(T_H, A_H, speed, alpha)
    vi_p = r.induced_velocity(T_H, A_H, speed, alpha, equation="as_printed")
    assert vi_p > 2 * vi_d  # 9.66 vs 3.99 m/s
    assert vi_d == pytest.approx(3.98545, rel=1e-5)  # 6 digits of the computed roots
    assert vi_p == pytest.approx(9.66482, rel=1e-5)
    # each is a root of its own quartic (companion-matrix root, rel 1e-10 of the constant term)
    scale = T_H**2 / (4 * P.rho**2 * A_H**2)
    assert abs(r.induced_velocity_residual(vi_p, T_H, A_H, speed, alpha, equation="as_printed")) < 1e-10 * scale
    assert abs(r.induced_velocity_residual(vi_p, T_H, A_H, speed, alpha)) > 0.1 * scale
    # and the as-printed root does NOT satisfy momentum theory (Eq 4)
    assert r.momentum_thrust(vi_p, A_H, speed, alpha) > 1.5 * T_H
    # residual difference is exactly (v^2 - v) v_i^2 (round-off)
    x = 7.0
    diff = (r.induced_velocity_residual(x, T_H, A_H, speed, alpha)
            - r.induced_velocity_residual(x, T_H, A_H, speed, alpha, equation="as_printed"))
    assert diff == pytest.approx((speed**2 - speed) * x**2, rel=1e-9)


def test_bad_induced_velocity_variant_raises():
    with pytest.raises(ValueError, match="derived"):
        r.induced_velocity_residual(5.0, T_H, A_H, 10.0, 0.0, equation="printed")


def test_bad_variant_raises_in_induced_velocity():
    with pytest.raises(ValueError, match="derived"):
        r.induced_velocity(T_H, A_H, 30.0, 0.06, equation="printed")


# --- momentum and blade-element C_T (Eqs 6-11, E2) ----------------------------------------------------------


@pytest.mark.parametrize(("vi", "vt", "speed", "alpha"), [(11.0, 167.64, 0.0, 0.0), (4.0, 133.0, 30.0, 0.06),
                                                          (2.0, 300.0, 80.0, 0.4), (6.0, 150.0, 10.0, -0.1)])
def test_momentum_thrust_coefficient_is_eq10(vi, vt, speed, alpha):
    mu = speed * math.cos(alpha) / vt  # Eq 9
    lam_i = vi / vt  # E2: Eq 10's leading factor is the induced inflow
    lam = (speed * math.sin(alpha) + vi) / vt  # Eq 9 total inflow = mu tan(alpha) + lambda_i
    ct = 2 * lam_i * math.sqrt(mu**2 + (mu * math.tan(alpha) + lam_i) ** 2)  # Eq 10 as printed, E2 reading
    assert r.momentum_thrust_coefficient(vi, vt, speed, alpha) == pytest.approx(ct, rel=1e-12)  # round-off
    assert r.advance_ratio(vt, speed, alpha) == pytest.approx(mu, rel=1e-14)
    assert r.inflow_ratio(vi, vt, speed, alpha) == pytest.approx(lam, rel=1e-14)
    # Eq 10 is Eq 4 made dimensionless by rho A v_t^2 (Eq 6): exact algebra, round-off
    t = r.momentum_thrust(vi, A_H, speed, alpha)
    assert r.thrust_coefficient(t, A_H, vt) == pytest.approx(ct, rel=1e-12)


@pytest.mark.parametrize(("vt", "theta", "vi", "speed", "alpha"), [
    (167.64, P.theta_75, 11.0, 0.0, 0.0), (133.0, P.theta_75, 4.0, 30.0, 0.06), (250.0, 0.2, 2.0, 80.0, 0.4),
    (100.0, 0.05, 3.0, 20.0, -0.05)])
def test_blade_element_thrust_is_eq11_times_rho_a_vt2(vt, theta, vi, speed, alpha):
    mu = r.advance_ratio(vt, speed, alpha)
    lam = r.inflow_ratio(vi, vt, speed, alpha)
    ct = 5.7 * 0.12 / 2 * (theta / 3 * (1 + 1.5 * mu**2) - lam / 2)  # Eq 11 by hand
    assert r.blade_element_thrust_coefficient(theta, mu, lam) == pytest.approx(ct, rel=1e-12)
    t = r.blade_element_thrust(vt, theta, vi, A_H, speed, alpha)
    assert t == pytest.approx(ct * P.rho * A_H * vt**2, rel=1e-12)  # multiplied out: exact algebra, round-off
    # trim residual is BET thrust minus the required thrust
    assert r.trim_residual(1000.0, vt, theta, vi, A_H, speed, alpha) == pytest.approx(t - 1000.0, rel=1e-12)


# --- fixed-pitch trim (Eq 14, E3) ---------------------------------------------------------------------------


@pytest.mark.parametrize("speed", [0.0, 5.0, 15.0, 25.0, 40.0, 60.0, 90.0])
@pytest.mark.parametrize(("mass", "n"), [(500.0, 4), (200.0, 4), (1000.0, 8)])
def test_fixed_pitch_tip_speed_trims(speed, mass, n):
    area = r.hover_disk_area(mass, n)
    t, alpha, _, vi, vt = _operating_point(mass, speed, area, n)
    assert vt > 0
    # quadratic root: residual at round-off of the largest term (k theta/3 v_t^2 ~ T) -> 1e-9 T
    assert abs(r.trim_residual(t, vt, P.theta_75, vi, area, speed, alpha)) < 1e-9 * t
    assert r.trim_branch_margin(vt, vi, speed, alpha) >= 0
    # and the two C_T forms agree there (E2: BET = momentum)
    mu, lam = r.advance_ratio(vt, speed, alpha), r.inflow_ratio(vi, vt, speed, alpha)
    assert r.blade_element_thrust_coefficient(P.theta_75, mu, lam) == pytest.approx(
        r.momentum_thrust_coefficient(vi, vt, speed, alpha), rel=1e-9)


def test_fixed_pitch_tip_speed_at_hover_is_design_tip_speed():
    vi = r.hover_induced_velocity(T_H, A_H)
    # Eq 17 consistency: the rotor sized for v_t,h at theta_75 hovers at v_t,h; exact algebra, round-off 1e-12
    assert r.fixed_pitch_tip_speed(T_H, vi, A_H, 0.0, 0.0) == pytest.approx(P.tip_speed_hover, rel=1e-12)
    assert r.fixed_pitch_tip_speed(T_H, vi, A_H, 0.0, 0.0) == pytest.approx(550 * units.FT, rel=1e-12)


def test_fixed_pitch_tip_speed_nan_when_untrimmable():
    # tiny thrust at high speed: the 3/2 mu^2 theta term alone exceeds C_T for every v_t (discriminant < 0)
    assert math.isnan(r.fixed_pitch_tip_speed(1.0, 0.01, 1.0, 80.0, 0.0))
    # upflow (v_z < 0) with a0 > 0: both roots negative -> no trim
    assert math.isnan(r.fixed_pitch_tip_speed(1.0, 0.01, 1.0, 80.0, -0.5))


def test_fixed_pitch_tip_speed_zero_pitch():
    # theta = 0: BET thrust = -k v_z v_t/2 < 0 for v_z > 0, so no trim exists -> NaN
    assert math.isnan(r.fixed_pitch_tip_speed(1000.0, 5.0, 1.0, 0.0, 0.0, theta_75=0.0))


def test_collective_pitch_at_hover_is_table_pitch():
    vi = r.hover_induced_velocity(T_H, A_H)
    th = r.collective_pitch(T_H, vi, P.tip_speed_hover, A_H, 0.0, 0.0)
    # Eq 56 solved at the Eq 17 design point: theta_75 = 10 deg (exact algebra, round-off 1e-12)
    assert th == pytest.approx(math.radians(10.0), rel=1e-12)


@pytest.mark.parametrize(("speed", "vt"), [(20.0, 167.64), (50.0, 167.64), (30.0, 200.0)])
def test_collective_pitch_trims_blade_element_thrust(speed, vt):
    t, alpha, _ = af.trim(M, speed, N)
    vi = r.induced_velocity(t, A_H, speed, alpha)
    th = r.collective_pitch(t, vi, vt, A_H, speed, alpha)
    # Eq 11 is linear in theta: the residual is at round-off (1e-9 T)
    assert abs(r.trim_residual(t, vt, th, vi, A_H, speed, alpha)) < 1e-9 * t


# --- rotor mass (Eq 20) -------------------------------------------------------------------------------------


@pytest.mark.parametrize("d_in", [20.0, 48.0, 100.0, 150.0])
def test_rotor_mass_eq20_by_hand(d_in):
    radius = d_in / 2 * 0.0254
    grams = 0.1207 * d_in**2 - 0.5122 * d_in  # Eq 20, p3 = 0
    assert r.mass(radius) == pytest.approx(grams * 1e-3, rel=1e-12)  # inch conversion round-off


def test_rotor_mass_100_inch():
    # 0.1207*100^2 - 0.5122*100 = 1207 - 51.22 = 1155.78 g
    assert r.mass(1.27) == pytest.approx(1.15578, rel=1e-12)


# --- power (Eq 12, E2) --------------------------------------------------------------------------------------


def test_power_terms_by_hand():
    t, alpha, d, vi, vt = _operating_point(M, 30.0, A_H)
    mu = 30.0 * math.cos(alpha) / vt
    p = t * vi + 0.12 * 0.008 / 8 * (1 + 4.6 * mu**2) * 1.225 * A_H * vt**3 + d * 30.0 / 4  # Eq 12 with E2
    assert r.power(t, vi, vt, A_H, 30.0, alpha, d, N) == pytest.approx(p, rel=1e-12)  # round-off


def test_power_bucket_500kg_quad():
    speeds = np.linspace(0.0, 80.0, 81)
    p = np.array([N * r.power(t, vi, vt, A_H, v, al, d, N)
                  for v in speeds for (t, al, d, vi, vt) in [_operating_point(M, v, A_H)]])
    assert np.all(p > 0)
    i = int(np.argmin(p))
    # minimum-power speed strictly between hover and 80 m/s (it is ~25 m/s, power ~55 % of hover)
    assert 0 < i < len(speeds) - 1
    assert 15.0 <= speeds[i] <= 35.0
    assert p[i] < 0.7 * p[0]
    assert p[-1] > p[0]
    # the curve is a bucket: falling before the minimum, rising after
    assert np.all(np.diff(p[: i + 1]) < 0) and np.all(np.diff(p[i:]) > 0)


@settings(max_examples=100, deadline=None)
@given(m1=st.floats(10.0, 3000.0), m2=st.floats(10.0, 3000.0), n=st.sampled_from([4, 6, 8]),
       vt=st.floats(80.0, 250.0))
def test_more_mass_never_needs_smaller_rotor(m1, m2, n, vt):
    lo, hi = sorted((m1, m2))
    assert r.hover_disk_area(lo, n, vt) <= r.hover_disk_area(hi, n, vt)
    assert r.radius_from_area(r.hover_disk_area(lo, n, vt)) <= r.radius_from_area(r.hover_disk_area(hi, n, vt))


@settings(max_examples=150, deadline=None)
@given(mass=st.floats(20.0, 2000.0), speed=st.floats(0.0, 80.0), n=st.sampled_from([4, 6, 8]))
def test_rotor_power_positive(mass, speed, n):
    area = r.hover_disk_area(mass, n)
    t, alpha, d, vi, vt = _operating_point(mass, speed, area, n)
    assert vt > 0 and vi > 0
    p = r.power(t, vi, vt, area, speed, alpha, d, n)
    assert p > 0
    assert p >= t * vi  # profile and parasite parts are non-negative


# --- float vs CasADi ----------------------------------------------------------------------------------------

VI, VT, V, AL = 4.0, 133.0, 30.0, 0.06
CASES = [
    (r.disk_area, (1.1,)),
    (r.radius_from_area, (4.1,)),
    (r.momentum_thrust, (VI, A_H, V, AL)),
    (r.induced_velocity_residual, (VI, T_H, A_H, V, AL)),
    (lambda *x: r.induced_velocity_residual(*x, equation="as_printed"), (VI, T_H, A_H, V, AL)),
    (r.hover_induced_velocity, (T_H, A_H)),
    (r.thrust_coefficient, (T_H, A_H, VT)),
    (r.inflow_ratio, (VI, VT, V, AL)),
    (r.advance_ratio, (VT, V, AL)),
    (r.momentum_thrust_coefficient, (VI, VT, V, AL)),
    (r.blade_element_thrust_coefficient, (P.theta_75, 0.2, 0.03)),
    (r.blade_element_thrust, (VT, P.theta_75, VI, A_H, V, AL)),
    (r.trim_residual, (T_H, VT, P.theta_75, VI, A_H, V, AL)),
    (r.trim_branch_margin, (VT, VI, V, AL)),
    (r.collective_pitch, (T_H, VI, VT, A_H, V, AL)),
    (r.power, (T_H, VI, VT, A_H, V, AL, 40.0, N)),
    (r.torque, (9000.0, 120.0)),
    (lambda th: r.hover_thrust_coefficient(theta_75=th), (P.theta_75,)),
    (r.hover_disk_area, (M, N, P.tip_speed_hover)),
    (r.hover_torque, (M, N, R_H, P.tip_speed_hover)),
    (r.hover_power, (M, N, R_H, P.tip_speed_hover)),
    (r.mass, (R_H,)),
]
IDS = [getattr(c[0], "__name__", "f") + f"_{i}" for i, c in enumerate(CASES)]


@pytest.mark.parametrize("sym", [ca.SX, ca.MX], ids=["SX", "MX"])
@pytest.mark.parametrize(("fun", "args"), CASES, ids=IDS)
def test_float_equals_casadi(fun, args, sym):
    assert_float_equals_casadi(fun, args, sym)


def test_numpy_arrays_elementwise():
    masses = np.array([100.0, 500.0, 1000.0])
    a = r.hover_disk_area(masses, N)
    assert a.shape == (3,)
    assert a[1] == pytest.approx(A_H, rel=1e-15)  # same arithmetic


def test_v8_total_inflow_reading_of_eq10():
    """V8: T = 2 rho A (v sin a + v_i) sqrt(v^2 cos^2 a + (v sin a + v_i)^2); hover is unchanged (1e-12)."""
    T, A, v, a = 3000.0, 5.0, 30.0, 0.1
    vi = r.induced_velocity(T, A, v, a, equation="total_inflow")
    u = v * math.sin(a) + vi
    assert 2 * P.rho * A * u * math.sqrt((v * math.cos(a)) ** 2 + u**2) == pytest.approx(T, rel=1e-12)
    assert r.induced_velocity(T, A, 0.0, 0.0, equation="total_inflow") == pytest.approx(
        r.hover_induced_velocity(T, A), rel=1e-12)
