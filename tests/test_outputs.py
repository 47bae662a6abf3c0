"""Issue 15 part C: one display-unit system (the quantity registry) for the summary, plots, CSV and
result.yaml; plots labelled from the registry, optima starred, infeasible points shown; the mission profile."""

from __future__ import annotations

import csv
import math
from dataclasses import replace
from pathlib import Path

import pytest
import yaml

from hybridopt.inputs.loader import load_problem
from hybridopt.missions.profile import mission_profile
from hybridopt.output import report
from hybridopt.output.plots import standard as plots
from hybridopt.solvers.orchestrator import solve
from hybridopt.trades import studies
from hybridopt.util import quantities
from hybridopt.util.quantities import si_value
from hybridopt.util.units import DEG, FT, HP, KNOT, LB, LBF, MILE

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "problems" / "quickstart.yaml"
MISSION = ROOT / "problems" / "mission_500lb_10km.yaml"
DROPOFF = ROOT / "problems" / "hybrid_mission_dropoff.yaml"


@pytest.fixture(scope="module")
def quick():
    return solve(load_problem(QUICK))


@pytest.fixture
def figures(monkeypatch):
    """The figures the plotting functions save (kept open for their axes to be read)."""
    saved = []

    def keep(fig, path, **kw):
        saved.append(fig)
        return Path(path)

    from hybridopt.output.plots import mission as plots_mission

    monkeypatch.setattr(plots, "save_figure_atomic", keep)
    monkeypatch.setattr(plots_mission, "save_figure_atomic", keep)
    return saved


# the registry ------------------------------------------------------------------------------------------------
def test_one_unit_per_kind_and_words_for_axes():
    # the same kind shows in the same unit everywhere: power in hp (US) / kW (SI), torque in lbf ft (US)
    assert quantities.axis_label("cruise.battery_power") == "battery power in cruise [hp]"
    assert quantities.axis_label("cruise.battery_power", system="si") == "battery power in cruise [kW]"
    assert quantities.to_display(LBF * FT, "torque", "us") == pytest.approx((1.0, "lbf ft"))
    assert quantities.axis_label("gross_mass") == "gross mass [lb]"  # words, not the raw identifier
    assert quantities.axis_label("mission.1.cruise.distance") == "distance, segment 1 (cruise) [mi]"
    assert quantities.label("payload", "mass") == "payload [lb]"  # CSV header: the name and the unit
    assert quantities.parse_label("payload [lb]") == ("payload", "lb")
    assert quantities.parse_label("status") == ("status", "")
    # derivative units in words (not "mi/-", "d/d" or "lb/ft/s")
    assert quantities.per("mi", "lb") == "mi per lb" and quantities.per("mi", "") == "mi per unit"
    assert quantities.per("lb", "ft/s") == "lb per ft/s"


def test_small_values_keep_their_digits():
    assert quantities.fmt(0.48) == "0.48" and quantities.fmt(0.0) == "0" and quantities.fmt(4224.3) == "4,224"
    assert quantities.fmt(math.nan) == "-"


def test_result_values_read_back_to_si_also_from_the_older_bare_si_files():
    assert si_value({"value": 1.0, "unit": "mi"}) == pytest.approx(MILE)
    assert si_value({"value": 10.0, "unit": "deg"}) == pytest.approx(10 * DEG)
    assert si_value({"value": 0.25, "unit": "-"}) == 0.25 and math.isnan(si_value({"value": None, "unit": "lb"}))
    assert si_value({"value": 181.4, "unit": "kg"}) == 181.4 and si_value(3.5) == 3.5  # the older files
    assert si_value({"value": 2.58, "unit": "1/h"}) == 2.58  # a C-rate is stored per hour
    assert quantities.si_values({"value": [1.0, None], "unit": "kt"})[0] == pytest.approx(KNOT)
    assert quantities.si_values([2.0, None])[0] == 2.0


def test_parameters_show_in_the_registry_unit_of_their_kind():
    from hybridopt.components.parameters import DeSmidt2020 as P

    assert report.parameter_unit(P, "tip_speed_hover") == ("ft/s", pytest.approx(FT))  # a tip speed, not kt
    assert report.parameter_unit(P, "cell_mass") == ("g", pytest.approx(1e-3))
    assert report.parameter_unit(P, "payload_mass", "si") == ("kg", 1.0)
    assert report.parameter_unit(P, "rotor_mass_p1")[0] == "g/in^2"  # a fit coefficient keeps its unit


