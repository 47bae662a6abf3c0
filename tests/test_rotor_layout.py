"""Tests of hybridopt.components.rotor_layout: layout, effectiveness matrix, the rotor-out controllability LP.

Published result: Du, Quan, Yang, Cai, "Controllability analysis for multirotor helicopter rotor degradation and
failure" (arXiv 1403.5986; JGCD 38(5) 2015): the standard hexacopter PNPNPN recovers none of its six single
rotor failures (the hover is on the boundary of the attainable set), PPNNPN recovers four; here with the
control margin of 5 % and each rotor's maximum thrust at 2x its all-rotors hover thrust (issue 28).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hybridopt.components import rotor as r
from hybridopt.components import rotor_layout as rl
from hybridopt.components.parameters import DeSmidt2020 as P

linprog = pytest.importorskip("scipy.optimize").linprog


@pytest.mark.parametrize(("n", "spin", "ratio", "held"), [
    (4, None, 2.0, 0), (6, None, 2.0, 0), (6, "PPNNPN", 2.0, 4), (8, None, 2.0, 8), (6, "PPNNPN", 1.5, 0)])
def test_published_rotor_out_counts(n: int, spin: str | None, ratio: float, held: int) -> None:
    margins = rl.failure_margins(n, ratio, spin=spin)
    assert sum(m.recoverable for m in margins) == held
    assert len(margins) == n


def test_hexacopter_failures_in_detail() -> None:
    standard = rl.failure_margins(6, 2.0)
    # PNPNPN: the hover holds, but only on the boundary (Du et al.: degree of controllability 0)
    assert all(abs(m.margin) < 1e-9 for m in standard)
    assert "with the 5% control margin (margin 0.0%)" in standard[0].reason()
    ppnnpn = rl.failure_margins(6, 2.0, spin="PPNNPN")
    # rotors 5 and 6 (the neighbours spinning oppositely to their pair) cannot be lost
    assert [m.recoverable for m in ppnnpn] == [True, True, True, True, False, False]
    assert ppnnpn[4].reason() == "rotor 5 out: no allocation holds roll, pitch and yaw"
    # closed form of the limiting corners: 1/9 and 1/13 of the half-widths
    assert ppnnpn[0].margin == pytest.approx(1 / 9, abs=1e-7)
    assert ppnnpn[1].margin == pytest.approx(1 / 13, abs=1e-7)
    quad = rl.failure_margins(4, 2.0)
    assert quad[0].reason() == "rotor 1 out: no allocation holds pitch and yaw"


def test_margin_is_independent_of_arm_yaw_coefficient_and_weight() -> None:
    ref = [m.margin for m in rl.failure_margins(6, 2.0, spin="PPNNPN")]
    other = [m.margin for m in rl.failure_margins(6, 2.0, spin="PPNNPN", arm=3.7, k_yaw=0.011, weight=4000.0)]
    np.testing.assert_allclose(other, ref, atol=1e-8)


def test_symmetric_failures_share_their_margin() -> None:
    assert rl.symmetric_failures(4) == [[1, 2, 3, 4]]
    assert rl.symmetric_failures(6) == [[1, 4], [2, 3, 5, 6]]  # roll and pitch half-widths differ: no 90 deg
    assert rl.symmetric_failures(6, "PPNNPN") == [[1, 4], [2, 3], [5, 6]]
    # a 45 degree rotation is no symmetry of the body-axis moment box: two classes, two margins
    assert rl.symmetric_failures(8) == [[1, 3, 5, 7], [2, 4, 6, 8]]
    for n, spin, ratios in [(6, None, (2.0,)), (6, "PPNNPN", (1.8,)), (8, None, (1.6, 2.4)), (8, "PPNNPPNN", (1.8,))]:
        for ratio in ratios:
            margins = rl.failure_margins(n, ratio, spin=spin)
            for group in rl.symmetric_failures(n, spin):
                first = margins[group[0] - 1].margin
                assert all(margins[i - 1].margin == pytest.approx(first, abs=1e-8) for i in group)
    octo = rl.failure_margins(8, 1.5)
    assert octo[0].margin != pytest.approx(octo[1].margin, abs=1e-3)


def _scipy_max_along(B, f_max, G, c):
    n = B.shape[1]
    res = linprog(np.append(np.zeros(n), -1.0), A_eq=np.hstack([B, -np.asarray(c)[:, None]]), b_eq=G,
                  bounds=[(0, f) for f in f_max] + [(-10, 10)], method="highs")
    return res.x[-1] if res.status == 0 else None


def test_lp_matches_scipy_linprog() -> None:
    rng = np.random.default_rng(28)
    for n, spin in [(4, None), (6, None), (6, "PPNNPN"), (8, None), (8, "PPNNPPNN")]:
        B = rl.effectiveness_matrix(rl.arm_angles(n), 2.3, rl.spin_signs(n, spin), 0.08)
        for _ in range(6):
            f_max = rng.uniform(1.2, 2.5, n) * 1000.0 / n
            f_max[rng.integers(n)] = 0.0
            c = np.concatenate([[0.0], rng.normal(size=3) * rl.moment_extents(B, f_max)])
            G = np.array([1000.0, 0, 0, 0])
            ours = rl.max_along(B, f_max, G, c)
            ref = _scipy_max_along(B, f_max, G, c)
            if ref is None:
                assert ours.t is None
                continue
            assert ours.t == pytest.approx(ref, abs=1e-7)
            np.testing.assert_allclose(B @ ours.thrusts, G + ours.t * c, atol=1e-6)
            assert np.all(ours.thrusts >= -1e-9) and np.all(ours.thrusts <= f_max + 1e-6)


def test_layout_closed_forms() -> None:
    R = 1.2
    d = rl.arm_length(R, 4, clearance=0.0)
    assert d == pytest.approx(R * math.sqrt(2))  # touching disks of a quad: hubs 2R apart on the diagonal
    phi = rl.arm_angles(6)
    pos = d * np.c_[np.cos(phi), np.sin(phi)]
    d6 = rl.arm_length(R, 6, clearance=0.1)
    pos6 = d6 * np.c_[np.cos(phi), np.sin(phi)]
    assert np.linalg.norm(pos6[1] - pos6[0]) == pytest.approx(2.1 * R)
    assert len(pos) == 6
    B = rl.effectiveness_matrix(phi, d6, rl.spin_signs(6), 0.1)
    # a_L = d/2 f sum|sin| = d f sqrt(3), a_M = d/2 f sum|cos| = d f, a_N = 3 k f
    np.testing.assert_allclose(rl.moment_extents(B, np.ones(6)), [d6 * math.sqrt(3), d6 * 2 / 2 * 2, 0.3])
    T, L, M, N = rl.moments(list(np.ones(6)), phi, d6, rl.spin_signs(6), 0.1)
    np.testing.assert_allclose([T, L, M, N], B @ np.ones(6), atol=1e-12)
    assert rl.spin_signs(6, "ppnnpn") == (1, 1, -1, -1, 1, -1)
    with pytest.raises(ValueError, match="needs 6 letters"):
        rl.spin_signs(6, "PNPN")
    with pytest.raises(ValueError, match="even rotor count"):
        rl.standard_spin(5)


def test_fixed_pitch_torque_per_thrust_is_constant() -> None:
    # C_T and C_Q constant at a fixed pitch in hover: Q/T is the same at every rotor speed (Eq 12-13, 15-a)
    R = 1.1
    A = r.disk_area(R)
    ct = r.hover_thrust_coefficient()
    ks = []
    for vt in (120.0, 160.0, 200.0):
        T = ct * P.rho * A * vt**2
        v_i = r.hover_induced_velocity(T, A)
        Q = r.torque(r.power(T, v_i, vt, A, 0.0, 0.0, 0.0, 4), vt / R)
        ks.append(rl.yaw_torque_coefficient(Q, T))
    assert np.ptp(ks) < 1e-12 * ks[0]
    assert 0.01 < ks[0] / R < 0.2
