"""Series-hybrid missions: the design block and operating-point block shared by build() and hybridopt.missions.mission
(D7, D8, D10, D11); the battery in hover only, fuel always; off-design with the design frozen."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
import yaml

from hybridopt.architectures import series_hybrid as sh
from hybridopt.commands.main import main
from hybridopt.components import battery
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.inputs.loader import load_problem
from hybridopt.missions import mission as M
from hybridopt.solvers.orchestrator import parameter_values, solve, solve_off_design
from hybridopt.util import units
from hybridopt.util.quantities import si_value

LB = units.LB
ROOT = Path(__file__).resolve().parents[1]
GEARED = sh.Branch(4, "geared", "geared")
DROPOFF = ROOT / "problems" / "hybrid_mission_dropoff.yaml"


def design(gamma=0.0, t_h=0.0):
    """The report's 400 lb / 15 lb fuel design with n_gb,I = 2.0, n_gb,II = 0.3 (the generator speed free)."""
    bounds = {"fuel_mass": (15 * LB,) * 2, "gear_ratio_I": (2.0, 2.0), "gear_ratio_II": (0.3, 0.3),
              "battery_power_fraction": (gamma, gamma), "hover_time": (t_h, t_h)}
    guess = {"payload_mass": 400 * LB, "fuel_mass": 15 * LB, "battery_power_fraction": gamma, "hover_time": t_h}
    return bounds, guess


def fly(segments, objective, gamma=0.0, t_h=0.0, nodes=5):
    bounds, guess = design(gamma, t_h)
    s = M.build("series_hybrid", GEARED, sh.Options(), M.Mission(tuple(segments), nodes=nodes), P,
                objective=objective, guess=guess)
    return s.solve({**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}, bounds=bounds)


def range_problem(gamma=0.0, t_h=0.0):
    bounds, guess = design(gamma, t_h)
    return sh.build(GEARED, sh.Options(), guess=guess).solve(parameter_values(P, 400 * LB), bounds=bounds)


def test_single_cruise_mission_is_the_range_problem():
    """One 'cruise: max' segment on the full tank over the same 5 fuel nodes is the Section 4 range problem
    (same point block, one more unknown - the fuel burned - bounded by the fuel loaded): measured 6e-12."""
    plain = range_problem()
    mis = fly([M.Segment("cruise", distance="max")], "range")
    assert plain.status == mis.status == "optimal"
    assert mis["range"] == pytest.approx(plain["range"], rel=1e-6)
    assert mis["generator_speed"] == pytest.approx(plain["generator_speed"], rel=1e-5)
    assert mis["mission.0.cruise.speed"] == pytest.approx(plain["cruise_speed"], rel=1e-5)
    assert mis["fuel_used"] == pytest.approx(15 * LB, rel=1e-8)
    assert "mission.battery_charge_used" not in mis.values  # no battery drawn in cruise (D8)


def test_hover_segment_draws_the_battery_share_and_burns_fuel():
    """D8 in a mission: in hover the battery supplies gamma P_esc,in and the generator the rest; in cruise the
    battery is off. The battery (D10: sized for max(t_h, 3600/C_max) = 6 min at the design hover) covers a
    2-min hover with a third of its charge (a little less: the vehicle gets lighter); a hover longer than it
    lasts is infeasible."""
    gamma, t = 0.3, 120.0
    sol = fly([M.Segment("hover", t), M.Segment("cruise", distance="max")], "range", gamma=gamma)
    assert sol.status == "optimal"
    tag = "mission.0.hover"
    assert sol[f"{tag}.battery_power"] == pytest.approx(gamma * sol[f"{tag}.esc_input_power"], rel=1e-12)
    assert "mission.1.cruise.battery_power" not in sol.values
    used = sol["mission.battery_charge_used"]
    assert 0.3 < used < t / sol["hover.battery_time"]
    i_c = float(battery.cell_current(sol[f"{tag}.battery_power"] * P.cell_mass / sol["battery_mass"]))
    assert i_c * t / P.cell_capacity == pytest.approx(used, rel=1e-3)  # node 0 of a 5-node hover
    burned = sol[f"{tag}.fuel_burned"]
    # the hover burns fuel; at most as much as at the design point (a free generator speed, a lighter vehicle)
    assert 0.99 * sol["hover.fuel_flow"] * t < burned <= sol["hover.fuel_flow"] * t * (1 + 1e-6)
    assert sol["fuel_used"] == pytest.approx(15 * LB, rel=1e-8)
    # without a battery share the same hover burns more fuel and draws no charge
    no_b = fly([M.Segment("hover", t), M.Segment("cruise", distance="max")], "range", gamma=0.0)
    assert no_b.status == "optimal" and no_b["mission.battery_charge_used"] == pytest.approx(0.0, abs=1e-12)
    assert no_b[f"{tag}.fuel_burned"] > burned
    too_long = fly([M.Segment("hover", 400.0), M.Segment("cruise", distance="max")], "range", gamma=gamma)
    assert not too_long.success


