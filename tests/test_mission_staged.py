"""The staged mission formulation (hybridopt.missions.mission.build, ``staged=True``; not the default): every fuel
segment after
the first starts from a mass unknown with one balance row, and a battery share's per-cell current is the closed
form of Eq 41 (hybridopt.architectures.flight.cell_current_closed). It must pose the same problem as the formulation
before it
(``staged=False``: node masses as the running sum of the burns, the current an unknown with Eq 41 as its row):
the same optimum, to IPOPT's tolerance."""

from __future__ import annotations

import numpy as np
import pytest
from test_mission_points import DESIGN, GEARED, GUESS, LB, twelve_segments

from hybridopt.architectures import ic_engine as ic
from hybridopt.architectures import series_hybrid as sh
from hybridopt.components import battery
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.missions import mission as M
from hybridopt.solvers.orchestrator import parameter_values


def both(mission: M.Mission, arch: str = "series_hybrid", branch=GEARED, options=None, guess=GUESS, **kw):
    options = options if options is not None else sh.Options()
    return tuple(M.build(arch, branch, options, mission, P, guess=guess, staged=s, **kw) for s in (True, False))


def test_twelve_segment_mission_staged_equals_running_sum():
    staged, plain = both(twelve_segments())
    names = list(staged.nlp.variables)
    # 11 segments after the first start from a mass unknown; the 15 hover nodes' cell currents (gamma_bpf = 0
    # here: exactly 0) are closed forms, not unknowns; every node's current is still an output
    assert sum(n.endswith(".start_mass") for n in names) == 11
    assert not any(n.endswith("battery.cell_current") for n in names)
    assert sum(n.endswith("battery.cell_current") for n in plain.nlp.variables) == 15
    assert len(names) == len(plain.nlp.variables) - 15 + 11
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    a, b = staged.solve(pv, bounds=DESIGN), plain.solve(pv, bounds=DESIGN)
    assert a.status == b.status == "optimal"
    # one problem in two formulations: the optima agree to IPOPT's tolerance (tol 1e-10; measured 1e-14)
    assert a.objective == pytest.approx(b.objective, rel=1e-8)
    assert a["range"] == pytest.approx(b["range"], rel=1e-8)
    assert a["gross_mass"] == pytest.approx(b["gross_mass"], rel=1e-8)
    for j in range(0, 12, 2):
        assert a[f"mission.{j}.cruise.speed"] == pytest.approx(b[f"mission.{j}.cruise.speed"], rel=1e-6)
    # the balance rows: a segment's start mass is the mass the one before it leaves (hover j-1 burned its fuel)
    tags = [f"mission.{j}.{seg.kind}" for j, seg in enumerate(twelve_segments().segments)]
    for j in range(1, 12):
        before = a[f"{tags[j - 1]}.start_mass"] if j > 1 else a["takeoff_mass"]
        assert a[f"{tags[j]}.start_mass"] == pytest.approx(before - a[f"{tags[j - 1]}.fuel_burned"], rel=1e-12)
    assert a["mission.1.hover.0.battery.cell_current"] == 0.0  # no battery share: no current, no charge


def test_warm_restart_reaches_the_cold_optimum():
    """The benchmark's warm solve (+2 % payload, primal-dual from the optimum) ends at the optimum a cold solve
    finds. The running-sum formulation's warm start stopped 1.3e-8 short (measured): the degenerate
    battery rows at gamma_bpf = 0 (i_c = 0 on its bound, Eq 41's gradient parallel to it) gave multipliers
    of 1e9, which loosen IPOPT's scaled convergence test; staged: measured 1.2e-11, in 5 iterations."""
    staged, plain = both(twelve_segments())
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    sol = staged.solve(pv, bounds=DESIGN)
    pv2 = {**pv, "payload_mass": 1.02 * pv["payload_mass"], "mission.payload": 1.02 * pv["mission.payload"]}
    warm = staged.solve(pv2, bounds=DESIGN, x0=sol, warm=sol)
    cold = plain.solve(pv2, bounds=DESIGN)
    assert warm.status == cold.status == "optimal"
    assert warm.objective == pytest.approx(cold.objective, rel=1e-9)
    assert warm.objective < sol.objective  # a heavier payload flies less far


