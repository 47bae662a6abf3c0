"""The series hybrid you can trust (issue 29): an answer is a pure function of the problem and its options,
never of what the process solved before; more starts never lose an answer (issue 27)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from hybridopt.inputs.problem import problem_from_dict
from hybridopt.solvers import orchestrator as api
from hybridopt.solvers import strategy

#: the issue's mission: 300 kg payload, 3 min hovers, 1500 m ISA+15, minimum gross mass, one 60 km leg
LEG_60KM = {"architecture": "series_hybrid", "payload": "300 kg",
            "conditions": {"altitude": "1500 m", "temperature_offset": "15 K"},
            "branches": {"n_rotors": 4, "stage_I": "direct", "stage_II": "geared"},
            "mission": [{"hover": "3 min"}, {"cruise": {"distance": "60 km", "name": "outbound"}},
                        {"hover": "3 min"}],
            "objective": "gross_mass"}


def _same(a, b, rel=1e-9):
    """Every unknown of two solutions equal to ``rel`` (relative, 1e-12 absolute floor)."""
    assert a.status == b.status
    assert set(a.values) == set(b.values)
    for k in a.values:
        assert b.values[k] == pytest.approx(a.values[k], rel=rel, abs=1e-12), k


#: a short sea-level mission with a fixed battery share (the fast test's: no family to solve)
SHORT = {"architecture": "series_hybrid", "payload": "300 kg", "branches": LEG_60KM["branches"],
         "mission": [{"hover": "1 min"}, {"cruise": {"distance": "10 km", "name": "outbound"}}],
         "objective": "gross_mass", "design": {"battery_power_fraction": 0.3}}


@pytest.mark.parametrize("spec", [
    pytest.param(LEG_60KM, marks=pytest.mark.slow),
    SHORT,
    {"architecture": "series_hybrid", "payload": "400 lb", "design": {"fuel_mass": "15 lb"}},
    {"architecture": "ic_engine", "payload": "400 lb", "design": {"fuel_mass": "15 lb"}, "branches": {"layout": "H"}},
], ids=["hybrid-60km", "hybrid-mission", "hybrid-section5", "ic-section5"])
def test_an_answer_does_not_depend_on_what_was_solved_before(spec):
    """The same problem solved in a fresh cache and after problems of other payloads on the same (cached)
    solvers gives the same answer to 1e-9: the cache holds compiled functions only, and every start is
    computed from the problem itself (the issue: 857.4 kg fresh, 848.3 kg after other problems)."""
    problem = problem_from_dict(spec)
    branch = problem.branches()[0]
    api.clear_cache()
    fresh = api.solve_branch(problem, branch)
    assert fresh.success
    other = replace(problem, payload=0.8 * problem.payload)
    after = api.solve_branch(other, branch)  # on the solvers the first problem built
    _same(fresh, api.solve_branch(problem, branch))
    api.clear_cache()
    _same(after, api.solve_branch(other, branch))  # a problem solved after another = its solve in a fresh cache


def _gain(default, multi) -> float:
    """How much better (relative, > 0) the multi-start answer is than the default's (sense-aware)."""
    a, b = default.objective, multi.objective
    return ((b - a) if default.sense == "max" else (a - b)) / max(abs(a), 1e-12)


#: the Section 5 hybrid with its battery share free (problems/section5_series_hybrid_free.yaml, one branch)
HYBRID_FREE = {"architecture": "series_hybrid", "payload": "400 lb",
               "design": {"fuel_mass": "15 lb", "gear_ratio_I": {"min": 0.2, "max": 2.0, "initial": 2.0},
                          "battery_power_fraction": {"min": 0, "max": 0.9, "initial": 0},
                          "gear_ratio_II": {"min": 0.2, "max": 1.0, "initial": 0.3}},
               "branches": {"n_rotors": 4, "stage_I": "geared", "stage_II": "direct"}}


def test_the_hybrids_battery_is_a_family_both_solved_the_best_reported():
    """A free battery share: the branch is solved as "battery assist" (the share in [GAMMA_MIN, max]) and as
    "no battery" (share 0), the best reported and the other listed. The no-battery family's optimum is the
    problem with ``battery_power_fraction: 0`` solved by itself (1e-6), and the answer is no worse than either."""
    problem = problem_from_dict(HYBRID_FREE)
    sol = api.solve_branch(problem, problem.branches()[0])
    fams = {f["family"]: f for f in sol.extra["families"]}
    assert set(fams) == {"battery assist", "no battery"}
    assert sum(f["reported"] for f in fams.values()) == 1
    fixed = problem_from_dict({**HYBRID_FREE, "design": {**HYBRID_FREE["design"], "battery_power_fraction": 0}})
    alone = api.solve_branch(fixed, fixed.branches()[0])
    assert alone.success and "families" not in alone.extra  # a fixed share is no family choice
    assert fams["no battery"]["objective"] == pytest.approx(alone.objective, rel=1e-6)
    assert sol.objective >= max(f["objective"] for f in fams.values()) * (1 - 1e-12)  # range: max
    assert sol.extra["wall_time_s"] > 0
    # battery assist from its start at share 0.3 (the problem's own initial 0 is outside it), the no-battery
    # optimum, then the fast-engine start (the battery-assist optimum hovers at a mean piston speed of 10.50
    # m/s, within family_starts.SLOW_HOVER; it re-solves the same optimum): three IPOPT solves, the optimum
    # the problem's own start reached before the split (116013.953 m, share 0.43941; 1e-9)
    assert fams["battery assist"]["reported"] and sol.extra["solves"] == 3
    assert sol.objective == pytest.approx(116013.95344954937, rel=1e-9)
    assert sol["battery_power_fraction"] == pytest.approx(0.4394136, rel=1e-6)
    assert sol["battery_power_fraction"] > strategy.GAMMA_MIN


