"""The mission campaign's harness (issue 29, benchmarks/reliability_hybrid.py): one worker process per problem
solves the default, the alternatives and the default again; a solve past its time limit is that solve's
failure, reported; the log is appended per problem and the report written from what finished."""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from hybridopt.inputs.problem import problem_from_dict
from hybridopt.trades import campaign, campaign_hybrid

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
import reliability_hybrid as bench  # noqa: E402


def test_a_problem_in_one_worker_default_alternatives_and_repeat(tmp_path):
    """Campaign problem 1 (a battery-electric mission, maximum range) in a spawned worker: the default and its
    alternatives (multistart 8, the free cruise speeds fixed at 25/35/45 m/s) solve, the default solved again
    after them gives the same answer to 1e-9, and the verdict follows from the objectives; the report counts it."""
    d = campaign_hybrid.sample(29, 1)
    assert d["architecture"] == "battery_electric" and d["objective"] == "range"
    rec = campaign.run_tasks([{"problem": d, "limit": 120.0}], workers=1, timeout=600.0,
                             fn=campaign_hybrid.solve_problem)[0]
    assert rec["default"]["status"] == "optimal"
    assert set(rec["alternatives"]) == {"multistart 8", "cruise 25 m/s", "cruise 35 m/s", "cruise 45 m/s"}
    assert rec["repeat"] == {"status": "optimal", "difference": rec["repeat"]["difference"], "same": True}
    assert rec["repeat"]["difference"] <= 1e-9
    best = max(r["objective"] for r in rec["alternatives"].values() if r["status"] == "optimal")
    worse = best - rec["default"]["objective"] > 1e-3 * rec["default"]["objective"]
    assert rec["verdict"] == ("worse" if worse else None)
    row = {"index": 1, "architecture": d["architecture"], **json.loads(json.dumps(rec))}  # as the log holds it
    text = bench.report([row], argparse.Namespace(seed=29, limit=120.0))
    assert "## battery electric: 1 problems" in text and "in 1 of 1" in text


def test_a_solve_past_its_time_limit_is_its_failure_reported():
    """With a 1 ms limit every solve of a series-hybrid problem stops: each record says "time limit", none is
    feasible (so no verdict), and the report lists every one of them."""
    d = campaign_hybrid.sample(29, 0)
    rec = campaign_hybrid.solve_problem({"problem": d, "limit": 1e-3})
    labels = [label for label, _ in campaign_hybrid.alternatives(d)]
    assert rec["default"]["class"] == "time limit" and rec["verdict"] is None
    assert [rec["alternatives"][k]["class"] for k in labels] == ["time limit"] * len(labels)
    text = bench.report([{"index": 0, "architecture": d["architecture"], **rec}],
                        argparse.Namespace(seed=29, limit=1e-3))
    assert f"Solves past the time limit: {2 + len(labels)} of {2 + len(labels)} (in 1 problems)" in text
    # stopped inside IPOPT or a CasADi call (there a SystemError caused by the limit), the process solves on
    be = campaign_hybrid.sample(29, 1)
    first, values = campaign_hybrid._solve_one(be, 120.0, False)
    stopped = [campaign_hybrid._solve_one(be, s, False)[0]["class"] for s in (1e-3, 0.02, 0.05)]
    assert stopped[0] == "time limit" and set(stopped) <= {"time limit", "success"}  # later ones may finish
    again, after = campaign_hybrid._solve_one(be, 120.0, False)
    assert first["status"] == again["status"] == "optimal" and campaign_hybrid.repeat_difference(values, after) == 0.0


def test_alternatives_fix_only_the_free_cruise_speeds():
    """A cruise speed the problem gives is the problem's: the fixed-speed alternatives set the free ones only,
    and a mission with no free speed has none; the sampler draws the three architectures, half of them hybrids."""
    d = {"architecture": "ic_engine", "payload": "300 lb", "objective": "range",
         "mission": [{"cruise": {"distance": "max", "speed": "50 kt"}}, {"cruise": {"distance": "5 km"}}]}
    alts = dict(campaign_hybrid.alternatives(d))
    assert list(alts) == ["multistart 8", "cruise 25 m/s", "cruise 35 m/s", "cruise 45 m/s"]
    assert [s["cruise"]["speed"] for s in alts["cruise 35 m/s"]["mission"]] == ["50 kt", "35 m/s"]
    problem_from_dict(alts["cruise 35 m/s"])
    fixed = {**d, "mission": [{"cruise": {"distance": "max", "speed": "50 kt"}}]}
    assert [k for k, _ in campaign_hybrid.alternatives(fixed)] == ["multistart 8"]
    archs = [campaign_hybrid.sample(29, i)["architecture"] for i in range(8)]
    assert archs.count("series_hybrid") == 4 and {"battery_electric", "ic_engine"} <= set(archs)
    assert campaign_hybrid.repeat_difference({"a": 1.0}, {"a": 1.0 + 1e-12}) <= 1e-11
    assert math.isinf(campaign_hybrid.repeat_difference({"a": 1.0}, {}))