def test_battery_share_closed_form_equals_eq41_unknown():
    """A hover with the battery's share gamma_bpf = 0.3 (D15): the closed-form current equals Eq 41's root and
    the charge used is the running-sum formulation's (whose current is an unknown on Eq 41's row)."""
    gamma = 0.3
    bounds = {**DESIGN, "battery_power_fraction": (gamma, gamma)}
    guess = {**GUESS, "battery_power_fraction": gamma}
    mission = M.Mission((M.Segment("hover", 120.0), M.Segment("cruise", distance=2000.0),
                         M.Segment("hover", 60.0), M.Segment("cruise", distance="max")))
    staged, plain = both(mission, guess=guess)
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    a, b = staged.solve(pv, bounds=bounds), plain.solve(pv, bounds=bounds)
    assert a.status == b.status == "optimal"
    assert a.objective == pytest.approx(b.objective, rel=1e-8)
    assert a["mission.battery_charge_used"] == pytest.approx(b["mission.battery_charge_used"], rel=1e-7)
    assert a["mission.battery_charge_used"] > 0.0
    for tag in ("mission.0.hover", "mission.2.hover"):  # node 0 of each hover (the segment's point outputs)
        p_cell = a[f"{tag}.battery_power"] * P.cell_mass / a["battery_mass"]
        i_c = a[f"{tag}.0.battery.cell_current"]
        # rel 1e-9: the closed form divides by the battery mass plus its 1e-9 kg floor (measured 8.5e-11)
        assert i_c == pytest.approx(float(battery.cell_current(p_cell)), rel=1e-9)
        # Eq 41 per cell holds at the closed form's current (its residual is the unknown route's row)
        assert battery.cell_power_residual(i_c, p_cell) == pytest.approx(0.0, abs=1e-9 * p_cell)
        assert i_c == pytest.approx(b[f"{tag}.0.battery.cell_current"], rel=1e-6)


def test_ic_engine_mission_staged_equals_running_sum():
    mission = M.Mission((M.Segment("cruise", distance=3000.0), M.Segment("hover", duration=30.0),
                         M.Segment("payload_change", mass_change=-100 * LB),
                         M.Segment("cruise", distance="max")))
    guess = {"payload_mass": 400 * LB, "fuel_mass": 15 * LB}
    staged, plain = both(mission, "ic_engine", ic.Branch("H"), ic.Options(), guess)
    assert [n for n in staged.nlp.variables if n.endswith(".start_mass")] == \
        ["mission.1.hover.start_mass", "mission.3.cruise.start_mass"]
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    fuel = {"fuel_mass": (15 * LB,) * 2}
    a, b = staged.solve(pv, bounds=fuel), plain.solve(pv, bounds=fuel)
    assert a.status == b.status == "optimal"
    assert a.objective == pytest.approx(b.objective, rel=1e-8)
    # the payload dropped before the last leg: its start mass is the hover's end less 100 lb
    end_hover = a["mission.1.hover.start_mass"] - a["mission.1.hover.fuel_burned"]
    assert a["mission.3.cruise.start_mass"] == pytest.approx(end_hover - 100 * LB, rel=1e-12)
    assert np.isfinite(a["mission.3.cruise.speed"])


def test_a_start_moves_the_start_masses_with_its_design():
    """A cold start given as a dict (a multi-start's design values, hybridopt.solvers.orchestrator._start) leaves the
    segments' start masses out: each is worked out from the start itself (NLP.define: the mass the segments before leave
    at that start), not kept at the value the build's guess gave (measured on the reliability campaign's
    problem 68: 0.95 kg off at its first start), so IPOPT starts with every balance row met. The running-sum
    formulation has nothing to work out."""
    staged, plain = both(twelve_segments())
    assert plain.nlp.definitions == {}
    assert len(staged.nlp.definitions) == 11
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    # a start 40 lb heavier in fuel than the build's guess: the take-off mass, and every start mass, move
    start = {"fuel_mass": 55 * LB}
    p = staged.parameter_vector(pv)
    declared = staged._scaled(start)
    xs = staged._starts.completed(declared, p, start)
    rows = staged.residuals(xs, pv)
    starts = [n for n in staged.nlp.definitions]
    assert max(abs(staged.residuals(declared, pv)[n]) for n in starts) > 10.0  # the declared values: off
    assert max(abs(rows[n]) for n in starts) < 1e-9  # worked out from the start: every balance row met
    # a start mass the caller gives is kept
    given = {**start, starts[3]: 300.0}
    kept = staged._starts.completed(staged._scaled(given), p, given)
    assert kept[staged.nlp.variables[starts[3]].index] * staged.nlp.variables[starts[3]].scale == pytest.approx(300.0)
    # and a solve from it reaches the running-sum formulation's optimum
    a, b = staged.solve(pv, bounds=DESIGN, x0=start), plain.solve(pv, bounds=DESIGN, x0=start)
    assert a.status == b.status == "optimal"
    assert a.objective == pytest.approx(b.objective, rel=1e-8)
