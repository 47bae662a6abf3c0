"""The report's range problems fly their cruise nodes from one recorded point block (hybridopt.flight.NodeTemplates):
each node replayed with its own starting values and scales. The NLP must be the one the direct route (every node
declared by its own point block) poses, row for row, and its optimum the same."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest

from hybridopt import flight
from hybridopt.api import parameter_values
from hybridopt.architectures import ic_engine as ic
from hybridopt.architectures import series_hybrid as sh
from hybridopt.architectures.ic_engine import nlp as ic_nlp
from hybridopt.architectures.series_hybrid import nlp as sh_nlp
from hybridopt.nlp import NLP
from hybridopt.parameters import DeSmidt2020 as P

LB = 0.45359237
CASES = [(sh, sh_nlp, sh.Branch(4, "geared", "geared")), (sh, sh_nlp, sh.Branch(4, "direct", "geared")),
         (ic, ic_nlp, ic.Branch("H")), (ic, ic_nlp, ic.Branch("X"))]


def both_routes(A, module, branch, monkeypatch: pytest.MonkeyPatch):
    """The range solver of ``branch`` built with one recorded cruise node and by the direct route (every node
    its own point block), with the number of point blocks each build declared."""
    calls: list[str] = []
    block = A.point_block

    def counted(nlp, tag, *args, **kw):
        calls.append(tag)
        return block(nlp, tag, *args, **kw)

    monkeypatch.setattr(A, "point_block", counted)
    shared = A.build(branch, A.Options())
    n_shared = len(calls)
    monkeypatch.setattr(module, "NodeTemplates", lambda: flight.NodeTemplates(share=False))
    direct = A.build(branch, A.Options())
    return shared, direct, n_shared, len(calls) - n_shared


@pytest.mark.parametrize(("A", "module", "branch"), CASES, ids=lambda c: getattr(c, "name", None))
def test_range_problem_poses_the_direct_routes_nlp_and_optimum(A, module, branch, monkeypatch):
    shared, direct, n_shared, n_direct = both_routes(A, module, branch, monkeypatch)
    nodes = A.Options().fuel_nodes if A is sh else A.Options().cruise_nodes
    # K cruise nodes: one point block recorded and replayed, K by the direct route
    assert (n_shared, n_direct) == (1, nodes) and nodes >= 3
    a, b = shared.nlp, direct.nlp
    assert list(a.variables) == list(b.variables)
    # each node's own starting values and scales (its numeric trim), not the first node's
    assert [(v.scale, v.lb, v.ub, v.init) for v in a.variables.values()] == \
        [(v.scale, v.lb, v.ub, v.init) for v in b.variables.values()]
    inits = [a.variables[f"cruise.{k}.induced_velocity"].init for k in range(nodes)]
    assert len(set(inits)) == nodes
    assert [(g.name, g.start, g.stop, g.scale, g.equality) for g in a.groups.values()] == \
        [(g.name, g.start, g.stop, g.scale, g.equality) for g in b.groups.values()]
    assert list(a.outputs) == list(b.outputs) and list(a.checks) == list(b.checks)
    pv = parameter_values(P, 400 * LB)
    p = shared.parameter_vector(pv)
    rng = np.random.default_rng(5)
    for x in (shared._x0, shared._x0 * (1 + 0.1 * rng.standard_normal(shared._x0.size))):
        out_a, g_a = shared._point_values(x, p)
        out_b, g_b = direct._point_values(x, p)
        np.testing.assert_array_equal(g_a, g_b)  # the same operations on the same operands: bit for bit
        np.testing.assert_array_equal(out_a, out_b)
    sa, sb = shared.solve(pv), direct.solve(pv)
    assert sa.status == sb.status == "optimal"
    # one NLP solved twice (tol 1e-10; the Hessians differ in rounding only): the same optimum
    assert sa.objective == pytest.approx(sb.objective, rel=1e-9)
    for name in ("range", "gross_mass", "fuel_mass", "cruise_speed"):
        assert sa[name] == pytest.approx(sb[name], rel=1e-9)


# the tracing of starting values on a toy point block ---------------------------------------------------------
class _Toy:
    """An architecture reduced to a point block whose scales are computed from its starting values."""

    NAME = "toy"

    @staticmethod
    def point_block(nlp, tag, d, mass, speed, mode, branch, options, P, guess):
        x = nlp.variable(f"{tag}.x", guess["x"], scale=2.0 * max(guess["x"], 1.0) ** 2)
        nlp.equal(f"{tag}.balance", x * x - mass * speed, scale=guess["x"] ** 2 + 1.0)
        return {"fuel_flow": 0.01 * x, "scale_seen": 3.0 - guess["x"] / 4}


class _Leaky(_Toy):
    """A point block that puts a starting value inside an expression: it cannot be shared."""

    NAME = "leaky"

    @staticmethod
    def point_block(nlp, tag, d, mass, speed, mode, branch, options, P, guess):
        x = nlp.variable(f"{tag}.x", guess["x"])
        nlp.equal(f"{tag}.balance", x - guess["x"] * mass, scale=1.0)
        return {"fuel_flow": 0.01 * x}


def _nodes(A, guesses, share=True):
    nlp = NLP("toy")
    m, v = nlp.variable("m", 10.0), nlp.variable("v", 3.0)
    templates = flight.NodeTemplates(share=share)
    d: dict[str, float] = {}
    pts = [templates.point(nlp, A, f"n.{k}", d, m * (1 - 0.1 * k), v, "cruise", None, None, None, g)
           for k, g in enumerate(guesses)]
    return nlp, pts, templates


def test_traced_starting_values_give_each_node_its_own_scales():
    guesses = [{"x": 4.0}, {"x": 2.5}, {"x": 0.5}]  # the third takes max(x, 1) the other way: declared directly
    calls: list[str] = []
    block = _Toy.point_block

    class Counted(_Toy):
        @staticmethod
        def point_block(nlp, tag, *args):
            calls.append(tag)
            return block(nlp, tag, *args)

    nlp, pts, _ = _nodes(Counted, guesses)
    assert calls == ["\x00node", "n.2"]  # recorded once; the node whose comparison differs declared itself
    for k, g in enumerate(guesses):
        var = nlp.variables[f"n.{k}.x"]
        assert var.init == g["x"]
        assert var.scale == 2.0 * max(g["x"], 1.0) ** 2  # 32, 12.5, 2
        assert nlp.groups[f"n.{k}.balance"].scale == g["x"] ** 2 + 1.0
        assert pts[k]["scale_seen"] == 3.0 - g["x"] / 4
    direct, dpts, _ = _nodes(_Toy, guesses, share=False)
    f = ca.Function("f", [ca.vertcat(*nlp._x)], [ca.vertcat(*nlp._g)])
    fd = ca.Function("f", [ca.vertcat(*direct._x)], [ca.vertcat(*direct._g)])
    x = np.array([1.1, 0.9, 0.7, 1.3, 2.1])
    np.testing.assert_array_equal(np.asarray(f(x)), np.asarray(fd(x)))


def test_a_starting_value_inside_an_expression_is_declared_directly():
    calls: list[str] = []
    block = _Leaky.point_block

    class Counted(_Leaky):
        @staticmethod
        def point_block(nlp, tag, *args):
            calls.append(tag)
            return block(nlp, tag, *args)

    nlp, _, templates = _nodes(Counted, [{"x": 4.0}, {"x": 2.5}])
    # the recording refused (a traced value met a CasADi symbol), then every node by its own block
    assert calls == ["\x00node", "n.0", "n.1"]
    assert list(templates.traced.values()) == [None]
    g = ca.Function("g", [ca.vertcat(*nlp._x)], [ca.vertcat(*nlp._g)])
    # node 1's own starting value 2.5 in its row, x1 - 2.5 * 0.9 m, at m = 10 and x1 = 2.5 (the unknowns scaled
    # by their starting values: 1 each)
    assert float(g([1.0, 1.0, 0.0, 1.0])[1]) == pytest.approx(2.5 - 2.5 * 0.9 * 10.0, rel=1e-15)


def test_traced_value_refuses_every_use_but_arithmetic_and_comparison():
    conds: list = []
    t = flight._Traced(lambda g: g["a"], 2.0, conds)
    assert (t * 3 + 1).fn({"a": 5.0}) == 16.0 and (1 / t).fn({"a": 4.0}) == 0.25 and (-t).value == -2.0
    assert (t < 3.0) is True and conds[0][0]({"a": 7.0}) is False  # the condition re-evaluated for a node
    for use in (float, math.sqrt, str, bool, lambda v: f"{v:.3g}", lambda v: ca.SX.sym("s") * v):
        with pytest.raises((TypeError, NotImplementedError)):
            use(t)