def test_a_study_problem_every_point_equals_its_single_solve():
    """Campaign problem 9 is a study (the third block of four in ten): a 3-point sweep of the design altitude of a
    battery-electric range mission on one branch, run by the public study API; each point's single solve (its
    own problem file: the altitude written with every digit) gives the same range to 1e-9 relative, a higher
    design altitude less range; the report's study section counts the three points equal."""
    assert [i for i in range(60) if campaign_hybrid.is_study(i)] == [8, 9, 10, 11, 48, 49, 50, 51]
    d = campaign_hybrid.sample_study(29, 9)
    assert d["architecture"] == "battery_electric" and d["objective"] == "range" and d["branches"] == {
        "drive": "geared"} and d["sweep"] == {"conditions.altitude": ["1846 m", "2146 m", "2446 m"]}
    rec = campaign_hybrid.solve_task({"problem": d, "limit": 120.0})
    assert rec["kind"] == "sweep" and rec["study"]["status"] == "done"
    assert [p["point"]["conditions.altitude"] for p in rec["points"]] == [1846.0, 2146.0, 2446.0]
    assert [p["verdict"] for p in rec["points"]] == ["equal"] * 3
    for p in rec["points"]:
        assert p["study"]["status"] == p["single"]["status"] == "optimal"
        assert math.isclose(p["study"]["objective"], p["single"]["objective"], rel_tol=1e-9)
    ranges = [p["study"]["objective"] for p in rec["points"]]
    assert ranges[0] < ranges[1] < ranges[2] or ranges[0] > ranges[1] > ranges[2]  # monotone in altitude
    row = {"index": 9, "architecture": d["architecture"], **json.loads(json.dumps(rec))}
    text = bench.report([row], argparse.Namespace(seed=29, limit=120.0))
    assert "## Studies: 1 problems, 3 points" in text
    assert "| equal to its single solve (to 1e-09 relative) | 0 | 3 | 0 | 3 |" in text
    assert "Points not equal to their single solve" in text and text.rstrip().endswith("- none")



@pytest.mark.slow
def test_a_series_hybrid_study_every_point_equals_its_single_solve():
    """Campaign problem 10 (slow: ~5 s quiet, 12 s loaded; the battery-electric study above is its fast
    sibling): a 3-point payload sweep of a series-hybrid fuel-mass mission with the battery share free, each
    point equal to its single solve to 1e-9 relative, the fuel growing with the payload."""
    d = campaign_hybrid.sample_study(29, 10)
    assert d["architecture"] == "series_hybrid" and d["objective"] == "fuel_mass" and "payload" in d["sweep"]
    rec = campaign_hybrid.solve_task({"problem": d, "limit": 180.0})
    assert [p["verdict"] for p in rec["points"]] == ["equal"] * 3
    fuel = [p["study"]["objective"] for p in rec["points"]]
    assert fuel[0] < fuel[1] < fuel[2]

