"""Reliability (issue 11): random valid problems over the documented ranges never crash, always end with a
definite status, name why when they fail, and are physically consistent when they succeed; multi-start 8
agrees with the default; every parameter override is honoured whatever was built before.

The property tests draw problems with :func:`hybridopt.trades.campaign.sample_problem` (the campaign's sampler,
benchmarks/reliability.py); a failing example prints its seed and its problem dict (reproduce it with
``sample_problem(np.random.default_rng(seed))``).
"""

from __future__ import annotations

import collections
import math
from types import SimpleNamespace

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from hybridopt import architectures
from hybridopt.inputs.problem import problem_from_dict
from hybridopt.solvers import orchestrator as api
from hybridopt.trades import campaign
from hybridopt.trades.campaign import classify, consistency, disagreement, sample_problem, with_multistart

DEFINITE = ("optimal", "acceptable", "infeasible", "failed")
SEEDS = st.integers(min_value=0, max_value=2**32 - 1)
# a seed is not a size: shrinking it only solves more problems, so the failing seed is reported as drawn
NO_SHRINK = [Phase.explicit, Phase.reuse, Phase.generate]


def _solve(d):
    """Validate and solve a problem dict from an empty solver cache (as a fresh run); exceptions escape."""
    api.clear_cache()
    problem = problem_from_dict(d)
    return problem, api.solve(problem, speed_sweep=False)


def _check_outcome(seed: int) -> None:
    d = sample_problem(np.random.default_rng(seed))
    where = f"seed {seed}: {yaml.safe_dump(d, default_flow_style=True, sort_keys=False, width=1e9).strip()}"
    try:
        problem, result = _solve(d)
    except Exception as e:  # no exception may escape; say which problem raised it
        raise AssertionError(f"{where}: {type(e).__name__}: {e}") from e
    assert result.status in DEFINITE, where
    rec = classify(problem, result)
    if result.status in ("optimal", "acceptable"):
        assert rec["class"] == "success", f"{where}: {rec['issues']}"
    else:
        assert not rec["unnamed_branches"], f"{where}: no reason given for {rec['unnamed_branches']}"


# the sampler ------------------------------------------------------------------------------------------------
def test_sampler_only_produces_problems_the_validator_accepts():
    for i in range(400):
        d = sample_problem(np.random.default_rng([11, i]))
        problem_from_dict(d)  # raises ProblemError on anything invalid


def test_sampler_covers_the_documented_ranges():
    """Over 600 draws: all architectures, payloads 100..1000 lb, fixed/free/bounded variables, missions,
    off-design cases, overrides, variants, constraints, branch lists and multi-start all occur."""
    draws = [sample_problem(np.random.default_rng([12, i])) for i in range(600)]
    archs = collections.Counter(d["architecture"] for d in draws)
    assert set(archs) == set(architectures.names()) and min(archs.values()) > 150
    payloads = [float(d["payload"].split()[0]) for d in draws]
    assert 100 <= min(payloads) < 150 and 950 < max(payloads) <= 1000
    for key in ("mission", "off_design", "overrides", "variants", "constraints", "branches", "solver"):
        assert sum(key in d for d in draws) >= 10, key
    specs = [v for d in draws for v in d.get("design", {}).values()]
    assert any(v == "free" for v in specs) and any(isinstance(v, dict) for v in specs)
    assert any(isinstance(v, str | float) and v != "free" for v in specs) and 1.0 in specs
    objectives = {(d["architecture"], d["objective"]) for d in draws if "mission" not in d}
    assert objectives == {(a, o) for a in architectures.names() for o in architectures.get(a).OBJECTIVES}
    assert {"range", "radius", "hover_time", "gross_mass"} <= {d["objective"] for d in draws if "mission" in d}
    ov = [v for d in draws for k, v in d.get("overrides", {}).items() if k == "generator_copper_coeff"]
    assert ov and all(0.25 <= v <= 0.658 for v in ov)


def test_sampler_is_reproducible_and_honours_the_architecture():
    a = sample_problem(np.random.default_rng([3, 7]))
    assert a == sample_problem(np.random.default_rng([3, 7]))
    assert a != sample_problem(np.random.default_rng([3, 8]))
    for name in architectures.names():
        assert sample_problem(np.random.default_rng(5), name)["architecture"] == name


# the campaign's own machinery --------------------------------------------------------------------------------
QUICK = {"architecture": "battery_electric", "payload": "400 lb", "branches": {"drive": "direct"}}


