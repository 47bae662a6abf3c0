"""``hybridopt plot`` redraws every kind of folder from its files (issue 26): a map (one- and two-axis) read back
to the same cells, a comparison with each architecture's figures and the overlaid payload-range figure."""

from __future__ import annotations

import math

import pytest
from test_figures import _map
from test_tables import SMALL

from hybridopt.commands.main import main
from hybridopt.inputs.compare import comparison_from_dict
from hybridopt.output import redraw, report_compare, result_files
from hybridopt.trades.compare import solve_comparison


@pytest.mark.parametrize(("one_axis", "system"), [(True, "us"), (False, "si")])
def test_a_map_folder_reads_back_and_redraws(tmp_path, one_axis, system):
    res = _map(one_axis)
    report_compare.write_map(res, tmp_path, plots=False, system=system)
    back, sys_ = redraw.map_result(tmp_path)
    assert sys_ == system and back.comparison.architectures == res.comparison.architectures
    assert back.y.flat == one_axis and len(back.rows) == len(res.rows)
    for a, b in zip(res.rows, back.rows, strict=True):
        assert b["x"] == pytest.approx(a["x"], rel=1e-5) and b["winner"] == a["winner"]
        for arch in res.comparison.architectures:
            v, w = a[f"{arch}.objective"], b[f"{arch}.objective"]
            assert (math.isnan(v) and math.isnan(w)) or w == pytest.approx(v, rel=1e-5)
    assert main(["plot", str(tmp_path), "--quiet"]) == 0 and (tmp_path / "map.png").exists()


def test_a_payload_range_csv_reads_back_and_redraws(tmp_path):
    from types import SimpleNamespace

    rows = [{"payload": 45.0 * i, "objective": 5e4 - 1e4 * i, "takeoff_mass": 300.0 + 45 * i,
             "status": "optimal" if i < 3 else "infeasible", "limit": "" if i < 3 else "vertical takeoff infeasible"}
            for i in range(4)]
    case = {"name": "pr", "sweep": {"payload": [r["payload"] for r in rows]}, "objective": "range"}
    result = SimpleNamespace(problem=SimpleNamespace(off_design=[case]), off_design_sweeps={"pr": rows})
    (path,) = result_files.write_payload_range(result, tmp_path, "si")
    back, obj, system = redraw.payload_rows(path)
    assert (obj, system) == ("range", "si") and [r["status"] for r in back] == [r["status"] for r in rows]
    assert [r["payload"] for r in back] == pytest.approx([r["payload"] for r in rows], rel=1e-5)
    assert [r["objective"] for r in back[:3]] == pytest.approx([r["objective"] for r in rows[:3]], rel=1e-5)
    assert redraw._payload_range({"design": tmp_path}, tmp_path, ("png",)) == [tmp_path / "payload_range_pr.png"]


@pytest.mark.slow
def test_a_comparison_folder_redraws_each_architecture_and_the_payload_range(tmp_path):
    data = {**SMALL, "off_design": [{"name": "pr", "mission": [{"cruise": "max"}], "objective": "range",
                                     "sweep": {"payload": ["0 lb", "300 lb"]}}]}
    res = solve_comparison(comparison_from_dict(data, source="cmp.yaml"), speed_sweep=False)
    report_compare.write_comparison(res, tmp_path, plots=False)
    assert not list(tmp_path.rglob("*.png"))
    assert main(["plot", str(tmp_path), "--quiet"]) == 0
    drawn = {str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*.png")}
    assert {"payload_range_pr.png", "battery_electric/mass_breakdown.png", "ic_engine/mission_profile.png",
            "ic_engine/payload_range_pr.png"} <= drawn
    rows, obj, system = redraw.payload_rows(tmp_path / "ic_engine" / "payload_range_pr.csv")
    sweep = res.results["ic_engine"].off_design_sweeps["pr"]
    assert obj == "range" and system == "us"
    assert [r["objective"] for r in rows] == pytest.approx([r["objective"] for r in sweep], rel=1e-5)
