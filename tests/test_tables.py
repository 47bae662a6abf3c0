"""Tables to hand on (issue 26): ``summary.csv`` (one row per branch), ``comparison.csv`` (one row per
architecture), units in the headers, the numbers those of the solutions; ``--xlsx`` the same tables in one
workbook, refused with exit 2 where openpyxl is missing."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import pytest

from hybridopt.commands.main import main
from hybridopt.inputs import shipped
from hybridopt.inputs.compare import comparison_from_dict
from hybridopt.inputs.loader import load_problem
from hybridopt.output import report, report_compare
from hybridopt.solvers.orchestrator import solve
from hybridopt.trades.compare import solve_comparison
from hybridopt.util import units

LB, MI = units.LB, units.to_si(1.0, "mi")


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def quick():
    return solve(load_problem(shipped.resolve("quickstart")), speed_sweep=False)


def test_summary_csv_one_row_per_branch_with_units(quick, tmp_path):
    written = report.write_result(quick, tmp_path, plots=False)
    assert tmp_path / "summary.csv" in written
    rows = _rows(tmp_path / "summary.csv")
    assert [r["branch"] for r in rows] == [s.branch for s in quick.solutions]
    best = next(r for r in rows if r["best"] == "yes")
    b = quick.best
    assert best["branch"] == b.branch
    assert float(best["range (max) [mi]"]) == pytest.approx(b.objective / MI, rel=1e-5)
    assert float(best["gross_mass [lb]"]) == pytest.approx(b["gross_mass"] / LB, rel=1e-5)
    # a per-rotor mass as the total on the vehicle, as the printed summary shows it
    assert float(best["rotor_mass_total [lb]"]) == pytest.approx(4 * b["rotor_mass"] / LB, rel=1e-5)
    assert "gear ratio at the lower end of its allowed range" in best["binding limits"]
    import yaml

    doc = yaml.safe_load((tmp_path / "result.yaml").read_text())
    assert next(iter(doc)) == "provenance"
    assert doc["problem_as_solved"]["design"]["gear_ratio"] == {"min": 0.2, "max": 1.0, "initial": 0.25}
    assert doc["problem_as_solved"]["payload"] == f"{400 * LB:.10g} kg"
    si = report.write_result(quick, tmp_path / "si", plots=False, system="si")
    assert "gross_mass [kg]" in _rows(next(p for p in si if p.name == "summary.csv"))[0]


#: a small comparison (two architectures, 10 mi): a second or two
SMALL = {"name": "cmp", "architecture": ["battery_electric", "ic_engine"], "payload": "300 lb",
         "design": {"battery_electric": {"battery_mass": {"min": "50 lb", "max": "3000 lb", "initial": "600 lb"}},
                    "ic_engine": {"fuel_mass": {"min": "1 lb", "max": "200 lb", "initial": "15 lb"}}},
         "branches": {"battery_electric": {"n_rotors": 4, "drive": "geared"}, "ic_engine": {"layout": "X"}},
         "mission": [{"hover": "2 min"}, {"cruise": {"distance": "10 mi", "name": "outbound"}}],
         "objective": "gross_mass"}


def test_comparison_csv_one_row_per_architecture(tmp_path):
    res = solve_comparison(comparison_from_dict(SMALL, source="cmp.yaml"), speed_sweep=False)
    written = report_compare.write_comparison(res, tmp_path, plots=False, system="si")
    rows = _rows(tmp_path / "comparison.csv")
    import yaml

    doc = yaml.safe_load((tmp_path / "result.yaml").read_text())
    assert next(iter(doc)) == "provenance" and doc["provenance"]["hybridopt"]  # at the top of every YAML
    assert tmp_path / "comparison.csv" in written and (tmp_path / "battery_electric" / "summary.csv").exists()
    assert [r["architecture"] for r in rows] == ["battery_electric", "ic_engine"]
    win, margin = res.winner
    assert [r["winner"] for r in rows] == ["yes" if a == win else "" for a in ("battery_electric", "ic_engine")]
    for r in rows:
        b = res.results[r["architecture"]].best
        assert float(r["gross_mass (min) [kg]"]) == pytest.approx(b["gross_mass"], rel=1e-5)
        assert r["verdict"].startswith("limited by") or r["verdict"] == "no limit binding"
    assert float(next(r for r in rows if r["winner"])["margin of the winner [%]"]) == pytest.approx(margin, rel=1e-3)


def test_xlsx_holds_the_same_tables(tmp_path, capsys):
    openpyxl = pytest.importorskip("openpyxl")
    out = tmp_path / "o"
    assert main(["solve", "quickstart", "--output", str(out), "--no-plots", "--xlsx"]) == 0
    assert "tables.xlsx" in capsys.readouterr().out
    book = openpyxl.load_workbook(out / "tables.xlsx")
    assert book.sheetnames == ["about", "summary"]
    sheet = [[c.value for c in row] for row in book["summary"].iter_rows()]
    with open(out / "summary.csv", newline="") as f:
        table = list(csv.reader(f))
    assert sheet[0] == table[0]
    for got, want in zip(sheet[1:], table[1:], strict=True):
        assert [str(g) if isinstance(g, str) else g for g in got] == \
            [float(w) if w.replace(".", "", 1).replace("-", "", 1).replace("e", "", 1).isdigit()
             else (w or None) for w in want]


def test_xlsx_without_openpyxl_is_exit_2_before_solving(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "openpyxl", None)  # import fails as if not installed
    assert main(["solve", "quickstart", "--output", str(tmp_path / "o"), "--xlsx"]) == 2
    assert 'pip install "hybridopt-vtol[xlsx]"' in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_a_front_records_the_objective_sense_and_the_second_quantity_sense_apart():
    """A Pareto study.yaml used to say 'sense: max' (the second quantity's) next to 'objective: gross_mass'."""
    from types import SimpleNamespace

    from hybridopt.output.result_files import study_meta

    p = load_problem(shipped.resolve("lightest_400lb"))
    res = SimpleNamespace(problem=p, rows=[], kind="pareto", names=["range"], branches=[], interrupted=False,
                          wall_time=0.0, meta={"versus": "range", "sense": "max", "anchors": {}})
    meta = study_meta(res)
    assert (meta["objective"], meta["sense"], meta["versus_sense"]) == ("gross_mass", "min", "max")
