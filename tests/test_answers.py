"""Answers in words (issue 26): no raw constraint name (``mission.1.cruise.momentum``) reaches the user's text;
an unflyable mission names how far its leg goes, and that number is checked by flying the leg just short of
it and just past it."""

from __future__ import annotations

import csv
import dataclasses
import re
from pathlib import Path
from types import SimpleNamespace

import pytest

from hybridopt.inputs import shipped
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import problem_from_dict
from hybridopt.output import answers, report, report_compare, result_files
from hybridopt.solvers import orchestrator as api
from hybridopt.solvers.orchestrator import solve

#: what a developer's group name looks like: a dotted path, a snake_case limit, a "user:" prefix
RAW = re.compile(r"\b(mission|hover|cruise|closure|transmission|takeoff|landing)\.[a-z_]\w*"
                 r"|\b\w+_(limit|root|branch|sizing|split|redline)\b|\buser:|\bepsilon:|\bbounds? of\b")

MISSION = {"architecture": "battery_electric", "payload": "500 lb",
           "design": {"battery_mass": {"min": "20 lb", "max": "1000 lb", "initial": "300 lb"}},
           "branches": {"n_rotors": 4, "drive": "geared"},
           "mission": [{"hover": "2 min"}, {"cruise": {"distance": "120 km", "name": "outbound"}},
                       {"hover": "2 min"}],
           "objective": "gross_mass", "units": "si", "solver": {"multistart": 1}}


def _raw(text: str) -> list[str]:
    return [m.group(0) for m in RAW.finditer(text)]


def _all_problems() -> list:
    out = []
    for f in sorted(shipped.problems_dir().glob("*.yaml")):
        p = load_problem(f, allow_large_sweep=True)
        out += list(p.problems.values()) if hasattr(p, "problems") else [p]
    return out


def test_every_group_of_every_shipped_problem_has_words():
    """Each constraint group (and parameter check) of every shipped problem's NLP, violated or binding, reads
    in words of its own: no raw name, never the catch-all for an equation without words."""
    sol = SimpleNamespace(values={}, parameters={}, violated=[], active=[], extra={})
    seen = 0
    for q in _all_problems():
        nlp = api.problem_solver(q, q.branches()[0]).nlp
        for g in [*nlp.groups, *nlp.checks]:
            for binding in (False, True):
                text = answers.phrase(g, sol, binding=binding, problem=q)
                assert not _raw(text) and "model condition" not in text, (g, text)
                seen += 1
    assert seen > 2000


def test_limit_values_in_the_chosen_units():
    sol = SimpleNamespace(values={"mission.1.cruise.motor_torque": 61.0, "motor_torque_max": 55.0,
                                  "fuel_used": 6.0, "fuel_capacity": 6.0}, parameters={}, extra={})
    prob = SimpleNamespace(mission=SimpleNamespace(segments=[None, SimpleNamespace(name="outbound")]),
                           constraints=(), constraint_text=())
    assert answers.phrase("mission.1.cruise.motor_torque_limit", sol, problem=prob, system="si") == \
        "motor torque would be 61 N m > 55 N m in the outbound cruise (mission segment 2)"
    assert answers.phrase("mission.1.cruise.motor_torque_limit", sol, binding=True, problem=prob, system="us") == \
        "motor torque at its limit of 40.57 lbf ft in the outbound cruise (mission segment 2)"
    assert answers.phrase("mission.fuel", sol, binding=True, system="si") == \
        "the mission burns all the fuel loaded (6 kg)"
    assert answers.quantity_text(3.853e-9 * 1e3, "distance", "si") == "0 km"  # round-off is 0, not 3.853e-09 km


@pytest.fixture(scope="module")
def unflyable():
    return problem_from_dict(MISSION), solve(problem_from_dict(MISSION), speed_sweep=False)


def _reach(unflyable) -> float:
    problem, res = unflyable
    text = report.summary(res, "si")
    assert res.best is None and not _raw(text), _raw(text)
    m = re.search(r"the battery runs out after ([\d.,]+) km of the 120 km outbound leg \(mission segment 2\), "
                  r"at the best speed \(([\d.]+) m/s\)", text)
    assert m, text
    reach = float(m.group(1).replace(",", "")) * 1e3
    assert 10e3 < reach < 120e3
    assert "battery mass at the upper end of its allowed range, 453.6 kg" in text
    return reach


def _flies(problem, distance: float) -> bool:
    segs = list(problem.mission.segments)
    segs[1] = dataclasses.replace(segs[1], distance=distance)
    p = dataclasses.replace(problem, mission=dataclasses.replace(problem.mission, segments=tuple(segs)))
    return solve(p, speed_sweep=False, explain=False).best is not None


def test_unflyable_mission_names_its_leg(unflyable):
    """'the battery runs out after X km of the 120 km outbound leg': the leg 2 % short of X is flown."""
    assert _flies(unflyable[0], 0.98 * _reach(unflyable))


