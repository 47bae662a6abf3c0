"""The smaller items of issue 27: messages that name the right thing in the run's units, and the hot-and-high
study runnable outside a clone."""

from __future__ import annotations

import pytest

from hybridopt.inputs.problem import ProblemError, problem_from_dict
from hybridopt.util import units

BE = {"architecture": "battery_electric", "payload": "400 lb", "design": {"battery_mass": "500 lb", "gear_ratio": 0.2},
      "branches": {"drive": "geared"}}


@pytest.mark.parametrize("key,dim,unit,text", [
    ("conditions.altitude", "length", None, "altitude needs a unit, e.g. `1500 m` (a length;"),
    ("mission[0].cruise.altitude", "length", None, "altitude needs a unit, e.g. `1500 m`"),
    ("mission[0].climb.to", "length", None, "climb altitude needs a unit, e.g. `1500 m`"),
    ("mission[0].cruise.distance", "length", None, "cruise distance needs a unit, e.g. `1500 km`"),
    ("overrides.c_rate_max", "angular_speed", "1/h", "`1500 1/h` (a rate per unit of time;"),
    ("overrides.motor_speed", "angular_speed", None, "`1500 rpm` (an angular speed;"),
])
def test_needs_unit_messages_name_the_quantity(key, dim, unit, text):
    assert text in units.needs_unit_message(key, dim, 1500.0, unit)


def test_descend_to_errors_name_descend_to():
    data = {**BE, "mission": [{"climb": {"to": "100 m", "rate": "1 m/s"}}, {"cruise": "1 km"},
                              {"descend": {"to": "20 km", "rate": "1 m/s"}}], "objective": "gross_mass"}
    with pytest.raises(ProblemError) as e:
        problem_from_dict(data)
    assert e.value.key == "mission[2].descend.to"


def test_quantity_with_unit_is_the_one_rule():
    assert units.quantity_with_unit("10 kt", "speed", "headwind") == pytest.approx(10 * 0.514444, rel=1e-5)
    assert units.quantity_with_unit(0, "speed", "headwind") == 0.0 and units.quantity_with_unit("0", "speed", "x") == 0
    for bare in (10, -10, "10", 2.5):
        with pytest.raises(units.UnitError, match="headwind speed needs a unit"):
            units.quantity_with_unit(bare, "speed", "mission[0].cruise.headwind")
    with pytest.raises(units.UnitError):
        units.quantity_with_unit(True, "speed", "headwind")


def test_temperature_offset_in_degf_is_a_difference_of_five_ninths_kelvin():
    p = problem_from_dict({**BE, "conditions": {"temperature_offset": "18 degF"}})
    assert p.params.temperature_offset == pytest.approx(10.0, rel=1e-12)


def test_mission_summary_shows_altitude_and_headwind_in_the_runs_units():
    from hybridopt.output import report
    from hybridopt.solvers import orchestrator as api

    p = problem_from_dict({**BE, "design": {"battery_mass": {"min": "100 lb", "max": "2000 lb"}},
                           "mission": [{"hover": "1 min"}, {"cruise": {"distance": "5 km", "headwind": "-10 kt",
                                                                      "altitude": "500 m"}}, {"hover": "1 min"}],
                           "objective": "gross_mass"})
    res = api.solve(p, speed_sweep=False)
    assert res.best is not None
    us = report.summary(res, "us")
    line = next(ln for ln in us.splitlines() if "headwind" in ln)
    assert "at 1,640 ft ISA+0 K, headwind -10 kt" in line, line  # 500 m = 1640.4 ft
    si = next(ln for ln in report.summary(res, "si").splitlines() if "headwind" in ln)
    assert "at 500 m ISA+0 K, headwind -5.144 m/s" in si, si  # 10 kt = 5.1444 m/s


def test_hot_and_high_refuses_a_folder_without_its_problems_and_finds_its_own_outside_a_clone(tmp_path, monkeypatch,
                                                                                             capsys):
    from hybridopt import hot_and_high
    from hybridopt.inputs.shipped import problems_dir

    monkeypatch.chdir(tmp_path)  # no problems/ folder here: the default must be the shipped one
    assert hot_and_high.main(["--problems", str(tmp_path), "--output", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "hot_and_high_battery_electric.yaml" in err
    assert all((problems_dir() / f"hot_and_high_{a}.yaml").is_file() for a in hot_and_high.ARCHITECTURES)
    (tmp_path / "f").write_text("a file")  # an unwritable --output: refused after the problems were found
    assert hot_and_high.main(["--output", str(tmp_path / "f" / "x")]) == 2
    err = capsys.readouterr().err
    assert "output folder" in err and ".yaml" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f"]  # nothing written
