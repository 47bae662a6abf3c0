"""Tests of hybridopt.components.transmission: H/X three-stage transmissions (ARL-CR-0850 Sec 3.1.5)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hybridopt.components import transmission as tr
from hybridopt.components.gears import mass_constant_of, stage_mass
from hybridopt.components.parameters import DeSmidt2020
from hybridopt.util.units import HP, RPM

P_E = 100 * HP  # Table 4 / Figs 30-33 design input power, 745.7 W/hp
OMEGA_E = 5000 * RPM  # design input speed
K = mass_constant_of(DeSmidt2020)  # rho_g pi kappa = 0.01123 kg/(N m), MODEL_NOTES E7
S8 = math.sin(math.pi / 8)
N_SWEEP = (0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0)  # Fig 31-33 range of n

ratio = st.floats(0.2, 2.0)
power = st.floats(1e2, 1e6)
speed = st.floats(10.0, 2000.0)


# --------------------------------------------------------------------- the formulas as printed (Eqs 77/78)


def _h_printed(n1, n2, n3, p, w):
    """Eq 77-b transcribed literally from the report."""
    return (K * p / (2 * w) * (1 + n1) * (1 + 2 / n1**2),
            K * p / (4 * w) * (1 + n2) / n1 * (1 + 2 / n2**2),
            K * p / (4 * w) * (1 + n3) / (n1 * n2) * (1 + 1 / n3**2))


def _x_printed(n1, n3, p, w):
    """Eq 78-b transcribed literally from the report."""
    return (K * p / w * (1 + n1) * (1 + 1 / n1**2),
            K * p / (n1 * w) * (1 + S8 / (1 - S8)) * (2 + (1 / S8 - 1) ** 2),
            K * p / (4 * w) * (1 + n3) / n1 * (1 + 1 / n3**2))


def test_gear_constant():
    # MODEL_NOTES E7: rho_g pi kappa = 0.01123 kg/(N m)
    assert K == pytest.approx(0.01123, rel=1e-3)


@given(ratio, ratio, ratio, power, speed)
def test_h_stage_masses_match_eq77b(n1, n2, n3, p, w):
    # Eq 77-b as printed; exact up to rounding
    np.testing.assert_allclose(tr.h_stage_masses(n1, n2, n3, p, w), _h_printed(n1, n2, n3, p, w), rtol=1e-12)
    m = _h_printed(n1, n2, n3, p, w)
    assert tr.h_mass(n1, n2, n3, p, w) == pytest.approx(m[0] + 2 * m[1] + 4 * m[2], rel=1e-12)  # Eq 77-a


@given(ratio, ratio, power, speed)
def test_x_stage_masses_match_eq78b(n1, n3, p, w):
    # Eq 78-b as printed; exact up to rounding
    np.testing.assert_allclose(tr.x_stage_masses(n1, n3, p, w), _x_printed(n1, n3, p, w), rtol=1e-12)
    m = _x_printed(n1, n3, p, w)
    assert tr.x_mass(n1, n3, p, w) == pytest.approx(m[0] + m[1] + 4 * m[2], rel=1e-12)  # Eq 78-a


def test_ordinary_stages_are_eq37_at_stage_input_torque():
    # Sec 3.1.5: each stage is Eq 37 at its input torque (power / input speed); H III, X I and X III are
    # ordinary one-in/one-out stages
    n1, n2, n3 = 1.3, 0.6, 0.4
    tq = P_E / OMEGA_E
    assert tr.h_stage_masses(n1, n2, n3, P_E, OMEGA_E)[2] == pytest.approx(
        stage_mass((P_E / 4) / (n1 * n2 * OMEGA_E), n3), rel=1e-14)
    m = tr.x_stage_masses(n1, n3, P_E, OMEGA_E)
    assert m[0] == pytest.approx(stage_mass(tq, n1), rel=1e-14)
    assert m[2] == pytest.approx(stage_mass((P_E / 4) / (n1 * OMEGA_E), n3), rel=1e-14)
    # X stage II is the face-gear divider: mesh ratio s/(1-s), input pinion torque P_e/(n_I Omega_e)
    nf = S8 / (1 - S8)
    assert m[1] == pytest.approx(K * tq / n1 * (1 + nf) * (2 + 1 / nf**2), rel=1e-14)


def test_generic_dispatch_and_multiplicities():
    # Eqs 77-a/78-a multiplicities 1/2/4 and 1/1/4
    assert tr.MULTIPLICITIES == {"H": (1, 2, 4), "X": (1, 1, 4)}
    assert tr.total_mass("H", 1.2, 0.6, 0.4, P_E, OMEGA_E) == pytest.approx(
        tr.h_mass(1.2, 0.6, 0.4, P_E, OMEGA_E), rel=1e-14)
    assert tr.total_mass("X", 1.2, 1.0, 0.4, P_E, OMEGA_E) == pytest.approx(
        tr.x_mass(1.2, 0.4, P_E, OMEGA_E), rel=1e-14)
    with pytest.raises(ValueError, match="layout"):
        tr.total_mass("Y", 1.2, 0.6, 0.4, P_E, OMEGA_E)


# -------------------------------------------------------------------------- kinematics and efficiency


def test_ratio_efficiency_engine_power():
    assert tr.overall_ratio(0.966, 0.524, 0.395) == pytest.approx(0.966 * 0.524 * 0.395)  # Eq 76
    assert tr.rotor_speed(OMEGA_E, 0.2) == pytest.approx(0.2 * OMEGA_E)  # Eq 76
    assert tr.ratio_split_residual(0.2, 1.0, 0.5, 0.4) == pytest.approx(0.0, abs=1e-15)
    assert tr.ratio_split_residual(0.3, 1.0, 0.5, 0.4) == pytest.approx(0.1)
    assert tr.efficiency() == pytest.approx(0.97**3, rel=1e-14)  # Eq 83, D9: always three stages
    # Eq 82-b: P_e = N_r P_r / eta_gb
    assert tr.engine_power(10e3) == pytest.approx(4 * 10e3 / 0.97**3, rel=1e-14)
    assert tr.engine_power(10e3, n_rotors=8, eta_gb=0.9) == pytest.approx(8e4 / 0.9, rel=1e-14)


# ---------------------------------------------------------------------------- float / CasADi / scaling


@pytest.mark.parametrize("sym", [ca.SX, ca.MX])
def test_float_and_casadi_agree(sym):
    x = sym.sym("x", 5)
    fh = ca.Function("fh", [x], [ca.vertcat(*tr.h_stage_masses(x[0], x[1], x[2], x[3], x[4]),
                                            tr.h_mass(x[0], x[1], x[2], x[3], x[4]))])
    fx = ca.Function("fx", [x], [ca.vertcat(*tr.x_stage_masses(x[0], x[2], x[3], x[4]),
                                            tr.x_mass(x[0], x[2], x[3], x[4]))])
    fr = ca.Function("fr", [x], [tr.ratio_split_residual(0.2, x[0], x[1], x[2])])
    for v in [(0.966, 0.524, 0.395, P_E, OMEGA_E), (1.7, 0.8, 0.3, 5e3, 300.0)]:
        h = tr.h_stage_masses(*v)
        np.testing.assert_allclose(np.asarray(fh(v)).ravel(), [*h, tr.h_mass(*v)], rtol=1e-13)
        xm = tr.x_stage_masses(v[0], v[2], v[3], v[4])
        np.testing.assert_allclose(np.asarray(fx(v)).ravel(), [*xm, tr.x_mass(v[0], v[2], v[3], v[4])],
                                   rtol=1e-13)
        assert float(fr(v)) == pytest.approx(tr.ratio_split_residual(0.2, *v[:3]), abs=1e-15)


def test_numpy_arrays():
    n1 = np.array([0.5, 1.0, 1.5])
    m = tr.h_mass(n1, 0.6, 0.4, P_E, OMEGA_E)
    np.testing.assert_allclose(m, [tr.h_mass(v, 0.6, 0.4, P_E, OMEGA_E) for v in n1], rtol=1e-14)


@settings(max_examples=50)
@given(ratio, ratio, ratio, power, speed, st.floats(0.1, 10.0))
def test_masses_positive_and_linear_in_torque(n1, n2, n3, p, w, c):
    for m in (*tr.h_stage_masses(n1, n2, n3, p, w), *tr.x_stage_masses(n1, n3, p, w)):
        assert m > 0
    # mass scales linearly with P_e/Omega_e (Eq 37 is linear in the input torque)
    assert tr.h_mass(n1, n2, n3, c * p, w) == pytest.approx(c * tr.h_mass(n1, n2, n3, p, w), rel=1e-12)
    assert tr.h_mass(n1, n2, n3, p, w / c) == pytest.approx(c * tr.h_mass(n1, n2, n3, p, w), rel=1e-12)
    assert tr.x_mass(n1, n3, c * p, w) == pytest.approx(c * tr.x_mass(n1, n3, p, w), rel=1e-12)


def test_split_scales_linearly():
    # the optimum split depends on n only; the masses scale with P_e/Omega_e
    a = tr.minimum_mass_split(0.3, P_E, OMEGA_E, "H")
    b = tr.minimum_mass_split(0.3, 2 * P_E, 0.5 * OMEGA_E, "H")
    np.testing.assert_allclose(b.stage_ratios, a.stage_ratios, atol=1e-6)
    assert b.total_mass == pytest.approx(4 * a.total_mass, rel=1e-8)


# ----------------------------------------------------------------------------------- Table 4 (R1)

TABLE4_RATIOS = (0.966, 0.524, 0.395)
TABLE4_MASSES = (4.97, 5.26, 8.21)
TABLE4_TOTAL = 48.3


def test_table4_ratios():
    # R1 / Table 4: H-type, n = 0.2, 100 hp, 5000 RPM; ratios within 0.005.
    # measured: 0.9675 / 0.5253 / 0.3935 (deviations +0.0015 / +0.0013 / -0.0015)
    s = tr.minimum_mass_split(0.2, P_E, OMEGA_E, "H")
    assert s.success and s.status == "Solve_Succeeded"
    np.testing.assert_allclose(s.stage_ratios, TABLE4_RATIOS, atol=0.005)
    assert s.multiplicities == (1, 2, 4)
    assert tr.overall_ratio(*s.stage_ratios) == pytest.approx(0.2, rel=1e-12)


def test_table4_masses_at_printed_ratios():
    # R1 / Table 4, within 1 %: Eq 77 at the printed ratios sits a constant ~0.6 % below the table.
    # measured: 4.942 / 5.226 / 8.165, total 48.05 kg = -0.57 % / -0.65 % / -0.55 %, total -0.52 %
    m = tr.h_stage_masses(*TABLE4_RATIOS, P_E, OMEGA_E)
    np.testing.assert_allclose(m, TABLE4_MASSES, rtol=0.01)
    assert tr.h_mass(*TABLE4_RATIOS, P_E, OMEGA_E) == pytest.approx(TABLE4_TOTAL, rel=0.01)
    offsets = np.asarray(m) / TABLE4_MASSES - 1
    assert np.all((offsets < -0.004) & (offsets > -0.008))  # the constant offset of MODEL_NOTES R1
    # MODEL_NOTES R1's explanation: with 1 hp = 750 W the table is reproduced within 0.1 %
    m750 = tr.h_stage_masses(*TABLE4_RATIOS, 100 * 750.0, OMEGA_E)
    np.testing.assert_allclose(m750, TABLE4_MASSES, rtol=1e-3)
    assert tr.h_mass(*TABLE4_RATIOS, 100 * 750.0, OMEGA_E) == pytest.approx(TABLE4_TOTAL, rel=1e-3)


def test_table4_masses_at_optimum():
    # R1 / Table 4: the optimiser's total within 1 % (measured 48.04 kg, -0.54 %). Its stage masses
    # 4.935 / 5.200 / 8.176 kg are -0.70 % / -1.15 % / -0.42 %: stage II drops below 1 % because the exact
    # optimum split differs from the printed (rounded) ratios by ~0.0015 (dm_II/dn_II ~ -2.7 m_II), so the
    # per-stage check against the optimum uses 1.5 %; the 1 % per-stage check is at the printed ratios above.
    s = tr.minimum_mass_split(0.2, P_E, OMEGA_E, "H")
    assert s.total_mass == pytest.approx(TABLE4_TOTAL, rel=0.01)
    np.testing.assert_allclose(s.stage_masses, TABLE4_MASSES, rtol=0.015)
    assert sum(s.stage_total_masses) == pytest.approx(s.total_mass, rel=1e-14)
    # the optimum is lighter than the printed split (48.05 kg; its product is 0.19994, rounding)
    assert s.total_mass < tr.h_mass(*TABLE4_RATIOS, P_E, OMEGA_E)


# ---------------------------------------------------------------------------------- Fig 31 (R2)


def test_fig31_h_lighter_than_x():
    # R2 / Fig 31: H-type ~30 % lighter than X-type over 0.2 <= n <= 1; asserted 25-35 %.
    # measured: 25.2 % (n = 0.2) rising to 33.2 % (n = 1.0)
    savings = []
    for n in N_SWEEP:
        h = tr.minimum_mass_split(n, P_E, OMEGA_E, "H")
        x = tr.minimum_mass_split(n, P_E, OMEGA_E, "X")
        assert h.success and x.success
        savings.append(1 - h.total_mass / x.total_mass)
    assert all(0.25 <= s <= 0.35 for s in savings), savings
    assert np.all(np.diff(savings) > 0)  # the advantage grows with n


# ------------------------------------------------------------------------------- Figs 32/33 (R3)


def _first_stage_crossing(layout, lo=0.1, hi=0.5, tol=1e-5):
    """Overall ratio n where the optimum n_I crosses 1 (bisection on the optimiser)."""
    def f(n):
        return tr.minimum_mass_split(n, P_E, OMEGA_E, layout).stage_ratios[0] - 1.0

    assert f(lo) < 0 < f(hi)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


@pytest.mark.parametrize(("layout", "expected"), [("H", 0.21), ("X", 0.30)])
def test_fig32_33_first_stage_crossing(layout, expected):
    # R3 / Figs 32-33: n_I > 1 once n > ~0.2 (H) / ~0.3 (X); asserted +-0.03 about 0.21 / 0.30.
    # measured: H 0.2102, X 0.3007
    n_cross = _first_stage_crossing(layout)
    assert n_cross == pytest.approx(expected, abs=0.03)
    # below the crossing every stage is a reduction (X stage II is the fixed 1:1 divider)
    for n in np.linspace(0.05, n_cross - 0.01, 6):
        r = tr.minimum_mass_split(n, P_E, OMEGA_E, layout).stage_ratios
        assert r[0] < 1 and r[2] < 1
        assert r[1] < 1 if layout == "H" else r[1] == 1.0
    # above it stage I overdrives while II and III stay reductions up to n = 0.8 (the model's H at n = 1 has
    # n_II = 1.04 > 1; n_I sits on its 2.0 bound from n ~0.75)
    for n in np.linspace(n_cross + 0.01, 0.8, 6):
        r = tr.minimum_mass_split(n, P_E, OMEGA_E, layout).stage_ratios
        assert r[0] > 1 and r[2] < 1
        assert r[1] < 1 if layout == "H" else r[1] == 1.0


# ------------------------------------------------------------------------------ NLP vs brute force


@pytest.mark.parametrize("layout", ["H", "X"])
@pytest.mark.parametrize("n", [0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 1.0, 2.0])
def test_nlp_matches_grid(layout, n):
    # independent check: dense grid (401 per axis + 2 zooms). Masses rel 1e-3, ratios 0.01 (grid resolution);
    # the NLP is never heavier than the grid minimum by more than 1e-6 relative.
    s = tr.minimum_mass_split(n, P_E, OMEGA_E, layout)
    g = tr.minimum_mass_split_grid(n, P_E, OMEGA_E, layout, resolution=401)
    assert s.success and g.success
    assert s.total_mass == pytest.approx(g.total_mass, rel=1e-3)
    np.testing.assert_allclose(s.stage_ratios, g.stage_ratios, atol=0.01)
    assert s.total_mass <= g.total_mass * (1 + 1e-6)
    # both satisfy Eq 76 and Eq 81
    for r in (s.stage_ratios, g.stage_ratios):
        assert tr.ratio_split_residual(n, *r) == pytest.approx(0.0, abs=1e-9 * n)
        assert all(0.2 - 1e-12 <= v <= 2.0 + 1e-12 for v in r)


def test_grid_without_refinement_is_coarser_but_close():
    # the plain dense grid (no zoom) brackets the optimum from above within its resolution
    s = tr.minimum_mass_split(0.2, P_E, OMEGA_E, "H")
    g = tr.minimum_mass_split_grid(0.2, P_E, OMEGA_E, "H", resolution=201, refinements=0)
    assert s.total_mass <= g.total_mass <= s.total_mass * (1 + 1e-3)


def test_single_start_equals_multistart():
    # the problem is a geometric program in log ratios (convex): every start reaches the same optimum
    for layout in tr.LAYOUTS:
        for n in (0.1, 0.3, 1.0):
            a = tr.minimum_mass_split(n, P_E, OMEGA_E, layout, n_starts=1)
            b = tr.minimum_mass_split(n, P_E, OMEGA_E, layout, n_starts=9)
            assert a.total_mass == pytest.approx(b.total_mass, rel=1e-9)


# ------------------------------------------------------------------------- bounds, infeasible, cache


@pytest.mark.parametrize(("layout", "n"), [("H", 0.005), ("H", 9.0), ("X", 0.03), ("X", 5.0), ("H", -0.1)])
def test_infeasible_ratio_returns_result(layout, n):
    # Eq 81 bounds: H reaches [0.008, 8], X (n_II = 1) reaches [0.04, 4]
    for s in (tr.minimum_mass_split(n, P_E, OMEGA_E, layout),
              tr.minimum_mass_split_grid(n, P_E, OMEGA_E, layout, resolution=51)):
        assert not s.success
        assert "infeasible" in s.status
        assert math.isnan(s.total_mass) and all(math.isnan(r) for r in s.stage_ratios)


@pytest.mark.parametrize(("layout", "n", "ratios"), [("H", 0.008, (0.2, 0.2, 0.2)), ("H", 8.0, (2, 2, 2)),
                                                     ("X", 0.04, (0.2, 1, 0.2)), ("X", 4.0, (2, 1, 2))])
def test_range_ends_are_feasible(layout, n, ratios):
    s = tr.minimum_mass_split(n, P_E, OMEGA_E, layout)
    assert s.success
    np.testing.assert_allclose(s.stage_ratios, ratios, rtol=1e-6)
    assert tr.ratio_range(layout) == pytest.approx((0.008, 8.0) if layout == "H" else (0.04, 4.0))


def test_custom_bounds():
    s = tr.minimum_mass_split(0.5, P_E, OMEGA_E, "H", ratio_max=1.0)
    g = tr.minimum_mass_split_grid(0.5, P_E, OMEGA_E, "H", ratio_max=1.0)
    assert s.success and max(s.stage_ratios) <= 1.0 + 1e-12
    assert s.total_mass == pytest.approx(g.total_mass, rel=1e-3)
    assert s.total_mass > tr.minimum_mass_split(0.5, P_E, OMEGA_E, "H").total_mass  # tighter -> heavier
    assert not tr.minimum_mass_split(0.9, P_E, OMEGA_E, "X", ratio_max=0.9).success  # n_II = 1 > max


def test_invalid_inputs_raise():
    with pytest.raises(ValueError, match="layout"):
        tr.minimum_mass_split(0.2, P_E, OMEGA_E, "Y")
    with pytest.raises(ValueError, match="positive"):
        tr.minimum_mass_split(0.2, 0.0, OMEGA_E, "H")
    with pytest.raises(ValueError, match="positive"):
        tr.minimum_mass_split_grid(0.2, P_E, -1.0, "X")


def test_solver_built_once_per_layout():
    tr.minimum_mass_split(0.2, P_E, OMEGA_E, "H")
    tr.minimum_mass_split(0.2, P_E, OMEGA_E, "X")
    solvers = dict(tr._SOLVERS)
    tr.minimum_mass_split(0.4, 2 * P_E, OMEGA_E, "H")
    tr.minimum_mass_split(0.4, P_E, 2 * OMEGA_E, "X", k_gear=0.02)
    assert tr._SOLVERS["H"] is solvers["H"] and tr._SOLVERS["X"] is solvers["X"]


def test_result_is_frozen():
    s = tr.minimum_mass_split(0.2, P_E, OMEGA_E, "H")
    with pytest.raises(AttributeError):
        s.total_mass = 0.0  # type: ignore[misc]
