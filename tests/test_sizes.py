"""One size cap for every study grid (sweep, map, Pareto, off-design sweep), from a file or from flags, checked on
the product of the axes before any point is generated, confirmed by the same ``--allow-large-sweep``, with a
memory estimate in the refusal (issue 27)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from hybridopt.commands.main import main
from hybridopt.components import limits
from hybridopt.inputs import sizes
from hybridopt.inputs.checks import Ctx
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import ProblemError

ROOT = Path(__file__).resolve().parents[1]
QUICK = str(ROOT / "problems" / "quickstart.yaml")
MAP = str(ROOT / "problems" / "map_payload_distance.yaml")
BE = "architecture: battery_electric\npayload: 400 lb\ndesign: {battery_mass: 500 lb, gear_ratio: 0.2}\n"
#: the map of issue 27: each axis within the cap, their product 100 times above it
ISSUE_MAP = ["map", MAP, "--x", "payload=100lb:500lb:10000", "--y", "mission.outbound.distance=5mi:60mi:1000"]
CAP = limits.MAX_SWEEP_POINTS


def _refused(tmp_path, monkeypatch, capsys, argv: list[str]) -> str:
    """Exit 2, one line naming the cap and the confirmation, nothing written; the message."""
    monkeypatch.chdir(tmp_path)
    assert main([*argv, "--output", str(tmp_path / "never")]) == 2
    out = capsys.readouterr()
    assert out.err.startswith("error: ") and out.err.count("\n") == 1 and out.out == "", out.err
    assert f"at most {CAP}" in out.err and "--allow-large-sweep" in out.err and "of memory" in out.err, out.err
    assert not (tmp_path / "never").exists() and not (tmp_path / "out").exists()
    return out.err


def test_memory_estimate_is_points_times_the_measured_sizes():
    assert sizes.memory_estimate(10, 1) == 10 * (sizes.BYTES_PER_POINT + sizes.BYTES_PER_ROW)
    assert sizes.memory_estimate(10_000_000, 4) == 10_000_000 * (200 + 4 * 3300)
    assert sizes.refusal([CAP]) is None and sizes.refusal([1, CAP]) is None  # at the cap: accepted
    text = sizes.refusal([10_000, 1_000], 4, "cells")
    assert text.startswith("10000 x 1000 = 10000000 cells; at most 100000 (about 134 GB of memory")
    assert sizes.refusal([CAP + 1]).startswith(f"{CAP + 1} points; at most {CAP} (about 350 MB")


def test_the_issues_map_is_refused_on_the_product(tmp_path, monkeypatch, capsys):
    err = _refused(tmp_path, monkeypatch, capsys, ISSUE_MAP)
    assert MAP in err and "--x --y: 10000 x 1000 = 10000000 cells" in err
    # 1 + the three architectures' one branch each: rows kept per cell
    assert f"about {sizes._bytes_text(sizes.memory_estimate(10_000_000, 4))} of memory" in err


def test_the_issues_map_through_the_command_is_exit_2(tmp_path):
    """The console command (a new process): exit 2, one line, nothing written. Its time (within 1 s on a quiet
    machine) is a figure of benchmarks/refusals.py, not asserted here."""
    r = subprocess.run([sys.executable, "-m", "hybridopt", *ISSUE_MAP, "--output", str(tmp_path / "m")],
                       capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "10000000 cells" in r.stderr, r.stderr
    assert os.listdir(tmp_path) == []


def test_one_map_flag_with_the_files_other_axis_is_checked_on_the_product(tmp_path, monkeypatch, capsys):
    # the file's y axis has 6 points: 20 000 x 6 = 120 000 cells
    err = _refused(tmp_path, monkeypatch, capsys, ["map", MAP, "--x", "payload=100lb:500lb:20000"])
    assert "--x: 20000 x 6 = 120000 cells" in err


def test_a_map_files_grid_is_checked_on_the_product(tmp_path, monkeypatch, capsys):
    text = Path(MAP).read_text().replace("points: 5}", "points: 1000}").replace("points: 6}", "points: 101}")
    p = tmp_path / "m.yaml"
    p.write_text(text)
    err = _refused(tmp_path, monkeypatch, capsys, ["map", str(p)])
    assert ": map: 1000 x 101 = 101000 cells" in err and ", line " not in err.split(": map:")[0][-3:]


def test_allow_large_sweep_confirms_a_large_map_from_flags():
    from hybridopt.inputs import map_axes

    cmp = load_problem(MAP)
    flags = [("x", "payload=100lb:500lb:10000"), ("y", "mission.outbound.distance=5mi:60mi:1000")]
    with pytest.raises(ProblemError, match="10000000 cells"):
        map_axes.axes_from_flags(cmp, MAP, flags)
    axes = map_axes.axes_from_flags(cmp, MAP, flags, allow_large_sweep=True)  # checked, nothing solved
    assert (len(axes["x"].values), len(axes["y"].values)) == (10_000, 1_000)


@pytest.mark.parametrize("argv,where", [
    (["sweep", QUICK, "--set", "payload=100lb:400lb:1000", "--set", "battery_mass=100lb:900lb:1000"],
     "--set: sweep: 1000 x 1000 = 1000000 points"),
    (["sweep", QUICK, "--set", f"payload=100lb:400lb:{CAP + 1}"], "payload.points"),
    (["pareto", QUICK, "--points", str(CAP + 1)], f"--points: {CAP + 1} points; at most"),
], ids=["--set product", "--set one axis", "--points"])
def test_flag_grids_are_refused(tmp_path, monkeypatch, capsys, argv, where):
    err = _refused(tmp_path, monkeypatch, capsys, argv) if "payload.points" not in where else None
    if err is None:  # an axis's own point count: the integer check of the same cap
        monkeypatch.chdir(tmp_path)
        assert main([*argv, "--output", str(tmp_path / "never")]) == 2
        err = capsys.readouterr().err
        assert f"[2, {CAP}]" in err and "--allow-large-sweep" in err
    assert where in err, err


@pytest.mark.parametrize("text,key,shape", [
    (BE + "sweep:\n  payload: {from: 1 lb, to: 400 lb, points: 400}\n"
     "  battery_mass: {from: 100 lb, to: 900 lb, points: 400}\n", "sweep", "400 x 400 = 160000 points"),
    (BE + "mission: [{cruise: max}]\noff_design:\n  - mission: [{cruise: max}]\n    objective: range\n"
     "    sweep:\n      payload: {from: 0 lb, to: 400 lb, points: 1000}\n"
     "      fuel_fraction: {from: 0.1, to: 1, points: 1000}\n", "off_design[0].sweep", "1000 x 1000 = 1000000"),
], ids=["file sweep", "off-design sweep"])
def test_file_grids_are_refused_on_the_product(tmp_path, text, key, shape):
    p = tmp_path / "p.yaml"
    p.write_text(text)
    with pytest.raises(ProblemError) as e:
        load_problem(p)
    assert e.value.key == key and shape in str(e.value) and "of memory" in str(e.value), str(e.value)


def test_a_value_list_axis_above_the_cap_is_refused_before_reading_its_values():
    from hybridopt.inputs.studies import axis

    def never(k, v):
        raise AssertionError("a value was read")

    with pytest.raises(ProblemError, match=f"{CAP + 1} values; at most {CAP}"):
        axis(Ctx("f.yaml", {}, False), "sweep.payload", [1.0] * (CAP + 1), never)
    assert len(axis(Ctx("f.yaml", {}, True), "sweep.payload", [1.0] * (CAP + 1), lambda k, v: v)) == CAP + 1
