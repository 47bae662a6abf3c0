"""Command-line conventions, run through the installed entry point (the venv's ``hybridopt`` script):
``--version``, ``python -m hybridopt``, ``--quiet``, ``--json``, ``hybridopt problems``, solving a shipped
problem by name, one output folder per command with a notice on overwrite, ``plot`` on each, and the
provenance of every result file."""

from __future__ import annotations

import csv
import datetime
import hashlib
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import casadi
import pytest
import yaml

import hybridopt
from hybridopt.inputs import shipped

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = Path(sys.executable).parent / "hybridopt"
SHIPPED = sorted(p.stem for p in (ROOT / "problems").glob("*.yaml"))

SMALL = """\
name: small quad
architecture: battery_electric
payload: 200 lb
design:
  battery_mass: {min: 50 lb, max: 2000 lb, initial: 400 lb}
  gear_ratio: {min: 0.2, max: 1.0, initial: 0.3}
branches: {n_rotors: 4, drive: geared}
objective: range
constraints: [hover_endurance >= 5 min]
"""


def run(*args: str, cwd: Path, module: bool = False) -> subprocess.CompletedProcess[str]:
    cmd = [sys.executable, "-m", "hybridopt", *args] if module else [str(SCRIPT), *args]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module", autouse=True)
def _entry_point_installed():
    assert SCRIPT.is_file(), f"the console script {SCRIPT} is not installed (pip install -e .)"


def test_version_from_one_place(tmp_path):
    from importlib.metadata import version

    r = run("--version", cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.strip() == f"hybridopt {hybridopt.__version__}"
    m = run("--version", cwd=tmp_path, module=True)
    assert m.returncode == 0 and m.stdout == r.stdout  # python -m hybridopt is the same command line
    assert version("hybridopt-vtol") == hybridopt.__version__  # the distribution's version is the package's


def test_problems_lists_every_shipped_file_with_its_name(tmp_path):
    r = run("problems", cwd=tmp_path)
    assert r.returncode == 0 and r.stderr == ""
    lines = r.stdout.splitlines()[1:]
    assert [ln.split()[0] for ln in lines] == SHIPPED
    quick = next(ln for ln in lines if ln.split()[0] == "quickstart")
    assert quick.split(None, 1)[1] == yaml.safe_load((ROOT / "problems/quickstart.yaml").read_text())["name"]
    j = json.loads(run("problems", "--json", cwd=tmp_path).stdout)
    assert [p["name"] for p in j["problems"]] == SHIPPED
    assert all(Path(p["path"]).is_file() and p["description"] for p in j["problems"])


def test_solve_by_shipped_name_json_on_stdout_only(tmp_path):
    r = run("solve", "quickstart", "--json", "--no-plots", cwd=tmp_path)
    assert r.returncode == 0
    doc = json.loads(r.stdout)  # stdout is one JSON document and nothing else
    folder = tmp_path / "out" / "quickstart" / "solve"  # the file's output, then the command
    assert Path(doc["folder"]) == Path("out/quickstart/solve") and (folder / "result.yaml").is_file()
    on_disk = yaml.safe_load((folder / "result.yaml").read_text())
    best = next(b for b in doc["result"]["branches"] if b["branch"] == doc["result"]["best_branch"])
    disk = next(b for b in on_disk["branches"] if b["branch"] == on_disk["best_branch"])
    assert best["values"]["range"] == disk["values"]["range"]
    assert best["values"]["hover_endurance"]["unit"] == "min"  # the run's display units (US by default)
    assert best["values"]["hover_endurance"]["value"] >= 10 * (1 - 1e-6)  # the file's 10 min constraint
    assert doc["result"]["provenance"]["problem_sha256"] == hashlib.sha256(
        (shipped.problems_dir() / "quickstart.yaml").read_bytes()).hexdigest()


def test_an_existing_file_wins_over_a_shipped_name(tmp_path):
    (tmp_path / "quickstart.yaml").write_text(SMALL)
    r = run("solve", "quickstart.yaml", "--quiet", "--no-plots", cwd=tmp_path)
    assert r.returncode == 0
    data = yaml.safe_load((tmp_path / "out/quickstart/solve/result.yaml").read_text())
    assert data["problem"]["name"] == "small quad" and data["problem"]["payload"] == {"value": pytest.approx(200.0),
                                                                                           "unit": "lb"}


def test_unknown_name_suggests_the_shipped_one(tmp_path):
    r = run("solve", "quikstart", cwd=tmp_path)
    assert r.returncode == 2 and "did you mean 'quickstart'?" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "out").exists()


