"""Issue 29: every study point equals its single solve. A sweep, a Pareto front and a map of a small series-hybrid
mission: each point's answer is the problem of that point solved by itself (``solve_branch``, to 1e-9), solved
here after the study, on its solvers (the study's order and neighbours cannot change it)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from hybridopt.inputs import map_axes
from hybridopt.inputs.compare import comparison_from_dict
from hybridopt.inputs.problem import problem_from_dict
from hybridopt.solvers import orchestrator as api
from hybridopt.trades import archmap, studies

#: a short hybrid mission (1 min hover, 10 km) at 500 m, minimum gross mass
MISSION = {"architecture": "series_hybrid", "payload": "300 kg", "conditions": {"altitude": "500 m"},
           "branches": {"n_rotors": 4, "stage_I": "direct", "stage_II": "geared"},
           "mission": [{"hover": "1 min"}, {"cruise": {"distance": "10 km", "name": "outbound"}}],
           "objective": "gross_mass"}
#: its battery share fixed (no family to solve: the fast case) or free (the "no battery" family solved too)
FIXED = {**MISSION, "design": {"battery_power_fraction": 0.3}}
FREE = {**MISSION, "design": {"battery_power_fraction": {"min": 0, "max": 0.9, "initial": 0}}}


def _single(spec: dict, **changes) -> float:
    """The objective of the problem file ``spec`` with ``changes`` solved by itself."""
    p = problem_from_dict({**spec, **changes})
    sol = api.solve_branch(p, p.branches()[0])
    assert sol.success
    return sol.objective


def _altitude(spec: dict, payload: float, altitude: float) -> float:
    """:func:`_single` at ``payload`` [kg] and ``altitude`` [m]."""
    return _single(spec, payload=f"{payload!r} kg", conditions={"altitude": f"{altitude!r} m"})


def _sweep_equals_singles(spec: dict) -> dict:
    """A payload sweep at 280 and 320 kg: each point equals its single solve (1e-9); the singles by
    (payload, altitude)."""
    rows = studies.run_sweep(problem_from_dict(spec), {"payload": ["280 kg", "320 kg"]}).rows
    assert [r["status"] for r in rows] == ["optimal", "optimal"]
    singles = {(r["payload"], 500.0): _altitude(spec, r["payload"], 500.0) for r in rows}
    for r in rows:
        assert r["objective"] == pytest.approx(singles[r["payload"], 500.0], rel=1e-9)
    return singles


def test_a_sweep_of_a_problem_with_families_is_its_single_solves():
    """The battery share free (families: each point the default strategy of its own problem, the neighbour's
    warm start a second candidate): the sweep's points are their single solves."""
    _sweep_equals_singles(FREE)


@pytest.mark.parametrize("spec", [FIXED, pytest.param(FREE, marks=pytest.mark.slow)], ids=["share-fixed", "share-free"])
def test_every_sweep_and_map_point_equals_its_single_solve(spec):
    """A payload sweep and a payload x altitude map (snake order: each cell after a neighbour)."""
    singles = _sweep_equals_singles(spec)
    cmp = comparison_from_dict({**spec, "architecture": ["series_hybrid"],
                                "design": {"series_hybrid": spec["design"]},
                                "branches": {"series_hybrid": spec["branches"]}})
    x = map_axes.resolve(map_axes.Ctx(), "x", cmp, "payload", ["280 kg", "320 kg"])
    y = map_axes.resolve(map_axes.Ctx(), "y", cmp, "conditions.altitude", "500m:1500m:2")
    res = archmap.run_map(cmp, x, y, workers=1)
    assert len(res.rows) == 4 and all(r["series_hybrid.status"] == "optimal" for r in res.rows)
    for r in res.rows:
        single = singles.get((r["x"], r["y"])) or _altitude(spec, r["x"], r["y"])
        assert r["series_hybrid.objective"] == pytest.approx(single, rel=1e-9), (r["x"], r["y"])