def test_unflyable_explanation_with_a_branch_child_is_the_serial_one(monkeypatch):
    """``processes=2`` (``hybridopt solve`` on a free CPU): the explanation's re-solves (the leg's distance left
    free) share their branches with a child; they solve no hover ceiling (none of theirs is reported; 0 calls
    serially, where the re-solves of a problem with conditions each solved one before). Its words and numbers
    are the serial explanation's."""
    problem = problem_from_dict({**MISSION, "branches": {"n_rotors": 4, "drive": ["geared", "direct"]},
                                 "conditions": {"altitude": "500 m"}})
    ceilings = []
    hover_ceiling = api.hover_ceiling
    monkeypatch.setattr(api, "hover_ceiling", lambda *a, **k: ceilings.append(1) or hover_ceiling(*a, **k))
    serial = solve(problem, speed_sweep=False)
    assert serial.best is None and serial.infeasibility["legs"] and not ceilings
    assert solve(problem, speed_sweep=False, processes=2).infeasibility == serial.infeasibility


@pytest.mark.slow
def test_unflyable_mission_reach_is_the_farthest(unflyable):
    """... and 2 % past X it is not (the same model, the same design freedom)."""
    assert not _flies(unflyable[0], 1.02 * _reach(unflyable))


@pytest.mark.slow
def test_comparison_rows_and_off_design_cases_in_words(tmp_path):
    """A comparison whose battery-electric row cannot fly 60 mi, and whose frozen designs' payload-range ends
    at a vertical takeoff they cannot make: every line and CSV cell in words."""
    cmp = load_problem(shipped.resolve("compare_400lb_30mi"))
    for p in cmp.problems.values():  # 60 mi: beyond the battery-electric quad at 400 lb
        segs = list(p.mission.segments)
        segs[1] = dataclasses.replace(segs[1], distance=2 * segs[1].distance)
        p.mission = dataclasses.replace(p.mission, segments=tuple(segs))
        p.off_design = ()
    del cmp.problems["series_hybrid"]  # the two others show both kinds of row: fast
    from hybridopt.trades.compare import solve_comparison

    res = solve_comparison(cmp, speed_sweep=False)
    text = report_compare.comparison_summary(res, "us")
    assert not _raw(text), _raw(text)
    assert re.search(r"battery_electric: no feasible design: battery_electric cannot fly this mission: the battery "
                     r"runs out after [\d.]+ mi of the 60 mi outbound leg", text), text
    assert "ic_engine: limited by the mission burns all the fuel loaded" in text


def test_off_design_sweep_rows_in_words(tmp_path):
    over = {"architecture": "battery_electric", "payload": "300 lb", "design": {"gear_ratio": 0.25},
            "branches": {"n_rotors": 4, "drive": "geared"},
            "off_design": [{"name": "pr", "mission": [{"cruise": "max"}], "objective": "range",
                            "sweep": {"payload": {"from": "300 lb", "to": "500 lb", "points": 3}}}]}
    res = solve(problem_from_dict(over), speed_sweep=False)
    (path,) = result_files.write_payload_range(res, Path(tmp_path))
    rows = list(csv.reader(path.open()))
    bad = [r for r in rows[1:] if r[3] != "optimal"]
    assert bad and all(r[4] and not _raw(r[4]) for r in bad), bad
    assert not _raw("\n".join(report._off_design_lines(res, "us")))


def test_binding_limits_of_a_solve_in_words():
    text = report.summary(solve(load_problem(shipped.resolve("quickstart")), speed_sweep=False))
    active = text[text.index("active constraints"):text.index("top sensitivities")]
    assert "gear ratio at the lower end of its allowed range, 0.2 (set by design.gear_ratio" in active
    assert not _raw(active), active


#: shipped problems made infeasible by a payload four times theirs (a sample of every architecture and kind)
SAMPLED = ["quickstart", "lightest_400lb", "mission_500lb_10km", "ic_engine_400lb", "hybrid_400lb",
           "hybrid_mission_dropoff", "hot_and_high_series_hybrid", "section5_ic_engine", "vehicle_griff300"]


@pytest.mark.slow
@pytest.mark.parametrize("name", SAMPLED)
def test_sampled_infeasible_cases_read_in_words(name):
    """Every line of the summary of an infeasible sampled case (its branches, its limits, its legs) in words."""
    p = load_problem(shipped.resolve(name), allow_large_sweep=True)
    p = dataclasses.replace(p, payload=4 * p.payload, sweep={}, pareto={}, off_design=(),
                            mission_payload=None if p.mission_payload is None else 4 * p.mission_payload)
    res = solve(p, speed_sweep=False)
    text = report.summary(res, p.units)
    if res.best is None:  # the whole summary is the answer: branches, legs, limits
        assert "no branch found a feasible design" in text and not _raw(text), _raw(text)
    elif "active constraints" in text:  # still flies: its binding limits in words (output names are rows)
        active = text[text.index("active constraints"):text.index("top sensitivities")]
        assert not _raw(active), _raw(active)