def test_consistency_check_accepts_a_solution_and_rejects_a_perturbed_one():
    problem, result = _solve(QUICK)
    sol = result.best
    assert consistency(problem, sol) == []
    bad = SimpleNamespace(**{**vars(sol), "x_scaled": sol.x_scaled * 1.01})
    issues = consistency(problem, bad)
    assert any(i.startswith("constraint group") for i in issues)
    wrong_mass = SimpleNamespace(**{**vars(sol), "values": {**sol.values, "gross_mass": -1.0}})
    assert any("gross_mass" in i for i in consistency(problem, wrong_mass))


def test_disagreement_rules():
    ok = {"status": "optimal", "objective": 100.0, "sense": "max"}
    assert disagreement(ok, {**ok, "objective": 100.05}) is None  # within 0.1 %
    assert disagreement(ok, {**ok, "objective": 100.2}) == "better"
    assert disagreement({**ok, "sense": "min"}, {**ok, "objective": 99.0, "sense": "min"}) == "better"
    assert disagreement({"status": "infeasible"}, ok) == "feasible"
    assert disagreement(ok, {"status": "failed"}) is None
    assert with_multistart({"solver": {"verbose": False}})["solver"] == {"verbose": False, "multistart": 8}


def test_a_failure_without_violations_or_reason_is_unnamed():
    assert not campaign._reason(SimpleNamespace(violated=[], extra={}))
    assert not campaign._reason(SimpleNamespace(violated=[], extra={"diagnosis": []}))
    assert campaign._reason(SimpleNamespace(violated=[("closure", 1.0)], extra={}))
    assert campaign._reason(SimpleNamespace(violated=[], extra={"reason": "restoration failed"}))


def test_runner_times_out_replaces_the_worker_and_solves_in_a_child():
    hung = campaign.run_tasks([QUICK, QUICK], workers=1, timeout=0.05)
    assert [r["class"] for r in hung] == ["hang", "hang"]
    rec = campaign.run_case(QUICK, timeout=120)
    assert rec["class"] == "success" and rec["status"] == "optimal" and rec["objective"] > 0


# the properties the project keeps ---------------------------------------------------------------------------
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True,
          phases=NO_SHRINK, database=None)
@given(SEEDS)
def test_random_valid_problems_solve_cleanly(seed):
    """No exception, a definite status, a named reason for every non-success, every success consistent."""
    _check_outcome(seed)


@pytest.mark.slow
@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow], phases=NO_SHRINK)
@given(SEEDS)
def test_random_valid_problems_solve_cleanly_long(seed):
    _check_outcome(seed)


def _agreement(seeds) -> None:
    bad = []
    for seed in seeds:
        d = sample_problem(np.random.default_rng([2024, seed]))
        default, multi = campaign.evaluate(d), campaign.evaluate(with_multistart(d))
        kind = disagreement(default, multi)
        if kind or "crash" in (default["class"], multi["class"]):
            bad.append((seed, default["class"], multi["class"], kind, default.get("objective"),
                        multi.get("objective")))
    assert not bad, f"multi-start 8 disagrees or crashes (seed, default, multistart, kind, objectives): {bad}"


def test_multistart_8_agrees_with_the_default_on_a_fixed_sample():
    _agreement(range(10))


@pytest.mark.slow
def test_multistart_8_agrees_with_the_default_on_a_larger_sample():
    _agreement(range(10, 110))


def test_build_time_parameter_overrides_are_honoured_after_a_default_build():
    """overrides: {stage_ratio_max: 1.0} must bind even when the default IC solver was built first in the
    same process (issue 11: the solver cache kept the default's stage I ratio; the design bounds 0.2..2 of
    the stage ratios also replace the parameter's bound at solve time)."""
    base = {"architecture": "ic_engine", "payload": "400 lb", "branches": {"layout": "H"}}
    api.clear_cache()
    default = api.solve(problem_from_dict(base), speed_sweep=False).best
    limited = api.solve(problem_from_dict({**base, "overrides": {"stage_ratio_max": 1.0}}), speed_sweep=False).best
    assert default["stage_ratio_I"] > 1.0 + 1e-3  # the default optimum uses an overdrive stage I
    assert limited["stage_ratio_I"] <= 1.0 + 1e-6
    assert not math.isclose(limited.objective, default.objective, rel_tol=1e-6)
