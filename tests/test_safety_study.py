"""results/safety.md (issue 28) against re-solves of its rows and its own winner table."""

from __future__ import annotations

from pathlib import Path

import pytest

from hybridopt import safety_study as study
from hybridopt.util import units

ROOT = Path(__file__).resolve().parents[1]
TEXT = (ROOT / "results" / "safety.md").read_text()


def _rows() -> dict[tuple[str, str, str, str], list[str]]:
    """The main table: (mission, architecture, rotors, requirement) -> the remaining cells."""
    out = {}
    for line in TEXT.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 10 and cells[0] in study.MISSIONS:
            out[(cells[0], cells[1].replace("-", "_"), cells[2], cells[3])] = cells[4:]
    return out


ROWS = _rows()


def test_every_case_is_in_the_file() -> None:
    keys = set(study.cases())
    assert set(ROWS) == keys and len(keys) == 44


@pytest.mark.parametrize("case", [
    ("300 kg / 30 km (min gross mass)", "battery_electric", "octo", "rotor out (every failure)"),
    ("Section 5 (400 lb, max range)", "series_hybrid", "quad", "engine out"),
    ("Section 5 (400 lb, max range)", "ic_engine", "quad X", "engine out"),
    ("Section 5 (400 lb, max range)", "battery_electric", "quad", "rotor out (every failure)"),
], ids=["be-octo-rotor-out", "sh-quad-engine-out", "ic-engine-out", "be-quad-rotor-out"])
def test_rows_reproduce(case) -> None:
    mass, rng, tau, battery, held, reason = ROWS[case]
    r = study.run_case(*case)
    if not r["feasible"]:
        assert mass == "-" and reason == r["reason"] and reason
        return
    assert mass == f"{units.convert(r['gross_mass'], 'lb'):.0f} lb"
    assert battery == f"{units.convert(r['battery_mass'], 'lb'):.0f} lb"
    assert tau == f"{r['thrust_ratio']:.3f}" and held == (r["held"] or "-")
    if rng != "-":
        assert rng == f"{units.convert(r['range'], 'mi'):.1f} mi"


def test_published_counts_and_the_winner_table() -> None:
    for (_mission, _arch, conf, req), cells in ROWS.items():
        if conf == "octo" and "rotor out" in req:
            assert cells[4] == "8 of 8" and cells[2] == "1.475"  # every single failure of the octocopter held
        if conf == "hexa PPNNPN" and req == "rotor out (1-4, PPNNPN)":
            assert cells[4] == "4 of 6" and cells[2] == "1.925"
        if conf == "hexa PPNNPN" and req == "rotor out (every failure)":
            assert cells[5].startswith("rotor 5 out: no allocation holds")
        if conf.startswith("quad") and "rotor out" in req:
            assert "not rotor-out tolerant" in cells[5]
    # the winner table follows from the main table's numbers (the study's own rule)
    rows = []
    for (mission, arch, conf, req), (mass, rng, *_rest) in ROWS.items():
        feasible = mass != "-"
        rows.append({"mission": mission, "architecture": arch, "configuration": conf, "requirement": req,
                     "feasible": feasible, "gross_mass": float(mass.split()[0]) if feasible else float("nan"),
                     "range": float(rng.split()[0]) if feasible and rng != "-" else float("nan")})
    for mission in study.MISSIONS:
        for verdict in study.VERDICTS:
            w = study.winner(rows, mission, verdict)
            assert f"| {mission} | {verdict} | {study._name(w) if w else 'none'} |" in TEXT


@pytest.mark.slow
def test_the_whole_study_regenerates_the_file() -> None:
    assert study.markdown(study.run()) == TEXT