@pytest.mark.parametrize("spec", [FIXED, pytest.param(FREE, marks=pytest.mark.slow)], ids=["share-fixed", "share-free"])
def test_every_pareto_point_equals_its_single_solve(spec):
    """A gross mass vs fuel mass front: each point is its epsilon problem solved by itself (the default
    strategy on the front's solver, after the front), and that problem as a problem file with the constraint
    ``fuel_mass <= bound`` gives the same gross mass (1e-6: another NLP of the same optimum)."""
    problem = problem_from_dict(spec)
    res = studies.pareto(problem, "fuel_mass", sense="min", points=3)
    rows = [r for r in res.rows if r["status"] == "optimal"]
    assert len(rows) == 3
    options = replace(problem.options(), epsilon=(("fuel_mass", "<="),))
    branch = problem.branches()[0]
    eps = "epsilon.fuel_mass"
    for r in rows:
        sol = api.solve_branch(problem, branch, options=options, parameters={eps: r[eps]})
        assert r["objective"] == pytest.approx(sol.objective, rel=1e-9)
    middle = rows[1]
    as_file = _single(spec, constraints=[f"fuel_mass <= {middle[eps]!r} kg"])
    assert middle["objective"] == pytest.approx(as_file, rel=1e-6)


@pytest.mark.parametrize(("payload", "fuels", "branch", "fuel", "expected"), [
    ("100 lb", ["5 lb", "10 lb"], "N_r=4, I geared, II geared", 10, 129872.79),
    # the fast-engine start's points: before it, at stage I direct both rows (the neighbour's warm start) beat
    # their single solves by 1.45 % and 1.46 % (measured)
    ("200 lb", ["15 lb", "20 lb"], "N_r=4, I direct, II geared", 20, 133995.189)])
def test_a_sweep_point_outside_families_is_its_single_solve(payload, fuels, branch, fuel, expected):
    """Fig 54 under the closest reading (battery share 0: no family, every point of a validate study): each
    point starts from its single solve's first start, the neighbour's warm start a second candidate, so
    each row is its single solve (1e-9). From the neighbour alone, 97 of its 160 points were 1.3-2.8 %
    short (measured): at 100 lb and 10 lb of fuel, stage I and II geared, 128.10 km against 129.87 km."""
    from pathlib import Path

    from hybridopt.inputs.loader import load_problem
    from hybridopt.trades.study_points import point_problem
    from hybridopt.validation.common import closest

    p = closest(load_problem(Path(__file__).resolve().parents[1] / "problems" / "fig54_hybrid_range_vs_fuel.yaml"))
    res = studies.run_sweep(p, {"payload": [payload], "fuel_mass": fuels})
    branches = {b.name: b for b in p.branches()}
    assert len(res.rows) == 8 and all(r["status"] == "optimal" for r in res.rows)
    for r in res.rows:
        single, held = point_problem(p, {"payload": r["payload"], "fuel_mass": r["fuel_mass"]})
        sol = api.solve_branch(single, branches[r["branch"]], parameters=held)
        assert r["objective"] == pytest.approx(sol.objective, rel=1e-9), r["branch"]
    assert res.column("range", branch, fuel_mass=fuel * 0.45359237)[0] == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("name", ["hybrid_400lb", "fig17_18_ratio_range", "fig39_ic_range_vs_fuel"])
def test_a_problems_start_is_its_builds_declared_start(name):
    """Without a mission, :func:`hybridopt.solvers.orchestrator.problem_start` is the architecture's
    ``start_point`` at the problem's initial values (no build): exactly what a build with them declares."""
    from pathlib import Path

    from hybridopt.inputs.loader import load_problem

    p = load_problem(Path(__file__).resolve().parents[1] / "problems" / f"{name}.yaml")
    branch = p.branches()[0]
    built = p.arch.build(branch, p.options(), p.params, guess=p.initial(branch))
    declared = {n: float(v.init) for n, v in built.nlp.variables.items()}
    assert api.problem_start(p, branch) == declared