def test_study_point_problems_and_verdicts():
    """A front's point is its problem with the epsilon bound a constraint, a sweep's its payload or altitude set,
    each with every digit; the verdict of a point against its single solve by closed cases (min and max)."""
    d = campaign_hybrid.sample_study(29, 8)
    assert d["pareto"] == {"versus": "gross_mass", "points": 3} and d["objective"] == "range"
    one = campaign_hybrid.point_dict(d, {"epsilon.gross_mass": 812.3456789012345})
    assert "pareto" not in one and one["constraints"] == ["gross_mass <= 812.3456789012345 kg"]
    assert problem_from_dict(one).options().constraints == (("gross_mass", "<=", 812.3456789012345),)
    sw = campaign_hybrid.sample_study(29, 10)
    p = problem_from_dict(campaign_hybrid.point_dict(sw, {"payload": 71.12345678901234}))
    assert p.payload == 71.12345678901234 and not p.sweep
    v = campaign_hybrid.point_verdict
    ok = {"status": "optimal", "objective": 100.0}
    assert v(ok, ok, "min") == ("equal", 0.0)
    assert v({"status": "optimal", "objective": 100.05}, ok, "min")[0] == "close"
    kind, gain = v({"status": "optimal", "objective": 100.2}, ok, "min")
    assert kind == "worse" and math.isclose(gain, -0.2 / 100.0, rel_tol=1e-12)
    assert v({"status": "optimal", "objective": 100.2}, ok, "max")[0] == "better"
    assert v({"status": "infeasible", "objective": None}, ok, "min") == ("infeasible", None)
    assert v(ok, {"status": "time limit"}, "min") == ("single infeasible", None)
    # near an objective of 0 the absolute floor decides (campaign problem 210: 50.2 against 50.8 microseconds
    # of maximum hover, "1 % worse"): within 1 ms of hover it is close, beyond it worse as before
    tiny = {"status": "optimal", "objective": 5.077262507997845e-05}
    floor = campaign_hybrid.abs_tol("hover_time")
    assert floor == 1e-3 and campaign_hybrid.abs_tol("gross_mass") == 1e-3 and campaign_hybrid.abs_tol("range") == 0.03
    assert v({"status": "optimal", "objective": 5.0239730891710264e-05}, tiny, "max")[0] == "worse"
    assert v({"status": "optimal", "objective": 5.0239730891710264e-05}, tiny, "max", floor)[0] == "close"
    assert v({"status": "optimal", "objective": 5.077e-05 - 2e-3}, tiny, "max", floor)[0] == "worse"
    assert v({"status": "optimal", "objective": 100.2}, ok, "min", floor)[0] == "worse"  # relative still rules
    # the default against its alternatives: the same floor
    d, alt = {"status": "optimal", "objective": 0.0, "sense": "max"}, {"status": "optimal", "objective": 5e-4,
                                                                         "sense": "max"}
    assert campaign_hybrid.verdict(d, {"a": alt}) == ("worse", "a")
    assert campaign_hybrid.verdict(d, {"a": alt}, floor) == (None, "a")
    assert campaign_hybrid.verdict(d, {"a": {**alt, "objective": 2e-3}}, floor) == ("worse", "a")


def test_done_when_counts_the_issues_criterion():
    """The report's Done-when line: met with 1000 series-hybrid and 1000 other problems, 4 of 1000 defaults worse
    (under 0.5 %), all on one committed code; not met with 5 worse, a study point worse or better than its single
    solve, a repeat that differs, rows of two codes or of uncommitted code."""
    def rows(arch, n, worse=0, code="a" * 40):
        return [{"architecture": arch, "default": {}, "verdict": "worse" if i < worse else None,
                 "repeat": {"same": True}, "code": code} for i in range(n)]

    ok = rows("series_hybrid", 1000, worse=4) + rows("battery_electric", 500) + rows("ic_engine", 500)
    assert bench.done_when(ok) == []
    assert bench.done_when(ok[1:]) == ["999 series-hybrid problems (< 1000)"]
    five = rows("series_hybrid", 1000, worse=5) + ok[1000:]
    assert bench.done_when(five) == ["series-hybrid defaults worse by > 0.1 % in 5 of 1000 (not under 0.5 %)"]
    study = {"architecture": "ic_engine", "code": "a" * 40, "study": {"status": "done"},
             "points": [{"verdict": "equal"}, {"verdict": "close"}, {"verdict": "worse"}, {"verdict": "none feasible"}]}
    assert bench.done_when([*ok, study]) == [
        "1 study points not equal to their single solve (by > 0.1 %, or feasible on one side only)"]
    # a point better than its single solve is the single solve's miss (study 1730 at 016c5fc), as is one
    # feasible where its single solve is not
    study["points"] += [{"verdict": "better"}, {"verdict": "single infeasible"}]
    assert bench.done_when([*ok, study]) == [
        "3 study points not equal to their single solve (by > 0.1 %, or feasible on one side only)"]
    differ = [{**ok[0], "repeat": {"same": False}}, *ok[1:]]
    assert bench.done_when(differ) == ["1 repeats that differ"]
    assert bench.done_when([*ok[:-1], {**ok[-1], "code": "b" * 40}])[0].startswith("not all on one committed code")
    assert bench.done_when([{**r, "code": "a" * 40 + "+dirty"} for r in ok])[0].startswith("not all on one")


def test_commits_that_change_no_answer_file_are_one_code():
    """Rows of two commits whose package and harness are the same files (7bafa3d changed only results/ and
    d1a405c only tests/ of this repository's history, both after 470048e) are one code for the Done-when line and
    --resume; a commit with uncommitted changes is a code of its own."""
    a, b = "7bafa3db3bf3dd9f011ce37cd742a791a47663f4", "d1a405caf39becae6c9e08ead47ec9a31cb1460a"
    if bench._answer_ids(a) is None or bench._answer_ids(b) is None:
        pytest.skip("this clone holds no history back to 7bafa3d")
    assert bench.answers_of({"code": a}) == bench.answers_of({"code": b}) != a
    rows = [{"architecture": "series_hybrid", "default": {}, "verdict": None, "repeat": {"same": True},
             "code": c} for c in (a, b)]
    assert not any(m.startswith("not all on one") for m in bench.done_when(rows))
    assert bench.check_versions(rows[:1], b, Path("x.jsonl"), False) is None
    assert bench.answers_of({"code": a + "+dirty"}) == a + "+dirty"  # uncommitted: a code of its own
    ids = bench._answer_ids(a).split()[1].split("/")
    assert len(ids) == 2 and all(len(i) == 12 for i in ids)