def test_battery_assist_from_inside_finds_what_the_share_0_start_missed():
    """Campaign problem 15 (hybridopt.trades.campaign_hybrid, rng [29, 15]; minimum fuel, stage I direct): from
    the problem's own start (share 0) IPOPT ended at the no-battery optimum (to 2e-11), and the answer, 1.4355 kg
    of fuel against 1.6253 kg (measured; 1e-6), came from the re-solve from the no-battery optimum with the share
    freed. The battery-assist family, started inside it (share 0.3), finds it by itself: three IPOPT solves
    (battery assist, no battery, the fast-engine start), no re-solve."""
    problem = problem_from_dict({
        "architecture": "series_hybrid", "payload": "407 lb",
        "conditions": {"altitude": "807 m", "temperature_offset": "-22 K"},
        "design": {"battery_power_fraction": {"min": 0, "max": 0.9, "initial": 0}},
        "branches": {"n_rotors": 4, "stage_I": "direct", "stage_II": "geared"},
        "mission": [{"hover": "0.77 min"}, {"cruise": {"distance": "24.5 km", "speed": "free"}}],
        "objective": "fuel_mass"})
    sol = api.solve_branch(problem, problem.branches()[0])
    fams = {f["family"]: f for f in sol.extra["families"]}
    assert fams["no battery"]["objective"] == pytest.approx(1.6253124, rel=1e-6)
    assert fams["battery assist"]["reported"] and "start" not in sol.extra and sol.extra["solves"] == 3
    assert sol.objective == pytest.approx(1.4354637, rel=1e-6)


@pytest.mark.parametrize("spec", [
    HYBRID_FREE,
    {"architecture": "ic_engine", "payload": "400 lb", "branches": {"layout": "H"},
     "design": {"fuel_mass": {"min": "5 lb", "max": "60 lb", "initial": "15 lb"}}},
], ids=["hybrid", "ic"])
def test_more_starts_never_lose_the_defaults_answer(spec):
    """Issue 27: the default starts are a subset of every larger multistart and the best success is kept,
    so multistart 6 is feasible where the default is and never worse than it (1e-9)."""
    default = problem_from_dict(spec)
    multi = problem_from_dict({**spec, "solver": {"multistart": 6}})
    branch = default.branches()[0]
    a, b = api.solve_branch(default, branch), api.solve_branch(multi, branch)
    assert a.success and b.success
    assert _gain(a, b) >= -1e-9
    assert b.extra["starts"] >= a.extra["starts"] + 4


@pytest.mark.slow
def test_the_issues_out_and_back_is_feasible():
    """Issue 29: 30 km out and 30 km back with 3 min hovers at 1500 m ISA+15 (300 kg, minimum gross mass) was
    "infeasible" with the battery share free and feasible with ``battery_power_fraction: 0``: the no-battery
    family now finds it, no heavier than that problem solved by itself."""
    spec = {**LEG_60KM, "branches": {"n_rotors": 4, "stage_I": "geared", "stage_II": "geared"},
            "mission": [{"hover": "3 min"}, {"cruise": {"distance": "30 km", "name": "outbound"}}, {"hover": "3 min"},
                        {"cruise": {"distance": "30 km", "name": "return"}}, {"hover": "3 min"}]}
    problem = problem_from_dict(spec)
    sol = api.solve_branch(problem, problem.branches()[0])
    fixed = problem_from_dict({**spec, "design": {"battery_power_fraction": 0}})
    alone = api.solve_branch(fixed, fixed.branches()[0])
    assert sol.success and alone.success
    assert sol.objective <= alone.objective * (1 + 1e-9)


@pytest.mark.slow
def test_the_issues_60km_leg_is_not_the_slow_cruise_optimum():
    """Issue 29: one 60 km leg gave 855.9 kg at 5.15 m/s; the issue measured 591.4 kg with the cruise speed
    fixed at 40 m/s or multistart 8. The default now reaches at most that (measured 552.5 kg, all branches)."""
    problem = problem_from_dict({k: v for k, v in LEG_60KM.items() if k != "branches"})
    best = api.solve(problem, speed_sweep=False).best
    assert best.success and best.objective <= 591.4 * (1 + 1e-3)
    assert best["mission.1.cruise.speed"] > 20.0


