"""Issue 29: deterministic family starts (hybridopt.solvers.family_starts). The series hybrid's sizing closure
has two fixed points on Figs 66-69 under the closest reading (V1+V5+V6+V7, gamma_bpf = 0): the default start
(a rough sizing pass: the numeric twin does not close from its heavy first mass) led IPOPT to the heavier one
(387.6 kg, 502.8 rad/s: 9.17 mi at t_h = 6 min, 3.65 mi at 12 min); the closure from below reaches the lighter
one (357.5 kg, 522.8 rad/s), which the report's own sequential procedure (Fig 43 with the Fig 47 search)
finds too."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hybridopt.architectures.series_hybrid import numeric
from hybridopt.inputs.loader import load_problem
from hybridopt.solvers import orchestrator as api
from hybridopt.solvers import robust as solving
from hybridopt.solvers.family_starts import family_starts
from hybridopt.trades.study_points import point_problem
from hybridopt.util import units
from hybridopt.validation.common import closest

ROOT = Path(__file__).resolve().parents[1]


def _point(hover_time: float, share: float = 0.0) -> tuple:
    """The Figs 66-69 study's point (t_h, gamma_bpf) under the closest reading as its own problem."""
    p = closest(load_problem(ROOT / "problems" / "fig66_69_hybrid_gamma.yaml"))
    single, held = point_problem(p, {"hover_time": hover_time, "battery_power_fraction": share})
    return single, held, p.branches()[0]


@pytest.mark.parametrize(("hover_time", "miles"), [(360.0, 13.1595009), (720.0, 7.7664285)], ids=["6min", "12min"])
def test_fig66_points_reach_the_lighter_closure_as_single_solves(hover_time, miles):
    """The single solve (the default strategy) now reaches the lighter closure: 13.16 / 7.77 mi at 522.83 rad/s
    (measured, 1e-6), the optimum a start from the t_h = 9 min design reached before, instead of 9.17 / 3.65 mi
    at 502.79 rad/s; by the family start "generator speed from below", in two IPOPT solves."""
    single, held, branch = _point(hover_time)
    sol = api.solve_branch(single, branch, parameters=held)
    assert sol.success
    assert sol.values["range"] / units.MILE == pytest.approx(miles, rel=1e-6)
    assert sol.values["generator_speed"] == pytest.approx(522.83328, rel=1e-6)
    assert sol.values["gross_mass"] == pytest.approx(357.47390, rel=1e-6)
    assert sol.extra["start"] == "generator speed from below" and sol.extra["solves"] == 2


def test_the_family_start_takes_the_refined_fig47_speed():
    """t_h = 9 min, gamma_bpf = 0.05 (closest reading): the closure from below closes at 359 kg, where the coarse
    24-point Fig 47 scan's best speed (489.9 rad/s) led IPOPT back to the heavier optimum the default start
    reaches (409.83 kg, 496.03 rad/s, 7.16 km); at the refined scan's speed (golden section) the family start
    reaches the lighter one (350.35 kg, 535.92 rad/s, 18.42 km: the study's neighbours' family, measured 1e-6)."""
    single, held, branch = _point(540.0, 0.05)
    sol = api.solve_branch(single, branch, parameters=held)
    assert sol.success
    assert sol.values["range"] == pytest.approx(18416.6133, rel=1e-6)
    assert sol.values["generator_speed"] == pytest.approx(535.92178, rel=1e-6)
    assert sol.values["gross_mass"] == pytest.approx(350.34904, rel=1e-6)
    assert sol.extra["start"] == "generator speed from below"


