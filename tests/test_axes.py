"""Study axes in the user's terms (issue 26): ``battery.specific_energy`` in Wh/kg as a sweep and a map axis,
a parameter swept in its own unit, one-axis maps."""

from __future__ import annotations

import csv
import dataclasses

import pytest

from hybridopt.commands.main import main
from hybridopt.components import battery
from hybridopt.components.parameters import DeSmidt2020
from hybridopt.inputs import map_axes, shipped
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import ProblemError, problem_from_dict
from hybridopt.output import report_compare
from hybridopt.solvers.orchestrator import solve
from hybridopt.trades import archmap
from hybridopt.trades.studies import run_sweep as sweep
from hybridopt.util import units

WH_KG = units.to_si(1.0, "Wh/kg")
QUICK = {"architecture": "battery_electric", "payload": "400 lb",
         "design": {"battery_mass": {"min": "50 lb", "max": "4000 lb", "initial": "800 lb"}, "gear_ratio": 0.25},
         "branches": {"n_rotors": 4, "drive": "geared"}}


def test_specific_energy_sweep_equals_the_battery_key_at_each_point():
    """Each point of a battery.specific_energy sweep is the problem with ``battery: {specific_energy: e}``:
    the same optimum (the one equivalent-cell rule, hybridopt.inputs.axes)."""
    p = problem_from_dict({**QUICK, "sweep": {"battery.specific_energy": ["150 Wh/kg", "300 Wh/kg"]}})
    assert p.sweep["battery.specific_energy"] == pytest.approx([150 * WH_KG, 300 * WH_KG])
    res = sweep(p)
    for row in res.rows:
        e = row["battery.specific_energy"] / WH_KG
        alone = solve(problem_from_dict({**QUICK, "battery": {"specific_energy": f"{e:g} Wh/kg"}}),
                      speed_sweep=False, explain=False).best
        assert row["status"] == "optimal"
        assert row["objective"] == pytest.approx(alone.objective, rel=1e-6)
        assert row["battery_mass"] == pytest.approx(alone["battery_mass"], rel=1e-5)


def test_specific_energy_axis_is_checked_and_shown_in_wh_per_kg(tmp_path):
    with pytest.raises(ProblemError, match=r"sweep\.battery\.specific_energy\[0\].*specific energy"):
        problem_from_dict({**QUICK, "sweep": {"battery.specific_energy": ["150 kg"]}})
    with pytest.raises(ProblemError, match="cell capacity it gives"):
        problem_from_dict({**QUICK, "sweep": {"battery.specific_energy": ["200000 Wh/kg"]}})
    out = tmp_path / "s"
    assert main(["sweep", shipped.resolve("quickstart").as_posix(), "--set",
                 "battery.specific_energy=128.5Wh/kg,257Wh/kg", "--output", str(out), "--no-plots"]) == 0
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    assert [float(r["battery.specific_energy [Wh/kg]"]) for r in rows[:2]] == [128.5, 257.0]


def test_a_parameter_axis_is_shown_in_its_own_unit(tmp_path):
    """cell_capacity swept in mAh is written in mAh (it used to be coulombs without a unit)."""
    out = tmp_path / "c"
    assert main(["sweep", shipped.resolve("quickstart").as_posix(), "--set", "cell_capacity=5000mAh,6000mAh",
                 "--output", str(out), "--no-plots"]) == 0
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    assert [float(r["cell_capacity [mAh]"]) for r in rows[:2]] == pytest.approx([5000.0, 6000.0])


def test_one_axis_specific_energy_map(tmp_path):
    """``map --x battery.specific_energy=...`` alone: one row per value, no y column, a line plot; the battery-
    electric gross mass falls as the cells store more, the IC engine's does not move (it has no battery)."""
    cmp = load_problem(shipped.resolve("compare_400lb_30mi"))
    for p in cmp.problems.values():
        p.off_design = ()
    del cmp.problems["series_hybrid"]
    x = map_axes.axes_from_flags(cmp, cmp.source, [("x", "battery.specific_energy=200Wh/kg:400Wh/kg:3")])["x"]
    res = archmap.run_map(cmp, x, map_axes.one_axis(cmp))
    be = [r["battery_electric.objective"] for r in res.rows]
    ic = [r["ic_engine.objective"] for r in res.rows]
    assert len(res.rows) == 3 and be == sorted(be, reverse=True) and be[0] > be[-1]
    assert ic == pytest.approx([ic[0]] * 3, rel=1e-9)
    written = report_compare.write_map(res, tmp_path, system="si")
    rows = list(csv.reader((tmp_path / "map.csv").open()))
    assert rows[0][:3] == ["battery.specific_energy [Wh/kg]", "winner", "margin [%]"]
    assert [float(r[0]) for r in rows[1:]] == [200.0, 300.0, 400.0]
    assert tmp_path / "map.png" in written
    import yaml

    meta = yaml.safe_load((tmp_path / "map.yaml").read_text())
    assert next(iter(meta)) == "provenance" and meta["y"] is None
    assert battery.pack_specific_energy(DeSmidt2020) == pytest.approx(128.5 * WH_KG, rel=1e-3)  # the report's cell
    assert dataclasses.is_dataclass(res.x)