def test_design_hover_segment_against_the_range_problem():
    """A 6-min mission hover with t_h = 6 min (D11): the same battery is used up (to 0.2 %: the vehicle gets
    lighter) and the range is within 0.1 % of the range problem's, a little longer (the mission hover burns
    less fuel than the design point: lighter, and free to choose its generator speed)."""
    plain = range_problem(0.3, 360.0)
    mis = fly([M.Segment("hover", 360.0), M.Segment("cruise", distance="max")], "range", gamma=0.3, t_h=360.0)
    assert plain.status == mis.status == "optimal"
    assert 0.995 < mis["mission.battery_charge_used"] < 1.0
    assert mis["mission.0.hover.fuel_burned"] <= plain["hover.fuel_burned"]
    assert plain["range"] <= mis["range"] < 1.001 * plain["range"]


def test_free_hover_keeps_the_battery_design_time():
    """'hover: max' maximises the mission's hover ("mission.hover_time"); the design variable hover_time (the
    battery design time) keeps its name and value. On the full tank, the vehicle getting lighter, it outlasts
    the design point's hover endurance."""
    sol = fly([M.Segment("hover")], "hover_time")
    assert sol.status == "optimal" and sol["hover_time"] == 0.0
    assert sol["hover_endurance"] < sol["mission.hover_time"] < 1.05 * sol["hover_endurance"]


def test_off_design_at_design_conditions_reproduces_the_design():
    p = replace(load_problem(DROPOFF), off_design=())
    res = solve(p)
    assert res.best is not None and res.best.status == "optimal"
    same = {"name": "same", "mission": p.mission, "objective": "radius", "sense": "max", "payload": None,
            "fuel_fraction": 1.0}
    again = solve_off_design(p, res.best, same)
    assert again.success
    assert again["radius"] == pytest.approx(res.best["radius"], rel=1e-8)
    for k in sh.SIZING_VARIABLES:
        if k in again.values:
            assert again[k] == pytest.approx(res.best[k], rel=1e-9)
    assert again["gross_mass"] == pytest.approx(res.best["gross_mass"], rel=1e-8)


def test_dropoff_problem_file_and_partial_payload_sweep(tmp_path):
    """problems/hybrid_mission_dropoff.yaml: the drop-off radius (measured 52.8 mi) and the frozen design's
    radius over partial payloads (83.4 / 70.4 / 60.5 / 52.8 mi at 100..400 lb)."""
    assert main(["solve", str(DROPOFF), "--output", str(tmp_path), "--no-plots"]) == 0
    data = yaml.safe_load((tmp_path / "result.yaml").read_text())
    best = next(b for b in data["branches"] if b["branch"] == "N_r=4, I geared, II geared")
    radius = si_value(best["values"]["radius"])
    assert 40 * units.MILE < radius < 70 * units.MILE
    # separate outbound and return speeds (Fig 73b): the empty return flies slower
    assert best["values"]["mission.2.cruise.speed"]["value"] < best["values"]["mission.0.cruise.speed"]["value"]
    rows = data["off_design_sweeps"]["partial payload drop-off"]
    assert [r["status"] for r in rows] == ["optimal"] * 4
    radii = [si_value(r["radius"]) for r in rows]
    assert radii == sorted(radii, reverse=True)
    assert rows[-1]["payload"] == {"value": pytest.approx(400), "unit": "lb"}
    assert radii[-1] == pytest.approx(radius, rel=1e-7)
    assert all(si_value(r["fuel_used"]) == pytest.approx(15 * LB, rel=1e-7) for r in rows)


def test_off_design_far_from_the_design_point():
    """Off-design missions of the frozen design from an empty vehicle to the design payload, full and half tank,
    each started from the design alone: the sized unknowns are frozen with the sizing variables
    (the NLP's design category) and a failed start is retried by continuation from the design's payload and tank; a
    continuation reproduces the direct solve where that one succeeds."""
    from hybridopt.solvers.orchestrator import _design_walk, mission_solver

    p = replace(load_problem(DROPOFF), off_design=())
    d = solve(p).best
    radius = M.Mission((M.Segment("cruise", distance="radius"), M.Segment("payload_change", mass_change=None),
                        M.Segment("cruise", distance="radius")))
    for frac in (1.0, 0.5):
        radii = []
        for pay in (0, 50, 150, 250, 350):
            sol = solve_off_design(p, d, {"mission": radius, "objective": "radius", "sense": "max",
                                          "payload": pay * LB, "fuel_fraction": frac})
            assert sol.success, (pay, frac)
            assert sol["gross_mass"] == d["gross_mass"] and sol["fuel_used"] == pytest.approx(frac * 15 * LB)
            radii.append(sol["radius"])
        assert radii == sorted(radii, reverse=True)
    case = {"mission": M.Mission((M.Segment("cruise", distance="max"),)), "objective": "range", "sense": "max",
            "payload": 250 * LB, "fuel_fraction": 0.8}
    direct = solve_off_design(p, d, case)
    assert direct.success and "start" not in direct.extra
    solver = mission_solver(p, p.branches()[0], case["mission"], "range", "max")
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 250 * LB, "mission.fuel_fraction": 0.8}
    frozen = {k: (d[k], d[k]) for k in solver.nlp.in_category("design")}
    walked = _design_walk(solver, pv, frozen, {k: d.values[k] for k in solver.nlp.variables if k in d.values},
                          400 * LB)()
    assert walked is not None and walked.success and "continuation" in walked.extra["start"]
    assert walked["range"] == pytest.approx(direct["range"], rel=1e-8)
