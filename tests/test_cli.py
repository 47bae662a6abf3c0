"""CLI and problem files: shipped problems solve; every kind of bad input gives one message and exit 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from hybridopt.commands.main import main
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import ProblemError
from hybridopt.inputs.schema import json_schema
from hybridopt.util import units

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = sorted((ROOT / "problems").glob("*.yaml"))

GOOD = """\
name: t
architecture: battery_electric
payload: 400 lb
design:
  battery_mass: {min: 50 lb, max: 4000 lb, initial: 800 lb}
  gear_ratio: free
branches: {n_rotors: 4, drive: [geared, direct]}
objective: range
constraints:
  - hover_endurance >= 10 min
"""


def write(tmp_path: Path, text: str, name: str = "p.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_quickstart_solves_and_writes_results(tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["solve", str(ROOT / "problems" / "quickstart.yaml"), "--output", str(out)])
    assert code == 0
    text = capsys.readouterr().out
    assert "optimal" in text and "range" in text and "top sensitivities" in text
    data = yaml.safe_load((out / "result.yaml").read_text())
    assert data["status"] == "optimal"
    best = next(b for b in data["branches"] if b["branch"] == data["best_branch"])
    r = best["values"]["range"]["value"]  # in the run's display units (US by default)
    assert best["values"]["range"]["unit"] == "mi" and r > 0
    assert best["values"]["hover_endurance"]["unit"] == "min"
    assert best["values"]["hover_endurance"]["value"] >= 10 * (1 - 1e-6)  # the file's constraint holds
    assert (out / "mass_breakdown.png").stat().st_size > 1000
    assert (out / "performance_vs_speed.png").stat().st_size > 1000
    # the optimum range appears as the maximum of the speed sweep (design frozen, speed varied)
    sweep = data["speed_sweep"]
    assert sweep["range"]["unit"] == "mi" and sweep["speed"]["unit"] == "kt"
    assert max(x for x in sweep["range"]["value"] if x is not None and x == x) <= r * (1 + 1e-6)


@pytest.mark.parametrize("path", PROBLEMS, ids=[p.stem for p in PROBLEMS])
def test_shipped_problem_files_load(path):
    loaded = load_problem(path)
    for p in getattr(loaded, "problems", {"": loaded}).values():  # a comparison: one problem per architecture
        assert p.payload > 0 and p.branches()


def test_units_si_summary(tmp_path, capsys):
    p = write(tmp_path, GOOD)
    assert main(["solve", str(p), "--units", "si", "--no-plots", "--output", str(tmp_path / "o")]) == 0
    out = capsys.readouterr().out
    assert " km" in out and " kg" in out


BAD = [
    ("unknown top key", GOOD + "colour: red\n", "colour", "unknown key", 11),
    ("missing payload", GOOD.replace("payload: 400 lb\n", ""), "payload", "missing", None),
    ("wrong unit", GOOD.replace("400 lb", "400 ft/s"), "payload", "expected a mass", 3),
    ("unknown unit", GOOD.replace("400 lb", "400 stone"), "payload", "unknown unit 'stone'", 3),
    ("negative", GOOD.replace("400 lb", "-5 lb"), "payload", "must not be negative", 3),
    ("min above max", GOOD.replace("min: 50 lb, max: 4000 lb", "min: 5000 lb, max: 4000 lb"),
     "design.battery_mass", "min must be below max", 5),
    ("bad architecture", GOOD.replace("battery_electric", "steam"), "architecture", "allowed", 2),
    ("bad rotor count", GOOD.replace("n_rotors: 4", "n_rotors: 5"), "branches.n_rotors", "[4, 6, 8]", 7),
    ("bad constraint", GOOD.replace("hover_endurance >= 10 min", "endurance is long"), "constraints[0]",
     "cannot read", 10),
    ("constraint unit", GOOD.replace(">= 10 min", ">= 10 lb"), "constraints[0]", "expected a time", 10),
    ("unknown override", GOOD + "overrides: {warp_factor: 9}\n", "overrides.warp_factor", "unknown parameter", 11),
    ("bad override value", GOOD + "overrides: {esc_efficiency: 1.5}\n", "overrides.esc_efficiency",
     "(0, 1]", 11),
    ("bad objective", GOOD.replace("objective: range", "objective: happiness"), "objective", "allowed", 8),
    ("bad variant", GOOD + "variants: {induced_velocity_equation: guessed}\n",
     "variants.induced_velocity_equation", "allowed values", 11),
]


@pytest.mark.parametrize("label,text,key,msg,line", BAD, ids=[b[0] for b in BAD])
def test_bad_input_one_message_exit_2_nothing_written(tmp_path, capsys, label, text, key, msg, line):
    p = write(tmp_path, text)
    out = tmp_path / "never"
    assert main(["solve", str(p), "--output", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert str(p) in err and f": {key}:" in err and msg in err
    if line is not None:
        assert f"line {line}" in err
    assert not out.exists()


def test_malformed_yaml(tmp_path, capsys):
    p = write(tmp_path, "architecture: battery_electric\npayload: [400 lb\n")
    assert main(["solve", str(p)]) == 2
    err = capsys.readouterr().err
    assert "malformed YAML" in err and str(p) in err and "line" in err


def test_missing_file(tmp_path, capsys):
    assert main(["solve", str(tmp_path / "nope.yaml")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_infeasible_problem_exit_1_and_recorded(tmp_path, capsys):
    p = write(tmp_path, GOOD.replace("400 lb", "20000 lb"))
    out = tmp_path / "o"
    assert main(["solve", str(p), "--output", str(out)]) == 1
    text = capsys.readouterr().out
    assert "infeasible" in text and "no branch found a feasible design" in text and "physical limit: " in text
    assert "violated hover." not in text  # in words (issue 26): the group names stay in result.yaml
    assert "range =" not in text  # an infeasible branch shows no objective value
    data = yaml.safe_load((out / "result.yaml").read_text())
    assert data["status"] == "infeasible" and data["best_branch"] is None
    assert all(b["violated_constraints"] for b in data["branches"])


def test_problem_error_names_file_key_line(tmp_path):
    p = write(tmp_path, GOOD.replace("gear_ratio: free", "gear_ratio: 3.5"))
    with pytest.raises(ProblemError) as e:
        load_problem(p)
    assert e.value.key == "design.gear_ratio" and e.value.line == 6


def test_fixed_values_become_equal_bounds(tmp_path):
    text = (GOOD.replace("gear_ratio: free", "gear_ratio: 0.2").replace(", drive: [geared, direct]", "")
            .replace("battery_mass: {min: 50 lb, max: 4000 lb, initial: 800 lb}", "battery_mass: 500 lb"))
    p = load_problem(write(tmp_path, text))
    (br,) = p.branches()  # a fixed ratio != 1 and no drive list leaves only the geared branch
    assert br.geared
    b = p.bounds(br)
    assert b["battery_mass"] == (500 * units.LB, 500 * units.LB) and b["gear_ratio"] == (0.2, 0.2)
    both = load_problem(write(tmp_path, GOOD.replace("gear_ratio: free", "gear_ratio: 0.2"), "q.yaml"))
    assert [b.geared for b in both.branches()] == [True, False]  # explicit drive list: compare with direct


def test_schema_is_json_and_lists_every_key(capsys):
    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert schema == json_schema()
    assert {"architecture", "payload", "design", "objective", "constraints", "overrides"} <= set(schema["properties"])
    assert set(schema["properties"]["overrides"]["properties"]) >= {"structural_fraction", "tip_speed_hover"}


def test_transmission_command(capsys):
    assert main(["transmission", "--ratio", "0.2", "--power", "100 hp", "--speed", "5000 RPM"]) == 0
    out = capsys.readouterr().out
    assert "total mass 48.0" in out  # Table 4: 48.3 kg less the constant ~0.6 % (MODEL_NOTES R1)


def test_help_shows_examples(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    assert "hybridopt solve problems/quickstart.yaml" in capsys.readouterr().out


@pytest.mark.parametrize("path", PROBLEMS, ids=[p.stem for p in PROBLEMS])
def test_shipped_problem_files_validate_against_the_schema(path):
    """`hybridopt schema` is what editors check files with: every shipped file passes it."""
    jsonschema = pytest.importorskip("jsonschema")
    schema = json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    errors = list(jsonschema.Draft202012Validator(schema).iter_errors(yaml.safe_load(path.read_text())))
    assert not errors, errors[0].message


def test_schema_rejects_what_the_loader_rejects():
    jsonschema = pytest.importorskip("jsonschema")
    v = jsonschema.Draft202012Validator(json_schema())
    assert list(v.iter_errors({"architecture": "battery_electric", "payload": "400 lb", "design": {"warp": 1}}))
    assert list(v.iter_errors({"architecture": "ic_engine", "payload": "1 lb", "branches": {"layout": "Z"}}))
    assert list(v.iter_errors({"architecture": "steam", "payload": "1 lb"}))
    assert list(v.iter_errors({"architecture": "battery_electric", "payload": "1 lb", "battery": {"cells": 3}}))
    # expressions as objective and constraints pass the schema (the loader checks their names and units)
    ok = {"architecture": "battery_electric", "payload": "1 lb", "battery": {"specific_energy": "250 Wh/kg"},
          "objective": {"maximize": "range / gross_mass"}, "constraints": ["range / hover_endurance >= 30 kt"]}
    assert not list(v.iter_errors(ok))
    assert list(v.iter_errors({**ok, "objective": {"maximize": "rnage"}}))
