"""``result.yaml`` embeds the problem as solved (issue 26): every default filled in, and read back by the
loader to the same problem."""

from __future__ import annotations

import pytest

from hybridopt.inputs import shipped
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import problem_from_dict
from hybridopt.inputs.problem_doc import as_solved

#: one of each kind: canned range, missions (drop-off, reserve), conditions, a free hybrid, a real vehicle
SOME = ["quickstart", "mission_500lb_10km", "hybrid_mission_dropoff", "hot_and_high_series_hybrid",
        "section5_ic_engine", "fig66_69_hybrid_gamma", "vehicle_griff300", "table3_range"]


@pytest.mark.parametrize("name", SOME)
def test_the_problem_as_solved_reads_back_to_the_same_problem(name):
    _round_trip(name)


@pytest.mark.slow
def test_every_shipped_problem_reads_back():
    for name in shipped.names():
        if not hasattr(load_problem(shipped.resolve(name), allow_large_sweep=True), "problems"):
            _round_trip(name)


def _round_trip(name):
    p = load_problem(shipped.resolve(name), allow_large_sweep=True)
    q = problem_from_dict(as_solved(p))
    for field in ("architecture", "payload", "branch_spec", "objective", "sense", "constraints", "variants",
                  "overrides", "conditions", "multistart", "units", "mission_payload"):
        a, b = getattr(p, field), getattr(q, field)
        assert a == pytest.approx(b, rel=1e-9) if isinstance(a, float) else a == b, field
    assert q.design.keys() == p.design.keys()
    for k, spec in p.design.items():
        assert _spec(q.design[k]) == pytest.approx(_spec(spec), rel=1e-9), k
    if p.mission is not None:
        assert [_seg(s) for s in q.mission.segments] == [_seg(s) for s in p.mission.segments]
    assert q.params == p.params


def _spec(spec):
    """A design entry in one form: an empty range is a fixed value; an initial value left to the start, absent."""
    if "fixed" in spec or spec.get("min") == spec.get("max"):
        return {"fixed": spec.get("fixed", spec.get("min"))}
    return {k: v for k, v in spec.items() if v is not None}


def _seg(s):
    return tuple(float(f"{v:.9g}") if isinstance(v, float) else v for v in vars(s).values())
