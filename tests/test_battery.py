"""Tests of hybridopt.components.battery (ARL-CR-0850 Sec 2.1.6, Eqs 38-48; MODEL_NOTES D6, E4, E11)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from helpers import assert_float_equals_casadi
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from hybridopt.components import battery as b
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.util import units

U_C, R_C, Q_C, M_C = 3.7, 6.0e-3, 7920.0, 0.06333  # Table 2 cell
P_CELL_MAX = U_C**2 / (4 * R_C)  # Eq 42 per cell: 570.4 W


def _pack_time(power: float, n_series: float, n_parallel: float) -> float:
    """Discharge time from the pack form, Eqs 38 + 41 + 43 (t_d = Q_b / i_b)."""
    pk = b.pack(n_series, n_parallel)
    return pk["capacity"] / b.current(power, pk["voltage"], pk["resistance"])


# --- pack properties (Eqs 38-39) ----------------------------------------------------------------------------


def test_pack_by_hand():
    pk = b.pack(12, 5)
    # Eq 38: U = 12*3.7, Q = 5*7920, R = 12/5 * 6e-3, m = 60*63.33 g; Eq 39: E = Q U (round-off)
    assert pk["voltage"] == pytest.approx(44.4, rel=1e-14)
    assert pk["capacity"] == pytest.approx(39600.0, rel=1e-14)
    assert pk["resistance"] == pytest.approx(0.0144, rel=1e-14)
    assert pk["mass"] == pytest.approx(3.7998, rel=1e-14)
    assert pk["energy"] == pytest.approx(39600 * 44.4, rel=1e-14)
    assert pk["energy"] / units.HOUR == pytest.approx(60 * 3.7 * 2.2, rel=1e-14)  # 488.4 Wh


def test_cell_constants():
    assert P.cell_capacity == pytest.approx(2200 * 3.6, rel=1e-15)  # 2200 mAh = 7920 C
    assert (P.cell_voltage, P.cell_resistance, P.cell_mass) == (U_C, R_C, M_C)


# --- current and maximum power (Eqs 40-42, E11) -------------------------------------------------------------


@pytest.mark.parametrize(("ns", "np_"), [(12, 5), (1, 1), (100, 3), (6, 40)])
@pytest.mark.parametrize("frac", [0.01, 0.2, 0.6, 0.99])
def test_eq41_pack_current_is_np_cell_currents(ns, np_, frac):
    pk = b.pack(ns, np_)
    power = frac * b.max_power(pk["voltage"], pk["resistance"])
    i_pack = b.current(power, pk["voltage"], pk["resistance"])
    i_cell = b.cell_current(power / (ns * np_))
    # N_p strings in parallel, each cell carrying the per-cell power: exact algebra; cancellation of the lower
    # root grows as frac -> 0 (~1/frac) -> rel 1e-10
    assert i_pack == pytest.approx(np_ * i_cell, rel=1e-10)
    # the current delivers the power: P = U i - R i^2 (Eq 40 times i)
    v = b.terminal_voltage(i_pack, pk["voltage"], pk["resistance"])
    assert v * i_pack == pytest.approx(power, rel=1e-10)
    assert b.cell_power_residual(i_cell, power / (ns * np_)) == pytest.approx(0, abs=1e-10 * P_CELL_MAX)


def test_eq41_lower_root_e11():
    # E11: the lower root tends to P/U as R -> 0
    assert b.current(1000.0, 44.4, 1e-9) == pytest.approx(1000.0 / 44.4, rel=1e-6)
    pk = b.pack(12, 5)
    i = b.current(5000.0, pk["voltage"], pk["resistance"])
    assert i < pk["voltage"] / (2 * pk["resistance"])  # below the max-power current


@pytest.mark.parametrize(("ns", "np_"), [(12, 5), (1, 1), (100, 3)])
def test_eq42_max_power(ns, np_):
    pk = b.pack(ns, np_)
    p_max = b.max_power(pk["voltage"], pk["resistance"])
    # U_b^2/(4 R_b) = N_s N_p U_c^2/(4 R_c): exact algebra (round-off)
    assert p_max == pytest.approx((ns * 3.7) ** 2 / (4 * ns / np_ * 6e-3), rel=1e-14)
    assert p_max == pytest.approx(ns * np_ * P_CELL_MAX, rel=1e-13)
    # at P_max the square root of Eq 41 vanishes: i = U/(2R), terminal voltage U/2
    i = b.current(p_max, pk["voltage"], pk["resistance"])
    assert i == pytest.approx(pk["voltage"] / (2 * pk["resistance"]), rel=1e-7)  # sqrt of round-off
    assert b.terminal_voltage(i, pk["voltage"], pk["resistance"]) == pytest.approx(pk["voltage"] / 2, rel=1e-6)
    with np.errstate(invalid="ignore"):  # above P_max there is no real current
        assert math.isnan(b.current(1.01 * p_max, pk["voltage"], pk["resistance"]))


def test_cell_max_power_by_hand():
    assert P_CELL_MAX == pytest.approx(570.4167, rel=1e-6)  # 3.7^2/0.024, 7 digits


@settings(max_examples=300, deadline=None)
@given(ns=st.integers(1, 200), np_=st.integers(1, 50), frac=st.floats(1e-4, 0.999))
def test_terminal_voltage_positive_below_max_power(ns, np_, frac):
    pk = b.pack(ns, np_)
    power = frac * b.max_power(pk["voltage"], pk["resistance"])
    i = b.current(power, pk["voltage"], pk["resistance"])
    v = b.terminal_voltage(i, pk["voltage"], pk["resistance"])
    assert v > 0
    assert v >= pk["voltage"] / 2 * (1 - 1e-12)  # lower root: V_b >= U_b/2 (round-off)
    assert v <= pk["voltage"]


# --- discharge time and minimum mass (Eqs 43-45, D6) --------------------------------------------------------


@pytest.mark.parametrize(("power", "time"), [(50e3, 360.0), (150e3, 600.0), (20e3, 3600.0), (300e3, 100.0),
                                             (1e3, 36000.0)])
def test_eq45_minimum_mass_vs_eqs_38_43(power, time):
    m_b = b.minimum_mass(power, time)
    # Eq 45 by hand
    assert m_b == pytest.approx(M_C * power * time**2 / (Q_C * (U_C * time - Q_C * R_C)), rel=1e-14)
    # Eq 45 is the inverse of Eq 43: exact algebra; cancellation in Eq 41's lower root -> rel 1e-10
    assert b.discharge_time(power, m_b) == pytest.approx(time, rel=1e-10)
    n_c = m_b / M_C
    for ns in (1.0, 12.0, math.sqrt(n_c), n_c / 2):  # any series/parallel split with N_s N_p = N_c (D6)
        assert _pack_time(power, ns, n_c / ns) == pytest.approx(time, rel=1e-10)
        assert b.pack(ns, n_c / ns)["mass"] == pytest.approx(m_b, rel=1e-14)


T_BRANCH = 2 * Q_C * R_C / U_C  # 25.69 s: discharge time at the cell's maximum power (i_c = U_c/(2 R_c))


def test_minimum_mass_requires_long_enough_discharge():
    # Eq 45's denominator vanishes at t = Q_c R_c / U_c = 12.84 s
    t_min = Q_C * R_C / U_C
    assert t_min == pytest.approx(12.843, rel=1e-4)  # 5 digits
    # below the branch time the lightest battery is the one run at P_max (it lasts 25.69 s >= t)
    assert b.minimum_mass(1e4, 0.9 * t_min) == pytest.approx(1e4 * M_C / P_CELL_MAX, rel=1e-12)
    # no battery can be discharged faster than at its maximum power (Eq 42): t_d >= 2 Q_c R_c/U_c = 25.69 s
    assert T_BRANCH == pytest.approx(25.686, rel=1e-4)
    m_pmax = 1e4 * M_C / P_CELL_MAX  # the battery running at exactly P_max
    assert b.discharge_time(1e4, m_pmax) == pytest.approx(T_BRANCH, rel=1e-7)  # sqrt of round-off at P_max
    # Eq 45 at t = 25.69 s gives exactly that battery (the two Eq 41 roots merge; rel 1e-12 round-off)
    assert b.minimum_mass(1e4, T_BRANCH) == pytest.approx(m_pmax, rel=1e-12)


def test_eq45_below_branch_time_is_the_upper_current_root():
    # for 12.84 s < t < 25.69 s Eq 45 inverts Eq 43 on the UPPER root of Eq 41 (excluded by E11): the battery it
    # returns is heavier than the P_max battery and, with the lower root, lasts longer than t
    power, t = 1e4, 20.0
    m_b = M_C * power * t**2 / (Q_C * (U_C * t - Q_C * R_C))  # Eq 45 as printed
    assert m_b > power * M_C / P_CELL_MAX
    assert b.discharge_time(power, m_b) == pytest.approx(35.8912, rel=1e-5)  # not 20 s; 6 digits
    # the upper root i_c = U/R - lower root gives exactly t (exact algebra, round-off)
    p_cell = power * M_C / m_b
    i_upper = U_C / R_C - b.cell_current(p_cell)
    assert Q_C / i_upper == pytest.approx(t, rel=1e-12)


def test_minimum_mass_is_minimal_for_short_discharge():
    power = 1e4
    assert b.minimum_mass(power, 20.0) <= power * M_C / P_CELL_MAX * (1 + 1e-12)


def test_discharge_time_by_hand():
    # 100 kg, 50 kW: per-cell p = 50e3*0.06333/100 = 31.665 W;
    # i_c = (3.7 - sqrt(3.7^2 - 4*6e-3*31.665))/(2*6e-3); t = 7920/i_c
    p = 50e3 * M_C / 100
    i_c = (U_C - math.sqrt(U_C**2 - 4 * R_C * p)) / (2 * R_C)
    assert b.discharge_time(50e3, 100.0) == pytest.approx(Q_C / i_c, rel=1e-12)
    assert b.discharge_time(50e3, 100.0) == pytest.approx(912.5, rel=1e-3)  # ~15.2 min, 4 digits


@settings(max_examples=200, deadline=None)
@given(p1=st.floats(1e2, 5e5), p2=st.floats(1e2, 5e5), m=st.floats(1.0, 1000.0))
def test_discharge_time_decreasing_in_power(p1, p2, m):
    lo, hi = sorted((p1, p2))
    assume(hi * M_C / m < P_CELL_MAX)  # both below the maximum power
    assert b.discharge_time(hi, m) <= b.discharge_time(lo, m)


@settings(max_examples=200, deadline=None)
@given(power=st.floats(1e2, 5e5), m1=st.floats(1.0, 1000.0), m2=st.floats(1.0, 1000.0))
def test_discharge_time_increasing_in_mass(power, m1, m2):
    lo, hi = sorted((m1, m2))
    assume(power * M_C / lo < P_CELL_MAX)
    assert b.discharge_time(power, lo) <= b.discharge_time(power, hi)


def test_ragone_energy_falls_with_power():
    # Fig 9: E_load = P t_d (Eq 44) falls as the power rises, for each battery size
    for m in (10.0, 100.0, 500.0):
        powers = np.linspace(0.01, 0.99, 50) * m / M_C * P_CELL_MAX
        energy = b.energy_delivered(powers, b.discharge_time(powers, m))
        assert np.all(np.diff(energy) < 0)
        # low-power limit: all the stored energy N_c Q_c U_c (first point at 1 % of P_max: within 1 %)
        assert energy[0] == pytest.approx(m / M_C * Q_C * U_C, rel=0.01)
        # at P_max half of it (terminal voltage U/2; at 99 % of P_max sqrt(0.01) = 10 % off -> rel 0.15)
        assert energy[-1] == pytest.approx(m / M_C * Q_C * U_C / 2, rel=0.15)


def test_energy_delivered_eq44():
    assert b.energy_delivered(5e3, 360.0) == 1.8e6  # P t


# --- C-rate (Eqs 46-48, E4) ---------------------------------------------------------------------------------


def test_c_rate_e4():
    # E4: C_rate = 3600/t_d; a 360 s (6 min) discharge is 10 C (exact)
    assert b.c_rate(360.0) == pytest.approx(10.0, rel=1e-15)
    assert b.c_rate(3600.0) == 1.0
    assert b.min_discharge_time() == pytest.approx(360.0, rel=1e-15)  # Eq 48: C_rate,max = 10
    assert b.min_discharge_time(c_rate_max=5.0) == 720.0


@pytest.mark.parametrize("time", [360.0, 3600.0, 900.0])
def test_c_rate_is_current_over_1c_current(time):
    # Eqs 46-47: i_b = C_rate i_1C with i_1C = Q_b/3600; at constant power i_b = Q_b/t_d (Eq 43)
    power = 40e3
    m_b = b.minimum_mass(power, time)
    ns = 24.0
    pk = b.pack(ns, m_b / M_C / ns)
    i_b = b.current(power, pk["voltage"], pk["resistance"])
    assert i_b == pytest.approx(b.c_rate(time) * pk["capacity"] / 3600, rel=1e-10)  # Eq 45 inversion, 1e-10


# --- float vs CasADi ----------------------------------------------------------------------------------------

CASES = [
    (b.current, (5000.0, 44.4, 0.0144)),
    (b.terminal_voltage, (120.0, 44.4, 0.0144)),
    (b.max_power, (44.4, 0.0144)),
    (b.cell_current, (100.0,)),
    (b.cell_power_residual, (30.0, 100.0)),
    (b.discharge_time, (50e3, 100.0)),
    (b.minimum_mass, (50e3, 600.0)),
    (b.energy_delivered, (5e3, 360.0)),
    (b.c_rate, (600.0,)),
]


@pytest.mark.parametrize("sym", [ca.SX, ca.MX], ids=["SX", "MX"])
@pytest.mark.parametrize(("fun", "args"), CASES, ids=[c[0].__name__ for c in CASES])
def test_float_equals_casadi(fun, args, sym):
    assert_float_equals_casadi(fun, args, sym)


@pytest.mark.parametrize("sym", [ca.SX, ca.MX], ids=["SX", "MX"])
def test_pack_float_equals_casadi(sym):
    ns, np_ = sym.sym("ns"), sym.sym("np")
    pk = b.pack(ns, np_)
    f = ca.Function("f", [ns, np_], [pk[k] for k in sorted(pk)])
    ref = b.pack(12.0, 5.0)
    for k, val in zip(sorted(pk), f(12.0, 5.0), strict=True):
        assert float(val) == pytest.approx(ref[k], rel=1e-12)  # round-off


# --- a battery by its pack-level specific energy ---------------------------------------------------------------
def test_report_cell_specific_energy_by_hand():
    """3.7 V x 2200 mAh / 63.33 g = 3.7 x 7920 C / 0.06333 kg = 462 719 J/kg = 128.53 Wh/kg (Table 2 cell)."""
    assert b.specific_energy() == pytest.approx(3.7 * 7920.0 / 0.06333, rel=1e-15)
    assert units.convert(b.pack_specific_energy(P), "Wh/kg") == pytest.approx(128.533, abs=5e-4)


def test_equivalent_cell_round_trips_and_scales_capacity_only():
    # the report's cell gives its own specific energy back, and its own capacity from that
    assert b.cell_capacity_for(b.specific_energy()) == pytest.approx(Q_C, rel=1e-15)
    q = b.with_specific_energy(P, "250 Wh/kg")
    assert q.cell_capacity == pytest.approx(250 * 3600 * M_C / U_C, rel=1e-15)  # 15 404.6 C = 4279 mAh
    assert units.convert(b.pack_specific_energy(q), "Wh/kg") == pytest.approx(250.0, rel=1e-15)
    assert (q.cell_voltage, q.cell_resistance, q.cell_mass) == (U_C, R_C, M_C)
    # a pack of equal mass stores 250/128.53 x the energy; its maximum power per kg is unchanged (Eq 42)
    e0, e1 = b.pack(10, 20)["energy"], b.pack(10, 20, cell_capacity=q.cell_capacity)["energy"]
    assert e1 / e0 == pytest.approx(250 / 128.533, rel=1e-5)


def test_discharge_time_scales_with_specific_energy_at_equal_power_per_kg():
    """Eq 43 per cell: t_d = Q_c / i_c, i_c set by the power per cell only, so t_d scales with Q_c."""
    q = b.with_specific_energy(P, 2 * b.pack_specific_energy(P))
    t0 = b.discharge_time(5e4, 100.0)
    t1 = b.discharge_time(5e4, 100.0, cell_capacity=q.cell_capacity)
    assert t1 / t0 == pytest.approx(2.0, rel=1e-12)