# the summary ----------------------------------------------------------------------------------------------------
def test_summary_masses_are_totals_with_the_mass_of_each_and_units_from_the_registry(quick):
    text = report.summary(quick)
    best = quick.best
    line = next(x for x in text.splitlines() if x.strip().startswith("rotor_mass, 4 rotors"))
    total, each = 4 * best["rotor_mass"] / LB, best["rotor_mass"] / LB
    assert f"{total:.4g} lb" in line and f"({each:.4g} lb each)" in line
    assert "(x4)" not in text and "N m" not in text and "/-" not in text and "d/d" not in text
    assert "lbf ft" in text and "mi per V" in text and "mi per unit" in text and "% per %" in text
    assert f"{best['cruise.battery_power'] / HP:.4g} hp" in text  # power in hp, as in the plots


def test_sensitivities_in_display_units(quick):
    rows = {r["name"]: r for r in report.sensitivity_table(quick.best, quick.problem.params)}
    r = rows["payload_mass"]
    assert r["unit"] == "mi per lb" and r["value_unit"] == "lb"
    assert r["value"] == pytest.approx(400.0)
    assert r["per_user_unit"] == pytest.approx(r["d_objective"] * LB / MILE, rel=1e-12)  # hand conversion
    si = {x["name"]: x for x in report.sensitivity_table(quick.best, quick.problem.params, "si")}
    assert si["payload_mass"]["unit"] == "km per kg"
    assert si["payload_mass"]["per_user_unit"] == pytest.approx(r["d_objective"] / 1e3, rel=1e-12)


# result.yaml ----------------------------------------------------------------------------------------------------
def _entries(d):
    return [v for v in d.values()]


@pytest.mark.parametrize("system", ["us", "si"])
def test_result_yaml_values_carry_units_everywhere(quick, tmp_path, system):
    report.write_result(quick, tmp_path, plots=False, system=system)
    data = yaml.safe_load((tmp_path / "result.yaml").read_text())
    assert data["units"] == system
    best = next(b for b in data["branches"] if b["branch"] == data["best_branch"])
    for section in ("values", "parameters", "sensitivities", "log_sensitivities"):
        assert best[section] and all(set(v) == {"value", "unit"} and v["unit"] for v in _entries(best[section]))
    rng = quick.best["range"]
    if system == "us":
        assert best["values"]["range"] == {"value": pytest.approx(rng / MILE), "unit": "mi"}
        assert best["parameters"]["tip_speed_hover"] == {"value": pytest.approx(550.0), "unit": "ft/s"}
        assert data["problem"]["payload"] == {"value": pytest.approx(400.0), "unit": "lb"}
        assert best["sensitivities"]["payload_mass"]["unit"] == "mi per lb"
    else:
        assert best["values"]["range"] == {"value": pytest.approx(rng / 1e3), "unit": "km"}
        assert best["values"]["cruise.battery_power"]["unit"] == "kW"
    assert best["values"]["gear_ratio"]["unit"] == "-" and best["log_sensitivities"]["payload_mass"]["unit"] == \
        "% per %"
    sweep = data["speed_sweep"]
    assert sweep["speed"]["unit"] == ("kt" if system == "us" else "m/s") and len(sweep["feasible"]) == len(
        sweep["speed"]["value"])
    rotors = next(m for m in data["mass_breakdown"] if m["name"] == "rotor_mass")
    assert rotors["count"] == 4 and rotors["total"]["value"] == pytest.approx(4 * rotors["each"]["value"])
    assert si_value(rotors["each"]) == pytest.approx(quick.best["rotor_mass"])


def test_provenance_is_written_first(quick):
    data = report.result_dict(quick, "us", {"version": "0.0"})
    assert next(iter(data)) == "provenance" and data["provenance"] == {"version": "0.0"}
    assert report.result_dict(quick)["provenance"]["problem_file"] == quick.problem.source


def test_plot_redraws_from_result_yaml_and_from_the_older_bare_si_file(quick, tmp_path):
    new, old = tmp_path / "new", tmp_path / "old"
    report.write_result(quick, new, system="si")
    for f in new.glob("*.png"):
        f.unlink()
    assert {p.name for p in plots.result_plots(new)} == {"mass_breakdown.png", "performance_vs_speed.png"}
    old.mkdir()
    legacy = {"problem": {"name": "old", "architecture": "battery_electric"}, "best_branch": quick.best.branch,
              "best_n_rotors": 4, "branches": [s.to_dict() for s in quick.solutions],  # SI values with SI units
              "speed_sweep": {k: [None if isinstance(x, float) and math.isnan(x) else x for x in v]
                              for k, v in quick.speed_sweep.items()}}
    (old / "result.yaml").write_text(yaml.safe_dump(legacy))
    assert len(plots.result_plots(old, ("png", "pdf"))) == 4 and (old / "performance_vs_speed.pdf").exists()


