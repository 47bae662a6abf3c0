"""hybridopt.optimizer.chain: a mission's IPOPT derivatives by the chain rule through its segment start masses.

What must hold: the NLP IPOPT solves is the very one built without hubs (identical serialised function); the
chain-rule Jacobian and Hessian have CasADi's own sparsity and its values to rounding at random points; and a
solve reaches the same optimum by the same iterations as with CasADi's own derivatives."""

from __future__ import annotations

import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from hybridopt.inputs.loader import load_problem
from hybridopt.optimizer import chain as nlp_chain
from hybridopt.solvers import orchestrator as api

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from run import _mission_problem  # noqa: E402  (the issue-14 benchmark's 12-segment series-hybrid mission)


def _solver(problem, branch, hubs: bool, monkeypatch):
    api.clear_cache()
    with monkeypatch.context() as m:
        if not hubs:  # every point flown at its running-sum mass itself: CasADi's own derivatives
            m.setattr(nlp_chain.Hubs, "at", lambda self, mass: mass)
        solver = api.problem_solver(problem, branch)
        solver.prepare(api._bounds(problem, branch, solver))
    api.clear_cache()
    return solver


@pytest.fixture(scope="module", params=["hybrid_12_segments", "section5_ic_engine.yaml",
                                        "fig73_75_be_dropoff.yaml"])
def solvers(request):
    problem = _mission_problem(12) if request.param == "hybrid_12_segments" else \
        load_problem(ROOT / "problems" / request.param)
    branch = problem.branches()[0]
    mp = pytest.MonkeyPatch()
    try:
        return problem, branch, _solver(problem, branch, True, mp), _solver(problem, branch, False, mp)
    finally:
        mp.undo()


def _serialised(solver) -> str:
    pr = solver._problem
    outputs = ca.vertcat(*[ca.SX(o[0]) for o in solver.nlp.outputs.values()])
    return ca.Function("nlp", [pr["x"], pr["p"]], [pr["f"], pr["g"], outputs]).serialize()


def test_the_posed_nlp_is_the_one_built_without_hubs(solvers):
    _, _, chained, plain = solvers
    assert chained.nlp.chain is not None and chained.nlp.chain.mu.shape[0] >= 1  # one per segment and point
    assert plain.nlp.chain is None
    assert _serialised(chained) == _serialised(plain)


def _instances(problem, branch, solver, frozen: bool):
    """The instance of the problem's bounds, or of an off-design pattern (every design unknown fixed: their
    rows not posed, their values parameters of the instance)."""
    bounds = dict(api._bounds(problem, branch, solver))
    if frozen:
        bounds.update({n: (solver.nlp.variables[n].init,) * 2 for n in solver.nlp.in_category("design")})
    solver.prepare(bounds)
    return solver._setup(solver.parameter_vector(), solver._p_side_values(solver.parameter_vector()), bounds).inst


@pytest.mark.parametrize("frozen", [False, True], ids=["design", "off-design"])
def test_chain_rule_derivatives_equal_casadis_own_at_random_points(solvers, frozen):
    problem, branch, chained, plain = solvers
    inst, own = (_instances(problem, branch, s, frozen) for s in (chained, plain))
    assert (inst.rows.size < inst.n_g) == frozen  # the frozen closure's rows are checked, not posed
    assert inst._cold.fn.get_function("nlp_jac_g").is_a("MXFunction")  # the chain rule's, not CasADi's SX one
    nx, npar, ng = inst._problem["x"].shape[0], inst._problem["p"].shape[0], inst._problem["g"].shape[0]
    x0 = chained._x0[inst.free]
    p0 = np.concatenate([chained._p0, chained._x0[inst.fixed]])
    rng = np.random.default_rng(14)
    for name in ("nlp_jac_g", "nlp_hess_l"):
        mine, theirs = inst._cold.fn.get_function(name), own._cold.fn.get_function(name)
        last = mine.n_out() - 1
        assert mine.sparsity_out(last) == theirs.sparsity_out(last)  # IPOPT sees the same structure
        for _ in range(5):
            args = [x0 * (1 + 0.2 * rng.standard_normal(nx)), p0 * (1 + 0.05 * rng.standard_normal(npar))]
            if name == "nlp_hess_l":
                args += [rng.standard_normal(), rng.standard_normal(ng)]
            a = np.array(mine(*args)[last].nonzeros()) if last else np.array(mine(*args).nonzeros())
            b = np.array(theirs(*args)[last].nonzeros()) if last else np.array(theirs(*args).nonzeros())
            assert np.isfinite(b).all() and b.size >= 20
            # rounding only: 1e-12 of each entry (or of the largest, for entries that are sums cancelling to ~0)
            np.testing.assert_array_less(np.abs(a - b), 1e-12 * np.maximum(np.abs(b), 1e-3 * np.abs(b).max()))


def test_the_same_optimum_by_the_same_iterations(solvers):
    problem, branch, chained, plain = solvers
    pv = api.problem_parameters(problem)
    out = []
    for solver in (chained, plain):
        sol = solver.solve(pv, bounds=api._bounds(problem, branch, solver))
        assert sol.success
        out.append((sol.objective, sol.iterations, np.array([sol.values[v] for v in solver.nlp.variables])))
    (fa, ia, xa), (fb, ib, xb) = out
    assert ia == ib
    assert fa == pytest.approx(fb, rel=1e-10)
    np.testing.assert_allclose(xa, xb, rtol=1e-8, atol=1e-10)
