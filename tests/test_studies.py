"""Trade studies (issue 7): Pareto fronts, sweeps in parallel and on Dask, progress, Ctrl-C, CLI commands."""

from __future__ import annotations

import io
import math
from dataclasses import replace
from pathlib import Path

import pytest
import yaml

from hybridopt.commands.main import main
from hybridopt.inputs.loader import load_problem
from hybridopt.optimizer.nlp import Solver
from hybridopt.solvers.orchestrator import solve_branch
from hybridopt.trades import studies
from hybridopt.util import units

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "problems" / "quickstart.yaml"


@pytest.fixture(scope="module")
def problem():
    return load_problem(QUICK)


@pytest.fixture(scope="module")
def front_endurance(problem):
    return studies.pareto(problem, "hover_endurance", points=12)


def test_pareto_points_are_mutually_non_dominated(front_endurance):
    for br in front_endurance.branches:
        pts = [(r["objective"], r["hover_endurance"]) for r in studies.front(front_endurance, br)]
        assert len(pts) >= 10
        for a in pts:  # no point is at least as good in both and better in one (tolerance 1e-9 relative)
            assert not any(b[0] >= a[0] * (1 + 1e-9) and b[1] >= a[1] * (1 - 1e-12) for b in pts if b is not a)
        # along the front one objective is traded for the other
        objs = [p[0] for p in pts]
        assert max(objs) > min(objs)


def test_pareto_points_match_single_solves(problem, front_endurance):
    """A front point equals a fresh solve with the same epsilon as an ordinary constraint (1e-6: IPOPT tol)."""
    rows = [r for r in front_endurance.rows if r["branch"] == "N_r=4, geared"]
    for r in rows[1::4]:
        eps = r["epsilon.hover_endurance"]
        p = replace(problem, constraints=(*problem.constraints, ("hover_endurance", ">=", eps)))
        single = solve_branch(p, next(b for b in p.branches() if b.name == r["branch"]))
        assert single.success
        assert single.objective == pytest.approx(r["objective"], rel=1e-6)
        assert r["hover_endurance"] >= eps * (1 - 1e-8)


def test_pareto_versus_payload_matches_single_solves(problem):
    res = studies.pareto(problem, "payload", points=5, limits=(100 * units.LB, 500 * units.LB))
    for r in res.rows[:5]:
        p = replace(problem, payload=r["payload"])
        single = solve_branch(p, p.branches()[0])
        assert single.objective == pytest.approx(r["objective"], rel=1e-7)
    assert all(not r["dominated"] for r in res.rows)  # range falls with payload: every point on the front


def test_parallel_sweep_equals_serial(problem):
    p = replace(problem, sweep={"payload": [100 * units.LB, 250 * units.LB, 400 * units.LB],
                                "battery_mass": [300 * units.LB, 600 * units.LB, 900 * units.LB]})
    serial = studies.run_sweep(p, workers=1)
    parallel = studies.run_sweep(p, workers=2)
    assert len(serial.rows) == len(parallel.rows) == 18
    for a, b in zip(serial.rows, parallel.rows, strict=True):
        assert a["status"] == b["status"] and a["branch"] == b["branch"]
        assert a["objective"] == pytest.approx(b["objective"], rel=1e-8)  # solver tolerance