def test_the_lighter_closure_is_the_sequential_designs_and_a_speed_grid_confirms_its_range():
    """Brute force of the same model at t_h = 6 min: the report's sequential procedure (Fig 43 fixed point with
    the Fig 47 search at every pass, from a light first mass) closes at the NLP's gross mass and generator
    speed (1e-6), and the numeric range of that design over a grid of single cruise speeds (0.25 m/s) is no
    better than the NLP's optimum and within 0.5 % of it (0.2 % measured: the grid and the numeric running-line
    scan), far above the heavier closure's 9.17 mi."""
    single, held, branch = _point(360.0)
    sol = api.solve_branch(single, branch, parameters=held)
    g = single.initial(branch)
    d = numeric.close_design(g["fuel_mass"], single.payload, 1.0, 1.0, 0.0, 360.0, branch, single.params,
                             search="min_egg", first_mass=300.0)
    assert d["converged"]
    assert d["gross_mass"] == pytest.approx(sol.values["gross_mass"], rel=1e-6)
    assert d["generator_speed"] == pytest.approx(sol.values["generator_speed"], rel=1e-6)
    variants = {"induced_equation": "as_printed", "drag_in_lb": True, "cap_torque": False}  # the closest reading
    ranges = [numeric.mission_numeric(d, v, branch, single.params, **variants)["range"]
              for v in np.arange(24.0, 29.0, 0.25)]  # the optimum: 26.37 m/s
    best = np.nanmax(ranges)
    assert best <= sol.values["range"] * (1 + 1e-6)
    assert best >= sol.values["range"] * (1 - 5e-3)  # the scans' resolution: 0.2 % measured


def test_a_closed_default_start_adds_no_family_start():
    """Where the default start's closure converges (the Section 5 hybrid, every branch), the closures from below
    and from above are its fixed point: no family start, no added IPOPT solve."""
    p = load_problem(ROOT / "problems" / "hybrid_400lb.yaml")
    for branch in p.branches():
        assert family_starts(p, branch, {"generator_speed"}) == []


def test_fig54_point_reaches_the_fast_engine_family_as_a_single_solve():
    """Fig 54 under the closest reading, 200 lb payload, 20 lb fuel, stage I direct, II geared: the default
    start (12.8 m/s WOT-equivalent piston speed, in the dip between the engine's two speed families) led IPOPT
    to the slow family's optimum (534.6 rad/s, hover v_pst 9.35 m/s: 132066.8 m, the single solve before), the
    study's neighbour to the fast one (794.8 rad/s: 133995.2 m, 1.46 % further). The fast-engine start
    (:func:`hybridopt.solvers.family_starts.fast_engine_start`, tried because that optimum hovers slow) gives the
    single solve the fast family's optimum. Brute force of the same NLP: the generator speed fixed over a grid
    (20 rad/s) is nowhere better, and the best grid point freed climbs to the single solve (1e-6)."""
    p = closest(load_problem(ROOT / "problems" / "fig54_hybrid_range_vs_fuel.yaml"))
    single, held = point_problem(p, {"payload": 200 * units.LB, "fuel_mass": 20 * units.LB})
    branch = {b.name: b for b in p.branches()}["N_r=4, I direct, II geared"]
    sol = api.solve_branch(single, branch, parameters=held)
    assert sol.success and sol.extra["start"] == "generator speed, engine above its max-power speed"
    assert sol.objective == pytest.approx(133995.189, rel=1e-6)
    assert sol.values["generator_speed"] == pytest.approx(794.7553, rel=1e-6)
    solver = api.problem_solver(single, branch)
    pv, bounds = {**api.problem_parameters(single), **held}, api._bounds(single, branch, solver)
    slow = solving.attempt(solver, pv, bounds, api._start(single, branch, single.initial(branch)), diagnose=False)
    assert slow.objective == pytest.approx(132066.844, rel=1e-6)  # the default start alone: the slow family
    grid = [solving.attempt(solver, pv, {**bounds, "generator_speed": (om, om)}, sol, diagnose=False)
            for om in np.arange(400.0, 821.0, 20.0)]
    best = max((s for s in grid if s.success), key=lambda s: s.objective)
    assert best.objective <= sol.objective * (1 + 1e-9)
    freed = solving.attempt(solver, pv, bounds, best, dual=False, diagnose=False)
    assert freed.objective == pytest.approx(sol.objective, rel=1e-6)
