"""Studies visit a full-factorial grid in snake order (hybridopt.util.grids): every point is warm-started from a
neighbour one step away, never from the far end of the row before, and the rows come back in raster order (the
last name fastest). Before, a two-name sweep's first point of each row followed the last point of the row
before: on the series hybrid's closest reading (MODEL_NOTES V1+V5+V6+V7) such a jump from (400 lb, 5 lb fuel) to
(100 lb, 10 lb) reached the other generator family's optimum, and the whole row after it followed that family."""

from __future__ import annotations

import itertools
from dataclasses import replace
from pathlib import Path

import pytest

from hybridopt.inputs.loader import load_problem
from hybridopt.solvers import orchestrator as api
from hybridopt.trades import studies
from hybridopt.trades.archmap import Axis, grid
from hybridopt.util import grids, units

ROOT = Path(__file__).resolve().parents[1]
LB = units.LB


@pytest.mark.parametrize("sizes", [[5], [3, 4], [2, 3, 4], [4, 1, 3], [1, 1], [2, 2, 2, 2]])
def test_snake_visits_every_index_once_each_one_step_from_the_last(sizes):
    order = grids.snake(sizes)
    assert sorted(order) == list(itertools.product(*(range(n) for n in sizes)))
    assert order[0] == (0,) * len(sizes)
    for a, b in itertools.pairwise(order):
        assert sum(abs(i - j) for i, j in zip(a, b, strict=True)) == 1  # one step in one index
    if len(sizes) == 1:
        assert order == [(i,) for i in range(sizes[0])]


def test_snake_of_an_empty_axis_and_of_no_axes():
    assert grids.snake([3, 0]) == []
    assert grids.snake([]) == [()]  # as itertools.product(): one point, no names


def test_the_maps_grid_is_the_snake():
    x, y = Axis("payload", (), "mass", (1.0, 2.0, 3.0)), Axis("d", (), "length", (10.0, 20.0))
    assert grid(x, y) == [(0, 0), (1, 0), (2, 0), (2, 1), (1, 1), (0, 1)]


def test_raster_sorted_restores_the_full_factorial_order_per_group():
    axes = {"a": [3.0, 1.0], "b": [0.5, 0.25, 0.125]}
    points = grids.snake_points(axes)
    rows = [{**p, "branch": br, "k": i} for br in ("y", "x") for i, p in enumerate(points)]
    out = grids.raster_sorted(rows, axes, ["x", "y"])
    expected = [dict(zip(axes, c, strict=True)) for c in itertools.product(*axes.values())]
    assert [{n: r[n] for n in axes} for r in out] == expected * 2
    assert [r["branch"] for r in out] == ["x"] * 6 + ["y"] * 6


def _walk(points: list[dict[str, float]], axes: dict[str, list[float]]) -> list[int]:
    """Grid steps between consecutive points (1: a neighbour)."""
    pos = [[axes[n].index(p[n]) for n in axes] for p in points]
    return [sum(abs(i - j) for i, j in zip(a, b, strict=True)) for a, b in itertools.pairwise(pos)]


@pytest.fixture
def seen(monkeypatch) -> list[dict[str, float]]:
    """The points a study solves, in the order it solves them (each point's NLP inputs are computed once per
    point, before its solve: ``studies._point_inputs``, whichever start the point is then solved from)."""
    out: list[dict[str, float]] = []
    inputs = studies._point_inputs

    def spy(problem, solver, base_bounds, point):
        out.append(dict(point))
        return inputs(problem, solver, base_bounds, point)
    monkeypatch.setattr(studies, "_point_inputs", spy)
    return out


def test_a_two_name_sweep_is_solved_as_a_neighbour_walk_and_returned_in_raster_order(seen):
    p = load_problem(ROOT / "problems" / "quickstart.yaml")
    axes = {"payload": [100 * LB, 250 * LB, 400 * LB], "battery_mass": [300 * LB, 600 * LB, 900 * LB]}
    p = replace(p, sweep=axes)
    res = studies.run_sweep(p, workers=1)
    n_br = len(p.branches())
    assert len(seen) == 9 * n_br
    for b in range(n_br):  # each branch's points: one continuation, every step to a neighbour
        assert _walk(seen[9 * b:9 * (b + 1)], axes) == [1] * 8
    expected = [dict(zip(axes, c, strict=True)) for c in itertools.product(*axes.values())]
    for b, br in enumerate(p.branches()):
        rows = res.rows[9 * b:9 * (b + 1)]
        assert [r["branch"] for r in rows] == [br.name] * 9
        assert [{n: r[n] for n in axes} for r in rows] == expected
    # each row is the optimum of its point: a cold solve there agrees (IPOPT tolerance)
    for r in res.rows[:9]:
        one = api.solve_branch(replace(p, payload=r["payload"], sweep={},
                                       design={**p.design, "battery_mass": {"fixed": r["battery_mass"]}}),
                               p.branches()[0])
        assert one.objective == pytest.approx(r["objective"], rel=1e-7)


def test_a_three_objective_front_walks_its_epsilon_grid(seen):
    p = load_problem(ROOT / "problems" / "quickstart.yaml")
    res = studies.pareto(p, ["hover_endurance", "gross_mass"], points=9)
    names = ["epsilon.hover_endurance", "epsilon.gross_mass"]
    for br in p.branches():
        walk = [s for s in seen if s[names[0]] in {r[names[0]] for r in res.rows if r["branch"] == br.name}]
        rows = [r for r in res.rows if r["branch"] == br.name]
        axes = {n: sorted({r[n] for r in rows}, key=[r[n] for r in rows].index) for n in names}
        assert len(walk) == len(rows) == 9
        assert _walk(walk, axes) == [1] * 8
        # the rows in raster order: the second bound fastest
        assert [(axes[names[0]].index(r[names[0]]), axes[names[1]].index(r[names[1]])) for r in rows] == \
            list(itertools.product(range(3), range(3)))


def test_an_off_design_sweep_walks_its_grid(monkeypatch):
    p = load_problem(ROOT / "problems" / "hybrid_mission_dropoff.yaml")
    design = api.solve_branch(p, p.branches()[0])
    case = dict(p.off_design[0])
    axes = {"payload": [200 * LB, 300 * LB, 400 * LB], "fuel_fraction": [0.5, 1.0]}
    case["sweep"] = axes
    seen, warm = [], []
    solve = api.solve_off_design

    def spy(problem, design, c, x0=None, **kw):
        # each point's single solve (from the design), then the previous point's warm start (issue 29)
        (seen if x0 is None else warm).append({n: c[n] for n in axes})
        return solve(problem, design, c, x0=x0, **kw)
    monkeypatch.setattr(api, "solve_off_design", spy)
    rows = api.off_design_sweep(p, design, case)
    assert _walk(seen, axes) == [1] * 5 and warm == seen[1:]
    assert [(r["payload"], r["fuel_fraction"]) for r in rows] == list(itertools.product(*axes.values()))
    assert all(r["status"] == "optimal" for r in rows)