def test_dask_local_cluster_equals_serial(problem):
    distributed = pytest.importorskip("distributed")
    p = replace(problem, sweep={"battery_mass": [400 * units.LB, 800 * units.LB, 1200 * units.LB, 1600 * units.LB]})
    serial = studies.run_sweep(p, workers=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        remote = studies.run_sweep(p, scheduler=c.scheduler_address, workers=2)
    for a, b in zip(serial.rows, remote.rows, strict=True):
        assert a["objective"] == pytest.approx(b["objective"], rel=1e-8)


def test_progress_is_quiet_off_terminal_and_counts_on_one():
    quiet = io.StringIO()
    p = studies.Progress(10, stream=quiet)
    p.update(3)
    assert quiet.getvalue() == ""

    class Tty(io.StringIO):
        def isatty(self):
            return True

    tty = Tty()
    p = studies.Progress(10, stream=tty)
    p.update(4)
    p.close()
    assert "4/10 points" in tty.getvalue() and "left" in tty.getvalue()


def test_ctrl_c_keeps_points_already_solved(problem, monkeypatch, tmp_path, capsys):
    real = Solver.solve
    calls = {"n": 0}

    def interrupting(self, *a, **k):  # three points: the first one solve, each later one two (its single
        calls["n"] += 1  # solve's first start and the neighbour's warm start, trades/studies.py)
        if calls["n"] > 5:
            raise KeyboardInterrupt
        return real(self, *a, **k)

    p = replace(problem, sweep={"battery_mass": [300 * units.LB * (1 + i) for i in range(6)]})
    monkeypatch.setattr(Solver, "solve", interrupting)
    res = studies.run_sweep(p, workers=1)
    assert res.interrupted and len(res.rows) == 3 and all(r["status"] == "optimal" for r in res.rows)
    calls["n"] = 0
    code = main(["sweep", str(QUICK), "--set", "battery_mass=300lb,600lb,900lb,1200lb,1500lb",
                 "--output", str(tmp_path), "--no-plots", "--workers", "1"])
    assert code == 130 and "INTERRUPTED" in capsys.readouterr().out
    assert len((tmp_path / "sweep.csv").read_text().strip().splitlines()) == 1 + 3


def test_cli_sweep_pareto_sensitivity_plot(tmp_path, capsys):
    s = tmp_path / "s"
    assert main(["sweep", str(QUICK), "--set", "payload=100lb:400lb:3", "--output", str(s), "--workers", "1"]) == 0
    meta = yaml.safe_load((s / "study.yaml").read_text())
    assert meta["kind"] == "sweep" and meta["names"] == ["payload"] and meta["points"] == 6
    assert (s / "sweep.png").exists() and (s / "weights.png").exists()
    p = tmp_path / "p"
    assert main(["pareto", str(QUICK), "--versus", "gross_mass", "--points", "6", "--output", str(p),
                 "--format", "png,pdf"]) == 0
    assert (p / "pareto.pdf").exists() and (p / "pareto.csv").exists()
    (p / "pareto.png").unlink()
    assert main(["plot", str(p)]) == 0 and (p / "pareto.png").exists()
    se = tmp_path / "se"
    assert main(["sensitivity", str(QUICK), "--output", str(se)]) == 0
    out = capsys.readouterr().out
    assert "payload_mass" in out and (se / "sensitivity.png").exists()
    lines = (se / "sensitivity.csv").read_text().splitlines()
    logs = [abs(float(x.split(",")[-1])) for x in lines[1:]]
    assert logs == sorted(logs, reverse=True)  # sorted by |log sensitivity|


def test_cli_bad_study_input(tmp_path, capsys):
    assert main(["sweep", str(QUICK), "--set", "warp=1,2"]) == 2
    assert "cannot sweep 'warp'" in capsys.readouterr().err
    assert main(["pareto", str(QUICK), "--versus", "happiness"]) == 2
    assert "unknown quantity" in capsys.readouterr().err
    assert main(["plot", str(tmp_path)]) == 2


def test_gross_mass_front_trades_range_for_mass(problem):
    res = studies.pareto(problem, "gross_mass", points=8)
    f = sorted(studies.front(res, "N_r=4, geared"), key=lambda r: r["gross_mass"])
    assert all(b["objective"] >= a["objective"] - 1e-6 * a["objective"] for a, b in zip(f, f[1:], strict=False))
    assert not math.isclose(f[0]["gross_mass"], f[-1]["gross_mass"], rel_tol=0.05)


def test_three_objective_front(problem):
    res = studies.pareto(problem, ["hover_endurance", "gross_mass"], points=9)
    f = studies.front(res, "N_r=4, geared")
    assert len(f) >= 3
    for r in f:  # each front point satisfies both epsilon bounds it was solved with
        assert r["hover_endurance"] >= r["epsilon.hover_endurance"] * (1 - 1e-8)
        assert r["gross_mass"] <= r["epsilon.gross_mass"] * (1 + 1e-8)
    # infeasible corners of the epsilon grid are reported as such, not dropped
    assert any(r["status"] == "infeasible" for r in res.rows) or len(f) == len(res.rows) // 2
