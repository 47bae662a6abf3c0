"""hybridopt.util.sx_ops: SX arithmetic through SX.binary/SX.unary builds the very same NLP as CasADi's operators.

The check is the strongest there is: every architecture's range NLP and two mission NLPs, built
once with the fast path and once with CasADi's own operators, serialise to the identical CasADi function of
(x, p) -> (f, g, outputs); and each elementary operation gives the node CasADi's operator gives."""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from hybridopt.inputs.loader import load_problem
from hybridopt.solvers import orchestrator as api
from hybridopt.util import elementary as _math
from hybridopt.util import sx_ops

PROBLEMS = Path(__file__).resolve().parents[1] / "problems"


def _serialised(problem_file: str) -> list[str]:
    problem = load_problem(PROBLEMS / problem_file)
    out = []
    for branch in problem.branches():
        api.clear_cache()
        solver = api.problem_solver(problem, branch)
        pr = solver._problem
        outputs = ca.vertcat(*[ca.SX(o[0]) for o in solver.nlp.outputs.values()])
        out.append(ca.Function("nlp", [pr["x"], pr["p"]], [pr["f"], pr["g"], outputs]).serialize())
    api.clear_cache()
    return out


@pytest.mark.parametrize("problem_file", ["quickstart.yaml", "ic_engine_400lb.yaml", "hybrid_400lb.yaml",
                                          "hybrid_mission_dropoff.yaml", "mission_500lb_10km.yaml"])
def test_the_fast_path_builds_the_identical_nlp(problem_file):
    fast = _serialised(problem_file)
    sx_ops.uninstall()
    try:
        slow = _serialised(problem_file)
    finally:
        sx_ops.install()
    assert len(fast) == len(slow) >= 1
    assert fast == slow


def test_each_operation_gives_casadis_node():
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    v = ca.SX.sym("v", 3)
    exprs = [lambda: x + y, lambda: x - 2.0, lambda: 3 * x, lambda: x / np.float64(1.5), lambda: 2.0 / x,
             lambda: x**2, lambda: x**0.5, lambda: 2.0**x, lambda: -x, lambda: x * 1.0, lambda: x + 0.0,
             lambda: x - x, lambda: v * 2.0, lambda: v * v, lambda: 1.0 - v, lambda: v * np.array([1.0, 2.0, 3.0]),
             lambda: _math.sqrt(x), lambda: _math.exp(x), lambda: _math.log(x), lambda: _math.sin(x),
             lambda: _math.cos(x), lambda: _math.tan(x), lambda: _math.arctan(x), lambda: _math.arctan2(y, x),
             lambda: _math.fmax(x, 0.5), lambda: _math.fmin(2.0, x)]
    fast = [str(e()) for e in exprs]
    sx_ops.uninstall()
    try:
        slow = [str(e()) for e in exprs]
    finally:
        sx_ops.install()
    assert fast == slow
    assert sx_ops._ORIGINAL  # installed again
