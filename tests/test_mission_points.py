"""Missions declare each kind of operating point once and replay it at every node
(hybridopt.architectures.flight.PointTemplates):
the NLP must be the one the direct route (every node declared by its own point block) poses, row for row, and
its optimum the same."""

from __future__ import annotations

import numpy as np
import pytest

from hybridopt.architectures import ic_engine as ic
from hybridopt.architectures import series_hybrid as sh
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.missions import mission as M
from hybridopt.solvers.orchestrator import parameter_values
from hybridopt.util import units

LB = units.LB
GEARED = sh.Branch(4, "geared", "geared")
#: the 400 lb / 15 lb fuel, 2.0 / 0.3 vehicle of problems/hybrid_400lb.yaml, without battery share (D11)
DESIGN = {"fuel_mass": (15 * LB,) * 2, "gear_ratio_I": (2.0, 2.0), "gear_ratio_II": (0.3, 0.3),
          "battery_power_fraction": (0.0, 0.0), "hover_time": (0.0, 0.0)}
GUESS = {"payload_mass": 400 * LB, "fuel_mass": 15 * LB, "battery_power_fraction": 0.0, "hover_time": 0.0}


def twelve_segments() -> M.Mission:
    """The 12-segment mission of benchmarks/run.py: 2 km legs and 1 min hovers alternating, a maximised cruise last."""
    segs = [M.Segment("cruise", distance=2000.0) if i % 2 == 0 else M.Segment("hover", duration=60.0)
            for i in range(11)]
    return M.Mission((*segs, M.Segment("cruise", distance="max")))


def both_routes(mission: M.Mission, calls: list[str], monkeypatch: pytest.MonkeyPatch):
    """The series-hybrid solver of ``mission`` built with shared points and by the direct route, counting the
    point blocks each build declares."""
    block = sh.point_block

    def counted(nlp, tag, *args, **kw):
        calls.append(tag)
        return block(nlp, tag, *args, **kw)

    monkeypatch.setattr(sh, "point_block", counted)
    shared = M.build("series_hybrid", GEARED, sh.Options(), mission, P, guess=GUESS)
    n_shared = len(calls)
    direct = M.build("series_hybrid", GEARED, sh.Options(), mission, P, guess=GUESS, shared_points=False)
    return shared, direct, n_shared, len(calls) - n_shared


def test_twelve_segment_mission_shares_points_and_poses_the_same_nlp(monkeypatch):
    calls: list[str] = []
    shared, direct, n_shared, n_direct = both_routes(twelve_segments(), calls, monkeypatch)
    # 12 fuel-burning segments of 3 mass nodes each: 36 point blocks by the direct route, two kinds (a hover at
    # speed 0, a cruise at its free speed; same design, condition and start) when shared
    assert (n_shared, n_direct) == (2, 36)
    a, b = shared.nlp, direct.nlp
    assert list(a.variables) == list(b.variables) and len(a.variables) == 224
    assert [(v.scale, v.lb, v.ub, v.init) for v in a.variables.values()] == \
        [(v.scale, v.lb, v.ub, v.init) for v in b.variables.values()]
    assert [(g.name, g.start, g.stop, g.scale, g.equality) for g in a.groups.values()] == \
        [(g.name, g.start, g.stop, g.scale, g.equality) for g in b.groups.values()]
    assert list(a.outputs) == list(b.outputs) and list(a.checks) == list(b.checks)
    # the same functions: every output and constraint row equal at the start and at a point 10 % away
    p = shared.parameter_vector({"mission.payload": 400 * LB, "payload_mass": 400 * LB})
    rng = np.random.default_rng(3)
    for x in (shared._x0, shared._x0 * (1 + 0.1 * rng.standard_normal(shared._x0.size))):
        out_a, g_a = shared._point_values(x, p)
        out_b, g_b = direct._point_values(x, p)
        np.testing.assert_array_equal(g_a, g_b)  # the same operations on the same operands: bit for bit
        np.testing.assert_array_equal(out_a, out_b)


def test_twelve_segment_range_equals_the_direct_route(monkeypatch):
    shared, direct, _, _ = both_routes(twelve_segments(), [], monkeypatch)
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    a = shared.solve(pv, bounds=DESIGN)
    b = direct.solve(pv, bounds=DESIGN)
    assert a.success and b.success
    # one NLP solved twice: the optima agree to IPOPT's tolerance (tol 1e-10; the Hessians differ in rounding
    # only, their expression graphs being shared differently)
    assert a.objective == pytest.approx(b.objective, rel=1e-9)
    assert a["range"] == pytest.approx(b["range"], rel=1e-9)
    assert a["fuel_used"] == pytest.approx(15 * LB, rel=1e-8)  # the maximised cruise burns every kg loaded
    # six 2 km legs flown and the range over ground is the maximised leg alone (D7: distances summed per leg)
    assert sum(a[f"mission.{j}.cruise.distance"] for j in range(0, 11, 2)) == pytest.approx(12000.0, rel=1e-9)
    assert a["range"] == pytest.approx(a["mission.11.cruise.distance"], rel=1e-12)


def test_ic_engine_mission_with_fixed_speed_shares_points():
    """A fixed speed is part of a point's kind (its graph folds the number): two legs at 30 m/s share one
    template, a third at 40 m/s has its own; the NLP equals the direct route's."""
    mission = M.Mission((M.Segment("cruise", distance=3000.0, speed=30.0), M.Segment("hover", duration=30.0),
                         M.Segment("cruise", distance=3000.0, speed=30.0),
                         M.Segment("cruise", distance="max", speed=40.0)))
    guess = {"payload_mass": 400 * LB, "fuel_mass": 15 * LB}
    calls: list[str] = []
    block = ic.point_block

    def counted(nlp, tag, *args, **kw):
        calls.append(tag)
        return block(nlp, tag, *args, **kw)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(ic, "point_block", counted)
        shared = M.build("ic_engine", ic.Branch("H"), ic.Options(), mission, P, guess=guess)
    assert len(calls) == 3  # cruise at 30 m/s (shared by the two legs), hover, cruise at 40 m/s
    direct = M.build("ic_engine", ic.Branch("H"), ic.Options(), mission, P, guess=guess, shared_points=False)
    assert list(shared.nlp.variables) == list(direct.nlp.variables)
    assert list(shared.nlp.groups) == list(direct.nlp.groups)
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    p = shared.parameter_vector(pv)
    out_a, g_a = shared._point_values(shared._x0, p)
    out_b, g_b = direct._point_values(direct._x0, p)
    np.testing.assert_array_equal(g_a, g_b)
    np.testing.assert_array_equal(out_a, out_b)
    fuel = {"fuel_mass": (15 * LB,) * 2}
    a, b = shared.solve(pv, bounds=fuel), direct.solve(pv, bounds=fuel)
    assert a.status == b.status == "optimal"
    assert a.objective == pytest.approx(b.objective, rel=1e-9)
    # at a constant speed the Eq 74 integrals give distance = v t: the 40 m/s leg flew its own, folded speed
    assert a["mission.3.cruise.distance"] == pytest.approx(40.0 * a["mission.3.cruise.time"], rel=1e-9)
    assert a["mission.0.cruise.distance"] == pytest.approx(30.0 * a["mission.0.cruise.time"], rel=1e-9)