# plots -------------------------------------------------------------------------------------------------------
def test_performance_vs_speed_marks_the_optimum_and_the_infeasible_speeds(quick, figures):
    best = quick.best
    plots.standard_plots(quick, Path("unused"))
    fig = figures[1]
    axes = fig.axes
    assert axes[0].get_ylabel() == "range [mi]" and axes[2].get_xlabel() == "forward speed [kt]"
    assert axes[1].get_ylabel() == "battery power in cruise [hp]"
    star = next(ln for ln in axes[0].lines if ln.get_marker() == "*")
    assert star.get_xdata()[0] == pytest.approx(best["cruise_speed"] / KNOT, rel=1e-12)
    assert star.get_ydata()[0] == pytest.approx(best["range"] / MILE, rel=1e-12)
    # the optimum is the top of the frozen design's range-vs-speed curve
    curve = axes[0].lines[0]
    assert max(y for y in curve.get_ydata() if y == y) <= star.get_ydata()[0] * (1 + 1e-6)
    n_bad = sum(not ok for ok in quick.speed_sweep["feasible"])
    crosses = [ln for ln in axes[0].lines if ln.get_marker() == "x"]
    assert n_bad > 0 and len(crosses[0].get_xdata()) == n_bad  # shown, not silently dropped
    assert "gear ratio at the lower end of its allowed range" in fig.texts[-1].get_text()  # in words


def test_mass_breakdown_labels_totals_and_small_values(figures):
    values = {"gross_mass": 100 * LB, "rotor_mass": 2 * LB, "fuel_tank_mass": 0.48 * LB}
    plots.mass_breakdown(values, Path("m.png"), [("rotors", "rotor_mass", True), ("fuel tank", "fuel_tank_mass",
                                                                                  False)], 4, "b")
    ax = figures[0].axes[0]
    assert [t.get_text() for t in ax.get_yticklabels()] == ["rotors (4 x 2 lb)", "fuel tank"]
    assert [t.get_text().strip() for t in ax.texts] == ["8", "0.48"]  # a 0.48 lb tank is not "0"
    assert ax.get_xlabel() == "mass on the vehicle [lb]"