def test_quiet_prints_nothing_but_errors(tmp_path):
    p = tmp_path / "small.yaml"
    p.write_text(SMALL)
    ok = run("solve", str(p), "--quiet", cwd=tmp_path)
    assert (ok.returncode, ok.stdout, ok.stderr) == (0, "", "")
    assert (tmp_path / "out/small/solve/result.yaml").is_file()
    again = run("solve", str(p), "--quiet", cwd=tmp_path)  # the overwrite notice is not an error either
    assert (again.returncode, again.stdout, again.stderr) == (0, "", "")
    bad = tmp_path / "bad.yaml"
    bad.write_text(SMALL.replace("objective: range", "objectve: range"))
    err = run("solve", str(bad), "--quiet", cwd=tmp_path)
    assert err.returncode == 2 and err.stdout == "" and err.stderr.count("\n") == 1
    assert "did you mean 'objective'?" in err.stderr


def test_one_folder_per_command_overwrite_notice_and_plot(tmp_path):
    p = tmp_path / "small.yaml"
    p.write_text(SMALL)
    out = tmp_path / "out" / "small"
    assert run("solve", str(p), cwd=tmp_path).returncode == 0
    sw = run("sweep", str(p), "--set", "payload=100lb,200lb", "--workers", "1", cwd=tmp_path)
    assert sw.returncode == 0 and "overwriting" not in sw.stderr
    se = run("sensitivity", str(p), "--json", cwd=tmp_path)
    assert se.returncode == 0
    sens = json.loads(se.stdout)
    assert sens["rows"][0]["name"] and sens["sensitivity"]["branch"] == "N_r=4, geared"
    for kind, files in {"solve": ["result.yaml", "mass_breakdown.png"], "sweep": ["study.yaml", "sweep.csv"],
                        "sensitivity": ["sensitivity.csv", "sensitivity.yaml", "sensitivity.png"]}.items():
        assert all((out / kind / f).is_file() for f in files), kind
    rerun = run("solve", str(p), cwd=tmp_path)
    assert rerun.returncode == 0 and f"note: {Path('out/small/solve')} holds an earlier result" in rerun.stderr
    for png in (out / "solve/mass_breakdown.png", out / "sweep/sweep.png", out / "sensitivity/sensitivity.png"):
        png.unlink()
    assert run("plot", str(out / "sensitivity"), cwd=tmp_path).returncode == 0
    assert (out / "sensitivity/sensitivity.png").is_file()
    everything = run("plot", str(out), "--json", cwd=tmp_path)  # a folder of result folders: each redrawn
    assert everything.returncode == 0
    assert sorted(Path(f).name for f in json.loads(everything.stdout)["folders"]) == ["sensitivity", "solve",
                                                                                       "sweep"]
    assert (out / "solve/mass_breakdown.png").is_file() and (out / "sweep/sweep.png").is_file()


def test_pareto_folder_and_json(tmp_path):
    p = tmp_path / "small.yaml"
    p.write_text(SMALL)
    r = run("pareto", str(p), "--versus", "gross_mass", "--points", "4", "--json", "--no-plots", cwd=tmp_path)
    assert r.returncode == 0
    doc = json.loads(r.stdout)
    assert Path(doc["folder"]) == Path("out/small/pareto") and doc["study"]["kind"] == "pareto"
    best = doc["best"]["N_r=4, geared"]
    with open(tmp_path / "out/small/pareto/pareto.csv", newline="") as f:
        objective = [float(r["objective [mi]"]) for r in csv.DictReader(f)
                     if r["status"] in ("optimal", "acceptable")]
    # the best feasible point of the CSV (in the display unit of its header; the JSON rows are SI)
    assert best["objective"] / 1609.344 == pytest.approx(max(objective), rel=1e-9)


