"""Bad input is a clean error: exit 2, one line naming the file, key, line and what is allowed, nothing written.

One corpus per class of issue 11 (non-finite or absurd numbers, non-positive quantities, fractions out of
range, design values out of their admissible range wherever they appear, meaningless missions, duplicate
keys, study sizes, CLI flags, YAML resource attacks), plus valid edge cases that must still load.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hybridopt.commands.main import main
from hybridopt.components import limits
from hybridopt.components.parameters import Parameters
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import ProblemError
from hybridopt.util import units

ROOT = Path(__file__).resolve().parents[1]
QUICKSTART = str(ROOT / "problems" / "quickstart.yaml")

# line 1 architecture, 2 payload, 3 design, 4 branches; appended keys start at line 5
BE = """\
architecture: battery_electric
payload: 400 lb
design: {battery_mass: 500 lb, gear_ratio: 0.2}
branches: {drive: geared}
"""
SH = """\
architecture: series_hybrid
payload: 400 lb
design: {fuel_mass: 15 lb, gear_ratio_I: 2.0, gear_ratio_II: 0.3}
branches: {stage_I: geared, stage_II: geared}
"""
IC = """\
architecture: ic_engine
payload: 400 lb
design: {fuel_mass: 15 lb}
branches: {layout: X}
"""
MISSION = "mission: [{cruise: 10 km}, {payload_change: -400 lb}, {cruise: 10 km}]\nobjective: gross_mass\n"


# (label, file text, key path, a fragment of the message, line or None)
NUMBERS = [
    ("payload 1e308 lb", BE.replace("400 lb", "1e308 lb"), "payload", "(0 kg, 100000 kg]", 2),
    ("payload 1e400 lb", BE.replace("400 lb", "1e400 lb"), "payload", "finite", 2),
    ("payload .nan", BE.replace("400 lb", ".nan"), "payload", "finite", 2),
    ("payload .inf", BE.replace("400 lb", ".inf"), "payload", "finite", 2),
    ("payload huge int", BE.replace("400 lb", "1" + "0" * 400), "payload", "finite", 2),
    ("battery 1e308 lb", BE.replace("500 lb", "1e308 lb"), "design.battery_mass", "(0 kg, 100000 kg]", 3),
    ("override 1e308", BE + "overrides: {rho: 1e308 kg/m^3}\n", "overrides.rho", "(0 kg/m^3, 1225 kg/m^3]", 5),
    ("constraint inf", BE + "constraints: ['hover_endurance >= 1e400 min']\n", "constraints[0]", "finite", 5),
    ("constraint 1e300", BE + "constraints: ['range >= 1e300 mi']\n", "constraints[0]", "[-1e+07 m, 1e+07 m]", 5),
    ("cruise 1e308 km", BE + "mission: [{cruise: 1e308 km}]\n", "mission[0].cruise.distance", "1e+07 m]", 5),
    ("payload change 1e308", BE + "mission: [{cruise: 1 km}, {payload_change: 1e308 lb}]\n",
     "mission[1].payload_change", "100000 kg]", 5),
    ("multistart huge", BE + "solver: {multistart: 100000000}\n", "solver.multistart", "[1, 1000]", 5),
]
NON_POSITIVE = [
    ("payload 0", BE.replace("400 lb", "0 lb"), "payload", "(0 kg, 100000 kg]", 2),
    ("payload negative", BE.replace("400 lb", "-5 lb"), "payload", "must not be negative", 2),
    ("sweep payload negative", BE + "sweep: {payload: [-100 lb, 100 lb]}\n", "sweep.payload[0]",
     "must not be negative", 5),
    ("sweep payload from 0", BE + "sweep: {payload: {from: 0 lb, to: 100 lb, points: 3}}\n", "sweep.payload.from",
     "(0 kg", 5),
    ("off-design payload negative", BE + "mission: [{cruise: max}]\noff_design: [{mission: [{cruise: max}], "
     "payload: -10 lb}]\n", "off_design[0].payload", "[0 kg, 100000 kg]", 6),
    ("off-design sweep negative", BE + "mission: [{cruise: max}]\noff_design:\n  - mission: [{cruise: max}]\n"
     "    sweep: {payload: [-1 lb, 10 lb]}\n", "off_design[0].sweep.payload[0]", "must not be negative", 8),
    ("rho 0", BE + "overrides: {rho: 0}\n", "overrides.rho", "(0 kg/m^3", 5),
    ("cell capacity 0 mAh", BE + "overrides: {cell_capacity: 0 mAh}\n", "overrides.cell_capacity", "(0 C", 5),
    ("cell mass negative", BE + "overrides: {cell_mass: -1 g}\n", "overrides.cell_mass", "must not be negative", 5),
    ("fuel density 0", IC + "overrides: {fuel_density: 0 kg/m^3}\n", "overrides.fuel_density", "(0 kg/m^3", 5),
    ("battery mass 0", BE.replace("500 lb", "0 lb"), "design.battery_mass", "(0 kg", 3),
    ("hover 0 min", BE + "mission: [{hover: 0 min}]\n", "mission[0].hover", "(0 s", 5),
    ("cruise negative", BE + "mission: [{cruise: -1 km}]\n", "mission[0].cruise.distance", "must not be negative",
     5),
    ("cruise speed 0", BE + "mission: [{cruise: {distance: 1 km, speed: 0 kt}}]\n", "mission[0].cruise.speed",
     "(0 m/s", 5),
]
FRACTIONS = [
    ("structural fraction 1.5", BE + "overrides: {structural_fraction: 1.5}\n", "overrides.structural_fraction",
     "(0, 1)", 5),
    ("structural fraction 1", BE + "overrides: {structural_fraction: 1}\n", "overrides.structural_fraction",
     "(0, 1)", 5),
    ("esc efficiency 0", BE + "overrides: {esc_efficiency: 0}\n", "overrides.esc_efficiency", "(0, 1]", 5),
    ("gear efficiency 1.01", BE + "overrides: {gear_efficiency: 1.01}\n", "overrides.gear_efficiency", "(0, 1]", 5),
    ("throttle 1.2", IC + "overrides: {throttle_hover: 1.2}\n", "overrides.throttle_hover", "(0, 1]", 5),
    ("battery power fraction 1.5", SH.replace("gear_ratio_II: 0.3", "gear_ratio_II: 0.3, battery_power_fraction: "
                                              "1.5"), "design.battery_power_fraction", "[0, 1)", 3),
    ("battery power fraction sweep to 1", SH + "sweep: {battery_power_fraction: {from: 0, to: 1, points: 5}}\n",
     "sweep.battery_power_fraction.to", "[0, 1)", 5),
    ("off-design fuel fraction", SH + "mission: [{cruise: max}]\noff_design: [{mission: [{cruise: max}], "
     "fuel_fraction: 1.5}]\n", "off_design[0].fuel_fraction", "(0, 1]", 6),
    ("off-design fuel fraction text", SH + "mission: [{cruise: max}]\noff_design:\n  - mission: [{cruise: max}]\n"
     "    sweep: {fuel_fraction: [half]}\n", "off_design[0].sweep.fuel_fraction[0]", "cannot read", 8),
    ("reserve 1", BE + "mission: [{cruise: max}, {reserve: 1.0}]\n", "mission[1].reserve.energy_fraction",
     "[0, 1)", 5),
]
BOUNDS = [
    ("fixed ratio 3.5", BE.replace("gear_ratio: 0.2", "gear_ratio: 3.5"), "design.gear_ratio", "(0, 2]", 3),
    ("swept ratio 3.5", BE + "sweep: {gear_ratio: [0.5, 3.5]}\n", "sweep.gear_ratio[1]", "(0, 2]", 5),
    ("ratio bound 3.5", BE.replace("gear_ratio: 0.2", "gear_ratio: {max: 3.5}"), "design.gear_ratio.max", "(0, 2]",
     3),
    ("battery max 1e6 kg", BE.replace("500 lb", "{max: 1e6 kg}"), "design.battery_mass.max", "100000 kg]", 3),
    ("swept stage ratio", SH + "sweep: {gear_ratio_I: {from: 1, to: 2.5, points: 4}}\n", "sweep.gear_ratio_I.to",
     "(0, 2]", 5),
    ("swept parameter out of range", BE + "sweep: {esc_efficiency: [0.9, 1.2]}\n", "sweep.esc_efficiency[1]",
     "(0, 1]", 5),
    ("stage ratio min above max", IC + "overrides: {stage_ratio_min: 3.0}\n", "overrides.stage_ratio_min",
     "below stage_ratio_max", 5),
]
MISSIONS = [
    ("only a payload change", BE + "mission: [{payload_change: -100 lb}]\n", "mission", "no flight segment", 5),
    ("only a reserve", BE + "mission: [{reserve: 0.1}]\n", "mission", "no flight segment", 5),
    ("drops more than carried", BE + "mission: [{cruise: 10 km}, {payload_change: -500 lb}]\n",
     "mission[1].payload_change", "more payload than is on board", 5),
    ("drops more than the mission payload", BE + MISSION + "mission_payload: 100 lb\n",
     "mission[1].payload_change", "more payload than is on board", 5),
    ("drops more in a payload sweep", BE + MISSION + "sweep: {payload: [100 lb, 400 lb]}\n",
     "mission[1].payload_change", "more payload than is on board", 5),
    ("off-design drops more", BE + MISSION + "off_design: [{mission: [{cruise: radius}, {payload_change: -300 lb},"
     " {cruise: radius}], payload: 100 lb, objective: radius}]\n", "off_design[0].mission[1].payload_change",
     "more payload than is on board", 7),
]
DUPLICATES = [
    ("top-level key twice", BE + "payload: 100 lb\n", "payload", "lines 2 and 5", 5),
    ("nested key twice", BE.replace("gear_ratio: 0.2", "gear_ratio: 0.2, battery_mass: 600 lb"),
     "design.battery_mass", "duplicate key", 3),
    ("key twice in a block mapping", BE + "overrides:\n  rho: 1.2\n  g: 9.8\n  rho: 1.1\n", "overrides.rho",
     "lines 6 and 8", 8),
]
SIZES = [
    ("10^7 points", BE + "sweep: {payload: {from: 1 lb, to: 400 lb, points: 10000000}}\n", "sweep.payload.points",
     "--allow-large-sweep", 5),
    ("factorial 10^6", BE + "sweep:\n  payload: {from: 1 lb, to: 400 lb, points: 1000}\n"
     "  battery_mass: {from: 100 lb, to: 900 lb, points: 1000}\n", "sweep", "1000 x 1000 = 1000000 points", 5),
    ("pareto points", BE + "pareto: {versus: hover_endurance, points: 200001}\n", "pareto.points",
     "--allow-large-sweep", 5),
    ("off-design sweep points", BE + "mission: [{cruise: max}]\noff_design:\n  - mission: [{cruise: max}]\n"
     "    sweep: {payload: {from: 0 lb, to: 1 lb, points: 1000000}}\n", "off_design[0].sweep.payload.points",
     "--allow-large-sweep", 8),
    ("sweep points 1", BE + "sweep: {payload: {from: 1 lb, to: 400 lb, points: 1}}\n", "sweep.payload.points",
     "[2, 100000]", 5),
]
# quantities a variant takes out of the NLP (the campaign's last crash: a KeyError in the build)
VARIANT_QUANTITIES = [
    ("per-node speeds, cruise_speed constraint", IC + "constraints: [gross_mass <= 2900 lb, cruise_speed >= 16 m/s]\n"
     "variants: {cruise_speed_schedule: per_node}\n", "constraints[1]",
     "cruise_speed is not available with variants.cruise_speed_schedule: per_node", 5),
    ("per-node speeds, fixed cruise_speed", IC.replace("{fuel_mass: 15 lb}", "{fuel_mass: 15 lb, cruise_speed: 40 kt}")
     + "variants: {cruise_speed_schedule: per_node}\n", "design.cruise_speed", "a fixed cruise_speed is not", 3),
]
# a dimensional quantity without a unit (issue 15: `cruise: 20` was 20 m, `hover: 5` 5 s, `payload: 300` 661 lb)
NEEDS_UNIT = [
    ("bare cruise", BE + "mission: [{cruise: 20}]\nobjective: gross_mass\n", "mission[0].cruise.distance",
     "cruise distance needs a unit, e.g. `20 km` (a length", 5),
    ("bare hover", BE + "mission: [{hover: 5}, {cruise: 10 km}]\nobjective: gross_mass\n", "mission[0].hover",
     "hover duration needs a unit, e.g. `5 min` (a time", 5),
    ("bare payload", BE.replace("400 lb", "300"), "payload", "payload mass needs a unit, e.g. `300 lb` (a mass", 2),
    ("bare design mass", BE.replace("500 lb", "500"), "design.battery_mass", "battery mass needs a unit, e.g. `500 lb`",
     3),
    ("bare override", BE + "overrides: {tip_speed_hover: 600}\n", "overrides.tip_speed_hover",
     "needs a unit, e.g. `600 ft/s` (a speed", 5),
    ("bare fit-unit override", BE + "overrides: {esc_mass_offset: 5.7}\n", "overrides.esc_mass_offset",
     "needs a unit, e.g. `5.7 g` (a mass", 5),
    ("bare constraint bound", BE + "constraints: ['range >= 500']\n", "constraints[0]",
     "range needs a unit, e.g. `500 km` (a length", 5),
    ("bare swept payload", BE + "sweep: {payload: [300]}\n", "sweep.payload[0]", "needs a unit, e.g. `300 lb`", 5),
    ("bare reserve time", BE + "mission: [{cruise: 10 km}, {reserve: {time: 20}}]\nobjective: gross_mass\n",
     "mission[1].reserve.time", "needs a unit, e.g. `20 min`", 5),
]
CORPUS = NEEDS_UNIT + NUMBERS + NON_POSITIVE + FRACTIONS + BOUNDS + MISSIONS + DUPLICATES + SIZES + VARIANT_QUANTITIES


def write(folder: Path, text: str | bytes, name: str = "p.yaml") -> Path:
    p = folder / name
    p.write_bytes(text if isinstance(text, bytes) else text.encode())
    return p


def run_cli(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
            argv: list[str]) -> str:
    """Run the CLI in an empty folder; assert exit 2, one line on stderr, nothing written; return stderr."""
    monkeypatch.chdir(tmp_path)
    before = set(os.listdir(tmp_path))
    assert main(argv) == 2
    out = capsys.readouterr()
    assert out.err.startswith("error: ") and out.err.count("\n") == 1, out.err
    assert "Traceback" not in out.err and out.out == ""
    assert set(os.listdir(tmp_path)) == before  # neither out/<stem> nor --output was created
    return out.err


@pytest.mark.parametrize("label,text,key,msg,line", CORPUS, ids=[c[0] for c in CORPUS])
def test_bad_file_exit_2_names_key_and_line(tmp_path, monkeypatch, capsys, label, text, key, msg, line):
    p = write(tmp_path, text)
    err = run_cli(tmp_path, monkeypatch, capsys, ["solve", str(p), "--output", str(tmp_path / "never")])
    assert str(p) in err and f": {key}: " in err and msg in err, err
    if line is not None:
        assert f", line {line}: " in err, err
    with pytest.raises(ProblemError) as e:  # the API raises the same error
        load_problem(p)
    assert e.value.key == key and e.value.line == line


def test_sweep_outside_bounds_is_refused_like_the_fixed_value(tmp_path):
    messages = []
    for text in (BE.replace("gear_ratio: 0.2", "gear_ratio: 2.5"), BE + "sweep: {gear_ratio: [2.5]}\n",
                 BE.replace("0.2}", "0.2}\nsweep: {payload: [100 lb]}")):
        try:
            load_problem(write(tmp_path, text))
            messages.append(None)
        except ProblemError as e:
            messages.append(str(e).split(": ", 2)[-1])
    assert messages[0] is not None and messages[0] == messages[1]  # same rule, same words
    assert messages[2] is None


def _alias_bomb() -> str:
    text, prev = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n', "a"
    for c in "bcdefghi":
        text += f"{c}: &{c} [" + ", ".join([f"*{prev}"] * 9) + "]\n"
        prev = c
    return text


ATTACKS = [
    ("alias bomb", _alias_bomb() + BE, "aliases expand"),
    ("too many aliases", "x: &x 1\ny: [" + ", ".join(["*x"] * 150) + "]\n" + BE, "more than 100 aliases"),
    ("recursive alias", BE + "name: &n [*n]\n", "recursive alias"),
    ("10 000-deep flow nesting", BE + "name: " + "[" * 10000 + "]" * 10000 + "\n", "nested deeper than 50"),
    ("100 000-deep flow nesting", BE + "name: " + "{a: " * 60000 + "}" * 60000 + "\n", "larger than 256 KiB"),
    ("deep block nesting", BE + "variants:\n" + "".join(" " * (i + 1) + f"k{i}:\n" for i in range(120)),
     "nested deeper than 50"),
    ("many nodes", BE + "constraints:\n" + "- a\n" * 20000, "more than 10000 YAML nodes"),
    ("huge file", BE + "# " + "x" * (limits.MAX_FILE_BYTES + 10) + "\n", "larger than 256 KiB"),
    ("binary", bytes(range(256)) * 8, "not a text file"),
    ("NUL byte", b"architecture: battery_electric\npayload: 1\x00\n", "NUL"),
    ("latin-1", "name: café\n".encode("latin-1") + BE.encode(), "not UTF-8"),
    ("two documents", BE + "---\n" + BE, "malformed YAML"),
]


@pytest.mark.parametrize("label,text,msg", ATTACKS, ids=[a[0] for a in ATTACKS])
def test_yaml_resource_attacks_refused(tmp_path, monkeypatch, capsys, label, text, msg):
    """Each attack is refused with its message; the call returns (an unbounded alias expansion or a quadratic
    reader would not within the hang guard). The one-second target is a benchmark figure
    (benchmarks/run.py), not a timed assertion."""
    p = write(tmp_path, text)
    t0 = time.perf_counter()
    err = run_cli(tmp_path, monkeypatch, capsys, ["solve", str(p)])
    assert time.perf_counter() - t0 < 30.0, f"{label} took {time.perf_counter() - t0:.2f} s (hang guard)"
    assert str(p) in err and msg in err, err


FLAGS = [
    (["pareto", QUICKSTART, "--points", "0"], "--points"),
    (["pareto", QUICKSTART, "--points", "-3"], "--points"),
    (["pareto", QUICKSTART, "--points", "2"], "--points"),
    (["pareto", QUICKSTART, "--points", "many"], "--points"),
    (["pareto", QUICKSTART, "--points", "1000000"], "--allow-large-sweep"),
    (["pareto", QUICKSTART, "--versus", "happiness"], "--versus"),
    (["pareto", QUICKSTART, "--versus", "payload,range"], "--versus"),
    (["pareto", QUICKSTART, "--workers", "0"], "--workers"),
    (["sweep", QUICKSTART, "--set", "payload="], "payload: no values"),
    (["sweep", QUICKSTART, "--set", "payload=,,"], "payload: no values"),
    (["sweep", QUICKSTART, "--set", "=1,2"], "name before '='"),
    (["sweep", QUICKSTART, "--set", "payload"], "NAME=a,b,c"),
    (["sweep", QUICKSTART, "--set", "payload=-100lb,100lb"], "payload[0]: must not be negative"),
    (["sweep", QUICKSTART, "--set", "payload=1e308lb"], "payload[0]: must be in (0 kg, 100000 kg]"),
    (["sweep", QUICKSTART, "--set", "gear_ratio=0.5:3:5"], "gear_ratio.to: must be in (0, 2]"),
    (["sweep", QUICKSTART, "--set", "rho=0"], "rho[0]: must be in (0 kg/m^3"),
    (["sweep", QUICKSTART, "--set", "payload=300,400"], "payload[0]: payload mass needs a unit, e.g. `300 lb`"),
    (["sweep", QUICKSTART, "--set", "tip_speed_hover=500:600:3"], "tip speed hover needs a unit, e.g. `500 ft/s`"),
    (["sweep", QUICKSTART, "--set", "structural_fraction=0.2,1.5"], "structural_fraction[1]: must be in (0, 1)"),
    (["sweep", QUICKSTART, "--set", "payload=1lb:2lb:1"], "payload.points"),
    (["sweep", QUICKSTART, "--set", "payload=1lb:2lb:2.5"], "payload.points"),
    (["sweep", QUICKSTART, "--set", "payload=1lb:400lb:1000000"], "--allow-large-sweep"),
    (["sweep", QUICKSTART, "--set", "payload=1lb,2lb", "--set", "payload=3lb"], "given twice"),
    (["sweep", QUICKSTART, "--set", "warp=1"], "cannot sweep 'warp'"),
    (["sweep", QUICKSTART], "the file has no sweep"),
    (["sensitivity", QUICKSTART, "--top", "0"], "--top"),
    (["sensitivity", QUICKSTART, "--top", "-2"], "--top"),
    (["solve", QUICKSTART, "--workers", "-1"], "--workers"),
    (["solve", QUICKSTART, "--format", "gif"], "--format"),
    (["solve", QUICKSTART, "--format", ","], "--format"),
    (["solve", QUICKSTART, "--output", ""], "--output"),
    (["solve", QUICKSTART, "--units", "furlongs"], "--units"),
    (["solve", QUICKSTART, "--scheduler", " "], "--scheduler"),
    (["solve", QUICKSTART, "--no-such-flag"], "unrecognized arguments"),
    (["transmission", "--ratio", "0"], "--ratio"),
    (["transmission", "--ratio", "-1"], "--ratio"),
    (["transmission", "--ratio", "nan"], "--ratio"),
    (["transmission", "--ratio", "100"], "--ratio: must be in [0.008, 8]"),
    (["transmission", "--ratio", "0.01", "--layout", "X"], "--ratio: must be in [0.04, 4]"),
    (["transmission", "--ratio", "0.2", "--power", "0 hp"], "--power"),
    (["transmission", "--ratio", "0.2", "--power", "1e400 hp"], "--power"),
    (["transmission", "--ratio", "0.2", "--speed", "-5000 RPM"], "--speed"),
    (["transmission", "--ratio", "0.2", "--speed", "5000 lb"], "--speed"),
    (["match", "--ratio", "3"], "--ratio"),
    (["match", "--ratio", "0"], "--ratio"),
    (["match", "--ratio", "1", "--throttle", "1.5"], "--throttle"),
    (["match", "--ratio", "1", "--throttle", "0"], "--throttle"),
    (["match", "--ratio", "1", "--stage-efficiency", "-0.5"], "--stage-efficiency"),
    (["match", "--ratio", "1", "--power", "-100 hp"], "--power"),
    (["validate", "--problems", "no_such_folder"], "--problems"),
    (["plot", "no_such_folder", "--format", "bmp"], "--format"),
]


@pytest.mark.parametrize("argv,msg", FLAGS, ids=[" ".join(a[:1] + a[2:] if len(a) > 1 else a) for a, _ in FLAGS])
def test_bad_flag_exit_2_one_line_nothing_written(tmp_path, monkeypatch, capsys, argv, msg):
    argv = [*argv, "--output", str(tmp_path / "never")] if argv[0] in ("solve", "sweep", "pareto",
                                                                         "sensitivity") else argv
    err = run_cli(tmp_path, monkeypatch, capsys, argv)
    assert msg in err, err


def test_large_sweep_loads_when_confirmed(tmp_path):
    p = write(tmp_path, BE + "sweep:\n  payload: {from: 1 lb, to: 400 lb, points: 400}\n"
              "  battery_mass: {from: 100 lb, to: 900 lb, points: 400}\n")
    with pytest.raises(ProblemError, match="400 x 400 = 160000 points"):
        load_problem(p)
    prob = load_problem(p, allow_large_sweep=True)
    assert len(prob.sweep["payload"]) == len(prob.sweep["battery_mass"]) == 400


VALID = [
    ("tiny payload", BE.replace("400 lb", "1 g")),
    ("payload at the cap", BE.replace("400 lb", f"{limits.cap('mass'):g} kg")),
    ("ratio at the gear-model limit", BE.replace("gear_ratio: 0.2", "gear_ratio: 2.0")),
    ("ratio below the default box", BE.replace("gear_ratio: 0.2", "gear_ratio: {min: 0.05, max: 1.0}")),
    ("drop exactly the payload", BE + MISSION),
    ("pick up, then drop more than at takeoff", BE + "mission: [{cruise: 1 km}, {payload_change: 100 lb}, "
     "{cruise: 1 km}, {payload_change: -500 lb}, {cruise: 1 km}]\nobjective: gross_mass\n"),
    ("off-design payload 0 with drop_all", BE + "mission: [{cruise: max}]\noff_design:\n  - mission: [{cruise: "
     "radius}, {payload_change: drop_all}, {cruise: radius}]\n    objective: radius\n    sweep: {payload: "
     "{from: 0 lb, to: 400 lb, points: 3}}\n"),
    ("mission payload 0 (ferry)", BE + "mission: [{cruise: max}]\nmission_payload: 0 lb\n"),
    ("fraction just below 1", SH.replace("gear_ratio_II: 0.3", "gear_ratio_II: 0.3, battery_power_fraction: 0.99")),
    ("hover time fixed above the default box", SH.replace("gear_ratio_II: 0.3", "gear_ratio_II: 0.3, hover_time: "
                                                           "6 min")),
    ("lossless copper, offsets 0", BE + "overrides: {motor_copper_coeff: 0, esc_mass_offset: 0 g}\n"),
    ("negative fit coefficient", BE + "overrides: {rotor_mass_p2: -0.6 g/in}\n"),
    ("anchors and aliases", BE + "mission: [&seg {cruise: 1 km}, *seg]\nobjective: gross_mass\n"),
    ("sweep exactly at the cap", BE + f"sweep: {{payload: {{from: 1 lb, to: 400 lb, points: "
     f"{limits.MAX_SWEEP_POINTS}}}}}\n"),
]


@pytest.mark.parametrize("label,text", VALID, ids=[v[0] for v in VALID])
def test_valid_edge_cases_still_load(tmp_path, label, text):
    p = load_problem(write(tmp_path, text))
    assert 0 < p.payload <= limits.cap("mass") and p.branches()


def test_edge_values_are_read_exactly(tmp_path):
    p = load_problem(write(tmp_path, BE.replace("400 lb", "1 g")))
    assert p.payload == pytest.approx(1e-3)
    with pytest.raises(ProblemError, match=r"must be in \(0 kg, 100000 kg\]"):
        load_problem(write(tmp_path, BE.replace("400 lb", f"{limits.cap('mass') * (1 + 1e-9):.12g} kg")))
    p = load_problem(write(tmp_path, BE + MISSION))
    assert p.mission.segments[1].mass_change == pytest.approx(-400 * units.LB)


@pytest.mark.parametrize("name", Parameters.names())
def test_every_report_value_lies_in_its_declared_range(name):
    rng = Parameters.range(name)
    v = getattr(Parameters(), name)
    assert v in rng
    assert math.inf not in rng and math.nan not in rng


def test_console_script_exit_code(tmp_path):
    """The installed ``hybridopt`` script (not ``python -m``) exits 2 on bad input, one line, no traceback."""
    script = shutil.which("hybridopt", path=os.pathsep.join([str(Path(sys.executable).parent),
                                                            os.environ.get("PATH", "")]))
    assert script, "the hybridopt console script is not installed"
    p = write(tmp_path, BE.replace("400 lb", "1e308 lb"))
    r = subprocess.run([script, "solve", str(p)], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert "payload" in r.stderr and "line 2" in r.stderr
    assert sorted(os.listdir(tmp_path)) == ["p.yaml"]


def test_parameter_quantities_are_expressed_in_the_parameters_unit(tmp_path):
    """A fit coefficient is stored in its own unit (esc_mass_offset in g): '6 g' must give 6, not 0.006."""
    p = load_problem(write(tmp_path, BE + "overrides: {esc_mass_offset: 6 g, cell_capacity: 2000 mAh, "
                           "c_rate_max: 20 1/h}\n"))
    assert p.overrides == pytest.approx({"esc_mass_offset": 6.0, "cell_capacity": 2000 * units.MAH,
                                         "c_rate_max": 20.0})


def test_allow_large_sweep_flag_reaches_the_checks(tmp_path):
    """``--allow-large-sweep`` confirms a large ``--set`` sweep and a large file sweep (checked, not solved)."""
    from hybridopt.commands import checks as cli_checks
    from hybridopt.commands.main import _parser

    big = ["sweep", QUICKSTART, "--set", f"payload=1lb:400lb:{limits.MAX_SWEEP_POINTS + 1}"]
    with pytest.raises(ProblemError, match="--allow-large-sweep"):
        cli_checks.load_problems(_parser().parse_args(big))
    (p,) = cli_checks.load_problems(_parser().parse_args([*big, "--allow-large-sweep"]))
    assert len(p.sweep["payload"]) == limits.MAX_SWEEP_POINTS + 1 and p.pareto == {}
    f = write(tmp_path, BE + f"sweep: {{payload: {{from: 1 lb, to: 2 lb, points: {limits.MAX_SWEEP_POINTS + 1}}}}}\n")
    (p,) = cli_checks.load_problems(_parser().parse_args(["solve", str(f), "--allow-large-sweep"]))
    assert len(p.sweep["payload"]) == limits.MAX_SWEEP_POINTS + 1
