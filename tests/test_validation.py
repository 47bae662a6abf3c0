"""`hybridopt validate` regenerates the validation report; its numbers are asserted against the tolerances the
report rows state (validation.json), the verdict logic on hand-made checks, and the closest reading solves."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import pytest

from hybridopt.commands.main import main
from hybridopt.inputs.loader import load_problem
from hybridopt.solvers.orchestrator import solve
from hybridopt.trades.studies import run_sweep
from hybridopt.util import units
from hybridopt.validation.common import CLOSEST, Check, claim, closest, near, verdict

ROOT = Path(__file__).resolve().parents[1]


def _inside(c: dict) -> bool:
    """A check's number within its stated tolerance of the report's value or band."""
    if c["unit"] == "claim":
        return c["value"] == 1.0
    return c["low"] - c["tol"] - 1e-9 <= c["value"] <= c["high"] + c["tol"] + 1e-9


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("validation")
    assert main(["validate", "--problems", str(ROOT / "problems"), "--output", str(out)]) == 0
    return out, json.loads((out / "validation.json").read_text()), (out / "validation.md").read_text()


def test_validate_writes_table_json_and_figures(report):
    out, data, text = report
    rows = {r["id"]: r for r in data["rows"]}
    assert {"R1", "R4", "R5", "R6", "R7", "R9", "R11", "R13", "R14", "R16", "S5-free"} <= set(rows)
    assert "pending" not in text and "## Real vehicles" in text and "## Where the closest reading" in text
    for r in rows.values():  # every row states its tolerances (checks) and a computed verdict
        assert r["checks"] and r["grade"] in ("reproduced", "reproduced within", "qualitative", "not reproduced")
    figs = {p.name for p in (out / "figures").glob("*.png")}
    assert {"fig11_direct_drive.png", "fig13_weights.png", "fig18_ratio.png", "fig31_transmission.png",
            "fig50_matching_n1.5.png", "fig52_hybrid_ratios.png", "fig59_60_hybrid_speed.png",
            "fig70a_partial_payload_range_V1V5V6V7.png", "fig74_dropoff.png"} <= figs


def test_reproduced_rows_are_within_their_stated_tolerances(report):
    """MODEL_NOTES: these statements reproduce with the default model; every number within the row's
    tolerance (R1: Table 4 ratios +-0.005 and masses within 2x 1 %, the 1 hp = 750 W offset)."""
    rows = {r["id"]: r for r in report[1]["rows"]}
    for rid in ("R2", "R3", "R10", "R12", "S2-a", "S2-b", "S2-c", "S2-d", "R14", "R15 (IC)", "R15 (hybrid)",
                "S3-a", "R16"):
        assert all(_inside(c) for c in rows[rid]["checks"]), rows[rid]
    r1 = {c["name"]: c for c in rows["R1"]["checks"]}
    assert all(abs(r1[f"n_{s}"]["value"] - r1[f"n_{s}"]["low"]) <= 0.005 for s in ("I", "II", "III"))
    assert all(abs(r1[k]["value"]) <= 2.0 for k in ("m_I", "m_II", "m_III", "total mass"))
    # R4 reproduces under the matching reading V4 (masses within 1 %)
    assert all(_inside(c) for c in rows["R4"]["variant_checks"])


def test_misses_stay_outside_their_tolerances(report):
    """MODEL_NOTES R6, R7: the default model's ranges are about 2.5x the report's; the closest reading (in full,
    both copper coefficients 0.658) brings R6 inside 25-30 mi +- 3 and R7 within twice its tolerance."""
    rows = {r["id"]: r for r in report[1]["rows"]}
    r6, r6v = rows["R6"]["checks"][0], rows["R6"]["variant_checks"][0]
    assert r6["value"] > 30 + 2 * r6["tol"] and _inside(r6v)
    r7 = {c["name"]: c for c in rows["R7"]["variant_checks"]}
    assert r7["range 2.0/0.3"]["deviation"] <= 2 * r7["range 2.0/0.3"]["tol"]
    assert _inside(r7["range direct"])  # ~18 mi direct drive
    r7d = {c["name"]: c for c in rows["R7"]["checks"]}
    assert r7d["range 2.0/0.3"]["value"] > 2 * 28
    # Section 5 under the closest reading: the IC engine, not the hybrid, is best at partial payload (disclosed)
    assert rows["R16"]["grade"] == "reproduced" and rows["R16"]["grade_variant"] == "not reproduced"


def test_verdict_wording_is_computed_from_the_numbers():
    assert verdict([near("x", 1.01, 1.0, 0.02)]) == "reproduced"
    assert verdict([near("x", 1.03, 1.0, 0.02)]).startswith("reproduced within 0.03")
    assert verdict([near("x", 1.5, 1.0, 0.02, trend=True)]).startswith("qualitative: x 1.5")
    assert verdict([near("x", 1.5, 1.0, 0.02, trend=False)]).startswith("not reproduced")
    assert verdict([near("x", 1.0, 1.0, 0.02), claim("rises", False)]) == "not reproduced: rises: no"
    band = Check("peak", 24.2, 25.0, 30.0, 3.0, "mi")
    assert band.deviation == pytest.approx(0.8) and band.grade == 0
    assert Check("y", math.nan, 0.0, 1.0, 0.1).grade == 3  # a missing number is never reproduced


def test_closest_reading_is_the_full_set():
    """V5 changes the motor AND the generator copper coefficient (MODEL_NOTES V5), only where the machine exists."""
    assert CLOSEST["overrides"] == {"motor_copper_coeff": 0.658, "generator_copper_coeff": 0.658}
    hy = closest(load_problem(ROOT / "problems" / "hybrid_400lb.yaml"))
    assert hy.params.generator_copper_coeff == 0.658 and hy.params.motor_copper_coeff == 0.658
    ic = closest(load_problem(ROOT / "problems" / "ic_engine_400lb.yaml"))
    assert "motor_copper_coeff" not in ic.overrides and ic.variants["induced_velocity_equation"] == "as_printed"


def test_sweep_solves_stage_I_direct_hybrid_under_closest_reading():
    """The sweep's own start (built at the problem's design values) failed at every speed of the stage-I direct,
    min-m_egg hybrid under the closest reading; the start built at the point's values now solves each point,
    to the same range as a standalone solve of that point."""
    p = closest(load_problem(ROOT / "problems" / "fig59_60_hybrid_vs_speed.yaml"))
    p = dataclasses.replace(p, branch_spec={**p.branch_spec, "stage_I": ("direct",), "stage_II": ("geared",)},
                            sweep={"cruise_speed": [5 * units.KNOT, 20 * units.KNOT, 40 * units.KNOT]})
    rows = run_sweep(p).rows
    assert [r["status"] for r in rows] == ["optimal"] * 3
    for r in rows:
        one = dataclasses.replace(p, sweep={}, design={**p.design, "cruise_speed": {"fixed": r["cruise_speed"]}})
        assert r["range"] == pytest.approx(solve(one, speed_sweep=False).solutions[0]["range"], rel=1e-5)


def test_shipped_validation_is_current():
    """results/validation.md is generated, never hand-edited: it carries the generator's header and the same
    row ids as results/validation.json."""
    text = (ROOT / "results" / "validation.md").read_text()
    data = json.loads((ROOT / "results" / "validation.json").read_text())
    assert "Generated by `hybridopt validate`" in text
    assert all(f"| {r['id']} |" in text for r in data["rows"])