def test_resume_refuses_rows_of_other_code_unless_allowed(tmp_path, capsys):
    """Each log row records its code; --resume of a log with rows of other code is refused (exit 2, a message
    naming the log, the versions and --allow-mixed, nothing written) unless --allow-mixed: then the problems
    not in the log (on two workers: a battery-electric one and a study) are appended with their code and the
    report lists every version."""
    code = bench.code_version()
    assert code.startswith("hybridopt ") or len(code.split("+")[0]) == 40
    rows = [{"index": 0, "code": "0" * 40}, {"index": 1, "code": code}, {"index": 2}]
    msg = bench.check_versions(rows, code, Path("x.jsonl"), False)
    assert msg is not None and "x.jsonl" in msg and f"{'0' * 40}: 1 rows" in msg and "not recorded: 1 rows" in msg
    assert "--allow-mixed" in msg
    assert bench.check_versions(rows, code, Path("x.jsonl"), True) is None
    assert bench.check_versions(rows[1:2], code, Path("x.jsonl"), False) is None
    log, out = tmp_path / "log.jsonl", tmp_path / "report.md"
    log.write_text(json.dumps({"index": 0, "architecture": "ic_engine", "code": "0" * 40, "workers": 2, "nice": 19,
                               "class": "hang"}) + "\n")
    assert bench.main(["--resume", "--problems", "0", "--log", str(log), "--output", str(out)]) == 2
    assert "--allow-mixed" in capsys.readouterr().err and not out.exists()
    other_seed = tmp_path / "seed.jsonl"  # another seed's problems are other problems: refused, allowed or not
    other_seed.write_text(json.dumps({"index": 0, "architecture": "series_hybrid", "code": code, "seed": 3}) + "\n")
    assert bench.main(["--resume", "--allow-mixed", "--problems", "0", "--log", str(other_seed), "--output",
                       str(out)]) == 2
    assert "seed [3]; this run is seed 29" in capsys.readouterr().err and not out.exists()
    script = str(Path(bench.__file__))
    # allowed: two workers solve a battery-electric problem and a study beside the other code's row
    run = subprocess.run([sys.executable, script, "--resume", "--allow-mixed", "--only", "0,1,9", "--workers", "2",
                          "--log", str(log), "--output", str(out)], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    rows = [json.loads(line) for line in log.read_text().splitlines()]
    assert [r["index"] for r in rows[:1]] == [0] and sorted(r["index"] for r in rows[1:]) == [1, 9]
    assert all(r["code"] == code and r["workers"] == 2 for r in rows[1:])
    assert [p["verdict"] for p in next(r for r in rows if r["index"] == 9)["points"]] == ["equal"] * 3
    text = out.read_text()
    assert f"`{'0' * 40}` (1 problems)" in text and f"`{code}` (2 problems)" in text
    assert "in 2 worker(s) at nice" in text and "Problems whose worker was killed or died" in text
    assert "120 s limit a solve" in text and "seed 29, 3 problems finished" in text
    assert "## battery electric: 1 problems" in text and "## Studies: 1 problems, 3 points" in text


def test_the_uniform_campaign_report_points_to_the_mission_campaign():
    """results/reliability.md (benchmarks/reliability.py) carries the paragraph on the mission campaign as its
    generator writes it, linking a report that exists; --pointer-only's splice inserts it before the Done-when
    paragraph of a report without one, replaces an old one and leaves every other line as it was."""
    import reliability as uniform

    root = Path(__file__).resolve().parents[1]
    text = (root / "results" / "reliability.md").read_text()
    assert text.count(uniform.POINTER_MARK) == 1 and uniform.MISSION_POINTER in text
    assert "(reliability_hybrid.md)" in uniform.MISSION_POINTER
    assert (root / "results" / "reliability_hybrid.md").exists()
    assert uniform.with_pointer(text) == text
    without = text.replace(uniform.MISSION_POINTER + "\n\n", "")
    assert uniform.POINTER_MARK not in without and uniform.with_pointer(without) == text
    old = text.replace(uniform.MISSION_POINTER, uniform.POINTER_MARK + " an older wording.")
    assert uniform.with_pointer(old) == text
    fresh = uniform.report({"n": 0, "seed": 0, "wall_time": 0.0, "records": [], "sampled": [], "problems": []})
    assert fresh.index(uniform.MISSION_POINTER) < fresh.index("**Done when**")