def test_an_absent_battery_reads_none():
    """No 1e-9 kg batteries shown with a charge used: a hybrid without a battery share says "none"."""
    from hybridopt.output import report

    problem = problem_from_dict({**SHORT, "design": {"battery_power_fraction": 0}})
    result = api.solve(problem, speed_sweep=False)
    assert result.best.success and abs(result.best["battery_mass"]) < report.ABSENT_MASS
    text = report.summary(result, "si")
    assert any(line.split() == ["battery_mass", "none"] for line in text.splitlines())
    assert "  battery: none" in text and "battery charge used" not in text
    # the comparison table's cells say it too (was "0 lb" and "0 %")
    from hybridopt.output import report_compare

    assert [report_compare._cell(result.best, n, "us") for n in ("battery_mass", "mission.battery_charge_used")] \
        == ["none", "none"]
    assert report_compare._cell(result.best, "gross_mass", "us").endswith(" lb")


def _lost(default, multi) -> str | None:
    """How a larger multistart lost the default's answer: "infeasible" (the default succeeded, it did not) or
    "worse" (a worse objective by more than 1e-9, relative); None where it did not."""
    ok = ("optimal", "acceptable")
    if default.get("status") not in ok:
        return None
    if multi.get("status") not in ok:
        return "infeasible"
    a, b = default["objective"], multi["objective"]
    gain = (b - a) if default["sense"] == "max" else (a - b)
    return "worse" if gain < -1e-9 * max(abs(a), 1e-12) else None


def _monotone(seeds) -> None:
    """Each campaign problem (:func:`hybridopt.trades.campaign.sample_problem`) solved with its own starts and with
    a larger multistart (8, or twice its own), each in a fresh cache: the larger never loses the answer."""
    import numpy as np

    from hybridopt.trades import campaign

    bad = []
    for seed in seeds:
        d = campaign.sample_problem(np.random.default_rng([27, seed]))
        own = (d.get("solver") or {}).get("multistart", 2)
        default, multi = campaign.evaluate(d), campaign.evaluate(campaign.with_multistart(d, max(8, 2 * own)))
        kind = _lost(default, multi)
        if kind or "crash" in (default["class"], multi["class"]):
            bad.append((seed, default["class"], multi["class"], kind, default.get("objective"), multi.get("objective")))
    assert not bad, f"a larger multistart lost the default's answer (seed, classes, kind, objectives): {bad}"


def test_more_starts_never_lose_on_campaign_problems():
    _monotone(range(3))


@pytest.mark.slow
def test_more_starts_never_lose_on_300_campaign_problems():
    """Issue 27's done-when: the monotone-starts test on >= 300 campaign problems."""
    _monotone(range(3, 303))


def test_a_progress_note_on_a_terminal_only_after_2_s(monkeypatch):
    """The progress line: nothing on a pipe, nothing before 2 s, a note and a clean line on a terminal."""
    import io

    from hybridopt.util import activity

    class Tty(io.StringIO):
        def isatty(self):
            return True

    pipe, tty = io.StringIO(), Tty()
    clock = iter([0.0, 1.0, 2.5])  # a pipe never reads the clock
    monkeypatch.setattr(activity.time, "perf_counter", lambda: next(clock))
    activity.start(pipe)
    activity.note("solving")
    activity.stop()
    assert pipe.getvalue() == ""
    activity.start(tty)  # t = 0
    activity.note("early")  # t = 1: not shown
    activity.note("solving N_r=4")  # t = 2.5
    activity.stop()
    assert "early" not in tty.getvalue() and "solving N_r=4 (2 s)" in tty.getvalue()
    assert tty.getvalue().endswith("\r\x1b[K")


def test_the_hybrid_mission_campaign_draws_valid_problems_and_judges_them():
    """The campaign's sampler draws valid series-hybrid missions over the issue's ranges, every alternative
    is valid too, and the verdict follows the rules (0.1 %, infeasible where an alternative is feasible)."""
    import numpy as np

    from hybridopt.trades import campaign_hybrid as ch

    for i in range(30):
        d = ch.sample_hybrid_mission(np.random.default_rng([29, i]))
        p = problem_from_dict(d)
        assert 0.0 <= p.params.altitude <= 3000.0 and -30.0 <= p.params.temperature_offset <= 25.0
        assert p.objective in (*ch.OBJECTIVES, "mission.hover_time")
        assert 1 <= sum(1 for s in d["mission"] if "cruise" in s) <= 3
        for _, alt in ch.alternatives(d):
            problem_from_dict(alt)
    ok = {"status": "optimal", "objective": 100.0, "sense": "min"}
    assert ch.verdict(ok, {"a": {**ok, "objective": 99.95}}) == (None, "a")  # within 0.1 %
    assert ch.verdict(ok, {"a": {**ok, "objective": 99.0}, "b": {**ok, "objective": 99.5}}) == ("worse", "a")
    assert ch.verdict({"status": "infeasible"}, {"a": ok}) == ("infeasible", "a")
    assert ch.verdict(ok, {"a": {"status": "infeasible"}}) == (None, "")