def test_provenance_in_every_result_file(tmp_path):
    p = tmp_path / "small.yaml"
    p.write_text(SMALL)
    assert run("solve", str(p), "--quiet", "--no-plots", cwd=tmp_path).returncode == 0
    assert run("sweep", str(p), "--set", "payload=100lb,200lb", "--quiet", "--no-plots", cwd=tmp_path).returncode == 0
    assert run("sensitivity", str(p), "--quiet", "--no-plots", cwd=tmp_path).returncode == 0
    sha = hashlib.sha256(p.read_bytes()).hexdigest()
    commit = None
    if shutil.which("git") and (ROOT / ".git").exists():
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
    # the package the commands ran (from tmp_path, as above): this clone's (an editable install) or an installed
    # copy (`pip install .`, the README's commands), which belongs to no clone and names no commit
    ran = subprocess.run([sys.executable, "-c", "import hybridopt; print(hybridopt.__file__)"], cwd=tmp_path,
                         capture_output=True, text=True, check=True).stdout.strip()
    from_clone = Path(ran).resolve().parents[1] == ROOT.resolve()
    for f in ("solve/result.yaml", "sweep/study.yaml", "sensitivity/sensitivity.yaml"):
        prov = yaml.safe_load((tmp_path / "out/small" / f).read_text())["provenance"]
        assert prov["hybridopt"] == hybridopt.__version__ and prov["casadi"] == casadi.__version__, f
        assert re.fullmatch(r"3\.\d+\.\d+", prov["ipopt"]), prov["ipopt"]
        assert prov["python"] == ".".join(map(str, sys.version_info[:3]))
        assert prov["problem_sha256"] == sha and Path(prov["problem_file"]).resolve() == p.resolve()
        age = datetime.datetime.now(datetime.UTC) - datetime.datetime.fromisoformat(prov["date_utc"])
        assert datetime.timedelta(0) <= age < datetime.timedelta(minutes=10)
        if commit and from_clone:  # run from this clone: its commit (+dirty with uncommitted changes)
            assert prov["git_commit"].split("+")[0] == commit
        elif not from_clone:  # an installed copy: no commit to name
            assert prov["git_commit"] is None


def test_git_commit_started_ahead_is_the_one_asked_afresh():
    """``solve`` starts its git queries before solving (provenance.start_git_commit): the same answer as
    asking when the result is written, and each query is used once."""
    from hybridopt.output import provenance

    provenance.start_git_commit()
    ahead = provenance.git_commit()
    assert provenance._started is provenance._NOT_STARTED
    assert ahead == provenance.git_commit()
    if shutil.which("git") and (ROOT / ".git").exists():
        head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True,
                              text=True).stdout.strip()
        assert ahead is not None and ahead.split("+")[0] == head


def test_validate_refuses_a_folder_without_the_shipped_problems(tmp_path):
    (tmp_path / "probs").mkdir()
    (tmp_path / "probs" / "quickstart.yaml").write_text(SMALL)
    r = run("validate", "--problems", str(tmp_path / "probs"), "--output", str(tmp_path / "v"), cwd=tmp_path)
    assert r.returncode == 2 and "missing the shipped problem file(s)" in r.stderr
    assert "fig11_12_direct_drive" in r.stderr
    assert not (tmp_path / "v").exists()  # nothing written


def test_shipped_folder_in_a_clone_is_problems():
    assert shipped.problems_dir().resolve() == (ROOT / "problems").resolve()
    assert shipped.names() == SHIPPED
    assert shipped.resolve("quickstart") == shipped.problems_dir() / "quickstart.yaml"
    assert shipped.resolve("no/such/quickstart") == Path("no/such/quickstart")


def test_the_readme_quick_start_numbers():
    """The numbers the README quotes for the two questions (its own solves, rounded as printed there)."""
    from hybridopt.inputs.loader import load_problem
    from hybridopt.solvers.orchestrator import solve
    from hybridopt.util import units

    rng = solve(load_problem(ROOT / "problems" / "quickstart.yaml")).best  # the report's question: max range
    assert rng.values["gross_mass"] / units.LB == pytest.approx(4224, rel=5e-4)
    assert rng.values["battery_mass"] / units.LB == pytest.approx(2279, rel=5e-4)
    assert rng.values["rotor_diameter"] / units.FT == pytest.approx(14.7, abs=0.05)
    assert rng.values["range"] / units.MILE == pytest.approx(63.0, abs=0.05)
    res = solve(load_problem(ROOT / "problems" / "lightest_400lb.yaml"))  # a user's question: min gross mass
    light = {s.branch: s for s in res.solutions}
    geared, direct = light["N_r=4, geared"], light["N_r=4, direct drive"]
    assert res.best is geared
    assert geared.values["gross_mass"] / units.LB == pytest.approx(872, abs=0.5)
    assert geared.values["battery_mass"] / units.LB == pytest.approx(228, abs=0.5)
    assert geared.values["rotor_diameter"] / units.FT == pytest.approx(6.7, abs=0.05)
    assert geared.values["gear_ratio"] == pytest.approx(0.31, abs=0.005)
    assert direct.values["gross_mass"] / units.LB == pytest.approx(901, abs=0.5)
    v = geared.values["mission.1.cruise.speed"]
    assert v / units.KNOT == pytest.approx(69, abs=0.5)
    # the mission as posed: 2 min hovers, and the cruise time is its 15 mi at the optimum speed (closed form)
    assert geared.values["mission.0.hover.time"] == pytest.approx(120, rel=1e-9)
    assert geared.values["mission.1.cruise.time"] == pytest.approx(15 * units.MILE / v, rel=1e-6)