def test_sweep_csv_has_units_in_headers_and_the_plot_stars_the_best_point(tmp_path, figures):
    p = load_problem(QUICK)
    p = replace(p, sweep={"payload": [100 * LB, 400 * LB, 20000 * LB]})
    res = studies.run_sweep(p, workers=1)
    report.write_study(res, tmp_path, plots=True)
    with open(tmp_path / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert "payload [lb]" in rows[0] and "objective [mi]" in rows[0] and "cruise_speed [kt]" in rows[0]
    assert [float(r["payload [lb]"]) for r in rows[:3]] == pytest.approx([100, 400, 20000])
    meta, back = report.read_study(tmp_path)  # back to SI
    assert meta["units"] == "us" and back[1]["payload"] == pytest.approx(400 * LB)
    assert back[1]["objective"] == pytest.approx(res.rows[1]["objective"], rel=1e-9)
    ax = figures[0].axes[0]
    assert ax.get_xlabel() == "payload [lb]" and ax.get_ylabel() == "range [mi]"
    geared = [r for r in res.rows if r["branch"] == res.branches[0] and r["status"] in plots.OK]
    top = max(geared, key=lambda r: r["objective"])
    stars = [ln for ln in ax.lines if ln.get_marker() == "*"]
    assert stars[0].get_ydata()[0] == pytest.approx(top["objective"] / MILE, rel=1e-12)
    crosses = [ln for ln in ax.lines if ln.get_marker() == "x"]
    assert crosses and crosses[0].get_xdata()[0] == pytest.approx(20000)  # the infeasible payload shown
    curves = [ln for ln in ax.lines if ln.get_marker() not in ("*", "x")]
    assert len(curves) == 2 and len({(c.get_linestyle(), c.get_marker()) for c in curves}) == 2  # apart in grey
    # an older CSV without units in its headers reads as SI
    (tmp_path / "sweep.csv").write_text("payload,branch,status,objective\n181.4,b,optimal,1000.0\n")
    assert report.read_study(tmp_path)[1] == [{"payload": 181.4, "branch": "b", "status": "optimal",
                                               "objective": 1000.0}]


# the mission profile --------------------------------------------------------------------------------------------
def test_mission_profile_adds_up_to_the_mission_outputs(tmp_path, figures):
    res = solve(load_problem(MISSION))
    best, mission = res.best, res.problem.mission
    rows = mission_profile(best.values, best.parameters, mission)
    assert [r["kind"] for r in rows] == [s.kind for s in mission.segments]
    assert rows[-1]["t1"] == pytest.approx(best["mission_time"], rel=1e-12)
    assert rows[-1]["charge1"] == pytest.approx(best["mission.battery_charge_used"], rel=1e-9)  # i_c t summed
    drop = next(r for r in rows if r["kind"] == "payload_change")
    assert drop["m0"] - drop["m1"] == pytest.approx(500 * LB)
    assert rows[-1]["m1"] == pytest.approx(best["landing_mass"], rel=1e-12)
    assert rows[1]["d1"] - rows[1]["d0"] == pytest.approx(10e3)
    report.write_result(res, tmp_path, plots=True)
    titles = [f._suptitle.get_text() if f._suptitle else "" for f in figures]
    assert sum("off-design" in t for t in titles) == 2  # one profile per solved off-design case
    axes = next(f for f, t in zip(figures, titles, strict=True) if len(f.axes) == 3 and "off-design" not in t).axes
    assert axes[0].get_ylabel() == "mass [lb]" and axes[1].get_ylabel() == "power [hp]"
    assert axes[-1].get_xlabel() == "mission time [min]" and axes[2].get_ylabel() == "battery charge used [%]"
    data = yaml.safe_load((tmp_path / "result.yaml").read_text())
    assert data["mission_profile"][1]["d1"] == {"value": pytest.approx(10e3 / MILE), "unit": "mi"}
    hover = dict(res.off_design)["empty hover"]  # an off-design case's own profile, the design frozen
    case = next(c for c in data["off_design"] if c["name"] == "empty hover")
    assert si_value(case["mission_profile"][-1]["t1"]) == pytest.approx(hover["hover_time"], rel=1e-9)


def test_off_design_profile_of_a_problem_without_a_design_mission(tmp_path):
    """A range/endurance problem (no design mission) with an off-design mission case: its profile is plotted
    (found by the random campaign through the command: problem 88 of benchmarks/reliability.py --seed 1 raised
    UnboundLocalError in plots.standard_plots, the profile functions being imported only for a design mission)."""
    from hybridopt.inputs.problem import problem_from_dict

    problem = problem_from_dict({
        "architecture": "battery_electric", "payload": "669 lb", "branches": {"n_rotors": 4},
        "design": {"cruise_speed": {"min": "5.141 kt", "max": "162.6 kt", "initial": "28.91 kt"}},
        "objective": "hover_endurance", "constraints": ["cruise_speed >= 13.6 m/s"],
        "off_design": [{"name": "off-design range", "mission": [{"hover": "1 min"}, {"cruise": "max"}],
                        "objective": "range", "payload": "320 lb"}]})
    res = solve(problem)
    assert res.problem.mission is None and res.best.success
    (name, case), = res.off_design
    assert case.success
    written = report.write_result(res, tmp_path, plots=True)
    profile = tmp_path / "mission_profile_off_design_1.png"
    assert profile in written and profile.stat().st_size > 0
    rows = mission_profile(case.values, case.parameters, problem.off_design[0]["mission"])
    assert [r["kind"] for r in rows] == ["hover", "cruise"]
    assert rows[-1]["d1"] == pytest.approx(case["range"], rel=1e-9)  # the cruise flies the case's range


def test_mission_profile_burns_the_fuel_the_mission_uses():
    res = solve(load_problem(DROPOFF), speed_sweep=False)
    best = res.best
    rows = mission_profile(best.values, best.parameters, res.problem.mission)
    assert rows[-1]["fuel1"] == pytest.approx(best["fuel_used"], rel=1e-9)
    assert rows[-1]["m1"] == pytest.approx(best["landing_mass"], rel=1e-9)
    assert all(r["m1"] <= r["m0"] + 1e-12 for r in rows)  # the vehicle only gets lighter


HYBRID_HOVER = """\
name: hybrid hover
architecture: series_hybrid
payload: 400 lb
design: {fuel_mass: free, gear_ratio_I: 2.0, gear_ratio_II: 0.3, battery_power_fraction: 0.3}
branches: {stage_I: geared, stage_II: geared}
mission:
  - hover: 6 min
  - cruise: {distance: 30 mi, speed: free}
  - payload_change: -400 lb
  - cruise: {distance: 30 mi, speed: free}
objective: fuel_mass
"""


def test_mission_profile_charge_of_a_battery_assisted_hover_on_fuel_nodes(tmp_path):
    """The hybrid's hover burns fuel over mass nodes with the battery assisting: its charge from the node-mean
    cell current times the hover time is within 1e-4 of the mission's own fuel-node integral (measured
    1.4e-6), and the profile closes on that integral exactly."""
    f = tmp_path / "h.yaml"
    f.write_text(HYBRID_HOVER)
    res = solve(load_problem(f), speed_sweep=False)
    best, mission = res.best, res.problem.mission
    used = best["mission.battery_charge_used"]
    raw = mission_profile({k: v for k, v in best.values.items() if k != "mission.battery_charge_used"},
                          best.parameters, mission)
    assert used > 0.5 and raw[0]["charge1"] == pytest.approx(used, rel=1e-4)
    assert all(r["charge1"] == raw[0]["charge1"] for r in raw)  # the battery works only in hover (Eq 108)
    rows = mission_profile(best.values, best.parameters, mission)
    assert rows[-1]["charge1"] == pytest.approx(used, rel=1e-12)
    assert rows[-1]["fuel1"] == pytest.approx(best["fuel_used"], rel=1e-9)


def test_three_objective_front_labels_and_infeasible_points(figures):
    meta = {"kind": "pareto", "name": "t", "objective": "range", "sense": "max", "units": "si",
            "names": ["hover_endurance", "gross_mass"],
            "kinds": {"objective": "distance", "hover_endurance": "time", "gross_mass": "mass"}}
    ok = {"branch": "b", "status": "optimal", "dominated": False}
    rows = [{**ok, "objective": 5e4, "hover_endurance": 600.0, "gross_mass": 500.0},
            {**ok, "objective": 4e4, "hover_endurance": 900.0, "gross_mass": 600.0},
            {**ok, "status": "infeasible", "objective": math.nan, "hover_endurance": 1800.0, "gross_mass": 400.0}]
    plots.study_plots(meta, rows, Path("unused"))
    ax, bar = figures[0].axes
    assert ax.get_xlabel() == "hover endurance [min]" and ax.get_ylabel() == "range [km]"
    assert bar.get_ylabel() == "gross mass [kg]"
    crosses = [ln for ln in ax.lines if ln.get_marker() == "x"]
    assert list(crosses[0].get_xdata()) == [pytest.approx(30.0)]  # the infeasible corner at 30 min, shown


def test_result_yaml_text_is_pyyaml_text(tmp_path):
    """hybridopt.output.yaml_text writes PyYAML's own text (block style, quoting, no folding) without its representer:
    compared on a solved four-branch result, on an infeasible one (reasons with ': ' are quoted), and on
    random documents of words near the 80-column fold."""
    import random

    from hybridopt.output import result_files, yaml_text

    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
    for name, data in (("hybrid", None), ("infeasible", {"design": {"battery_mass": "10 lb"}})):
        p = load_problem(ROOT / "problems" / ("hybrid_400lb.yaml" if name == "hybrid" else "quickstart.yaml"))
        if data:
            from hybridopt.inputs.problem import problem_from_dict

            p = problem_from_dict({"architecture": "battery_electric", "payload": "400 lb", **data})
        res = solve(p, speed_sweep=(name == "hybrid"))
        doc = result_files.result_dict(res)
        assert yaml_text.dump(doc) == yaml.dump(doc, Dumper=dumper, sort_keys=False)
    rng = random.Random(7)
    words = ["a", "bb", "ccc", "dddd", "x=1", "N_r=4,", "(1.2)", "'q'", "a: b", "é", "true", "1e5", "#"]
    for _ in range(2000):
        text = " ".join(rng.choice(words) for _ in range(rng.randint(1, 30)))
        doc = {"k" * rng.randint(1, 40): {"v" * rng.randint(1, 12): text, "l": [text[: rng.randint(0, 60)],
                                                                             {"m": text, "n": [], "o": {}}]},
               "x": [[1, 2.5e-7], [float("inf"), None, True]], "y": -0.0}
        assert yaml_text.dump(doc) == yaml.dump(doc, Dumper=dumper, sort_keys=False)
    shared = [1, 2]
    assert yaml_text.dump({"a": shared, "b": shared}) == yaml.dump({"a": shared, "b": shared}, Dumper=dumper,
                                                                       sort_keys=False)  # an alias
