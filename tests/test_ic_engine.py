"""IC-engine NLP (report Section 3): closure, trims and range against the reference procedure (Fig 24 on the
same components), optima against grid searches, the report's claims R14/R15 and Figs 40/41, node
convergence of the fuel integration (D7), sensitivities against finite differences, infeasible corners."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from hybridopt.architectures import ic_engine as ic
from hybridopt.components import engine, transmission
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.inputs.problem import problem_from_dict
from hybridopt.reference import ic_engine as ref
from hybridopt.solvers.orchestrator import get_solver, parameter_values
from hybridopt.solvers.orchestrator import solve as solve_problem
from hybridopt.util import units
from hybridopt.util.quantities import si_value, si_values

LB, MI = units.LB, units.MILE
H, X = ic.Branch("H"), ic.Branch("X")
ROOT = Path(__file__).resolve().parents[1]


def solver(branch=H, objective="range", **kw):
    return get_solver(branch, ic.Options(objective, **kw), guess={"payload_mass": 400 * LB, "fuel_mass": 15 * LB},
                      architecture="ic_engine")


def solve(branch=H, objective="range", payload=400 * LB, bounds=None, params=P, x0=None, **kw):
    return solver(branch, objective, **kw).solve(parameter_values(params, payload), bounds=bounds or {}, x0=x0)


def fixed(fuel_lb, ratio=None, speed=None):
    b = {"fuel_mass": (fuel_lb * LB,) * 2}
    if ratio is not None:
        b["overall_ratio"] = (ratio, ratio)
    if speed is not None:
        b["cruise_speed"] = (speed, speed)
    return b


# closure, trims and range equal the fixed point / root finding of the same components ------------------------
@pytest.mark.parametrize("branch", [H, X], ids=["H", "X"])
@pytest.mark.parametrize("ratio", [0.3, 0.45, 0.8])
@pytest.mark.parametrize("fuel_lb", [5.0, 50.0])
def test_closure_and_trims_equal_reference(branch, ratio, fuel_lb):
    sol = solve(branch, bounds=fixed(fuel_lb, ratio, 30.0))
    assert sol.status == "optimal"
    d = ic.close_design(fuel_lb * LB, 400 * LB, ratio, branch, P)
    assert d["converged"]
    # issue 4: NLP closure equals the fixed point (iterated to 1e-13) to 1e-8 relative
    assert sol["gross_mass"] == pytest.approx(d["gross_mass"], rel=1e-8)
    for k in ("engine_displacement", "engine_mass", "transmission_mass", "rotor_radius", "fuel_tank_mass",
              "structure_mass", "hover.engine_power", "hover.engine_speed", "hover.fuel_flow", "hover_endurance"):
        assert sol[k] == pytest.approx(float(d[k]), rel=1e-8), k
    # the jointly optimised split is the minimum-mass split (range only sees the split through the mass);
    # the mass is flat at the minimum, so the ratios agree to ~sqrt(solver tolerance): 1e-4
    names = ("stage_ratio_I", "stage_ratio_II", "stage_ratio_III")
    for k, r in zip(names, d["stage_ratios"], strict=True):
        assert sol[k] == pytest.approx(r, rel=1e-4), k
    c = ic.cruise_numeric(d, 30.0, branch, P)
    assert c["feasible"]
    # node trims (Eq 5 root, Eq 56, Eq 75) and the Simpson range are the same equations: 1e-8
    for k, node in enumerate(c["nodes"]):
        for q in ("induced_velocity", "collective", "throttle", "fuel_flow", "engine_power"):
            assert sol[f"cruise.{k}.{q}"] == pytest.approx(node[q], rel=1e-8), (k, q)
    assert sol["range"] == pytest.approx(c["range"], rel=1e-8)
    assert sol["cruise.flight_time"] == pytest.approx(c["flight_time"], rel=1e-8)


def test_closure_stable_root_and_mass_growth_match_reference_map():
    """closure.mass_growth is d(mass_sum)/dm of Fig 24's map (engine resized, split re-minimised): central
    differences of the reference map at its fixed point, step 1e-4 m (FD error ~1e-8): relative 1e-5."""
    sol = solve(H, bounds=fixed(15, 0.45, 30.0))
    d = ic.close_design(15 * LB, 400 * LB, 0.45, H, P)

    def mass_sum(m):
        h = ic.hover_point(m, 0.45, H, P)
        es = engine.size_displacement(float(h["engine_torque"]), float(h["engine_speed"]), P.throttle_hover)
        sp = transmission.minimum_mass_split(0.45, float(h["engine_power"]), float(h["engine_speed"]), "H")
        return float(ic.design_point(m, 15 * LB, 400 * LB, 0.45, sp.stage_ratios, es.displacement, H, P)["mass_sum"])

    m, h = d["gross_mass"], 1e-4 * d["gross_mass"]
    fd = (mass_sum(m + h) - mass_sum(m - h)) / (2 * h)
    assert sol["closure.mass_growth"] == pytest.approx(fd, rel=1e-5)
    assert 0 < sol["closure.mass_growth"] < 1  # the stable root: Fig 24's iteration contracts


def test_unstable_heavy_root_is_excluded():
    """Eq 55 has a second, unstable root at ~41 t for n = 0.4 (the transmission grows as m^1.5; Fig 24's
    iteration never converges to it). Started there at 70 m/s - far beyond the full-throttle speed of the real
    design - the NLP without the closure.stable_root bound returns a 13 t "optimum"; with it the point is
    infeasible and the violated group says why."""
    n, mf, mp = 0.4, 15 * LB, 400 * LB

    def heavy(m):
        h = ic.hover_point(m, n, H, P)
        es = engine.size_displacement(float(h["engine_torque"]), float(h["engine_speed"]), P.throttle_hover)
        sp = transmission.minimum_mass_split(n, float(h["engine_power"]), float(h["engine_speed"]), "H", n_starts=1)
        d = ic.design_point(m, mf, mp, n, sp.stage_ratios, es.displacement, H, P)
        return {**{k: float(v) for k, v in d.items()}, "gross_mass": m, "fuel_mass": mf,
                "engine_displacement": es.displacement}, sp.stage_ratios

    lo, hi = 2e4, 8e4  # bisection on mass_sum(m) - m, which changes sign at the heavy root
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if heavy(mid)[0]["mass_sum"] > mid else (mid, hi)
    d, split = heavy(lo)
    assert 3e4 < lo < 5e4 and d["mass_sum"] == pytest.approx(lo, rel=1e-9)
    x0 = {"zero_fuel_mass": lo - mf, "engine_displacement": d["engine_displacement"],
          **dict(zip(("stage_ratio_I", "stage_ratio_II", "stage_ratio_III"), split, strict=True))}
    for k, mk in enumerate(ic.node_masses(lo, mf, 5)):
        c = ic.cruise_node_numeric(d, mk, 70.0, H, P)
        assert c["feasible"]  # the heavy root could fly there
        x0.update({f"cruise.{k}.{q}": c[q] for q in ("induced_velocity", "collective", "throttle")})
    sol = solve(H, bounds=fixed(15, n, 70.0), x0=x0)
    assert sol.status == "infeasible"
    assert "closure.stable_root" in [name for name, _ in sol.violated]
    assert sol["closure.mass_growth"] > 1


# the optimum against grid searches of the reference ---------------------------------------------------------
@pytest.mark.parametrize("branch", [H, X], ids=["H", "X"])
def test_range_optimum_beats_grid_and_matches_refined_grid(branch):
    sol = solve(branch, bounds=fixed(15))
    assert sol.status == "optimal"
    ratios = np.linspace(0.25, 1.0, 16)
    g = ref.grid_optimum(400 * LB, branch, [15 * LB], ratios, "range")
    assert sol.objective >= g.best["range"] * (1 - 1e-9)  # issue 4: NLP >= best grid point (over n and speed)
    r = ref.refined_optimum(400 * LB, branch, [15 * LB], ratios, "range", levels=4, points=7)
    assert sol.objective == pytest.approx(r["range"], rel=1e-3)  # issue 4: within 0.1 % of a refined grid
    assert sol.objective >= r["range"] * (1 - 1e-9)
    assert sol["overall_ratio"] == pytest.approx(r["overall_ratio"], abs=0.01)  # refined n step 0.0016
    assert sol["cruise_speed"] == pytest.approx(r["cruise_speed"], rel=0.01)


def test_hover_endurance_optimum_matches_refined_grid():
    sol = solve(H, "hover_endurance", bounds=fixed(15))
    assert sol.status == "optimal"
    ratios = np.linspace(0.25, 1.0, 9)
    g = ref.grid_optimum(400 * LB, H, [15 * LB], ratios, "hover_endurance")
    assert sol.objective >= g.best["hover_endurance"] * (1 - 1e-9)
    r = ref.refined_optimum(400 * LB, H, [15 * LB], ratios, "hover_endurance", levels=4, points=5)
    assert sol.objective == pytest.approx(r["hover_endurance"], rel=1e-3)


@pytest.mark.parametrize("schedule", ["single", "per_node"])
def test_speed_schedules_equal_reference(schedule):
    """Both D7 cruise schedules at a fixed design equal the reference speed search (golden section to 1e-7
    in speed, range error quadratic in it): 1e-8; the per-node optimum is at least the single-speed one."""
    sol = solve(H, bounds=fixed(50, 0.45), cruise_speed_schedule=schedule)
    assert sol.status == "optimal"
    r = ref.max_range(50 * LB, 400 * LB, 0.45, H, P, schedule=schedule)
    assert sol["range"] == pytest.approx(r["range"], rel=1e-8)
    if schedule == "per_node":
        single = solve(H, bounds=fixed(50, 0.45))
        assert sol["range"] >= single["range"]
        v = [sol[f"cruise.{k}.speed"] for k in range(5)]
        assert v == pytest.approx(r["speed"], rel=1e-4)  # flat optimum: speeds to ~sqrt(tolerance)


# the report's IC-engine findings (MODEL_NOTES R14, R15; Figs 40/41) -------------------------------------------
@pytest.mark.parametrize("branch", [H, X], ids=["H", "X"])
@pytest.mark.parametrize("payload_lb", [200.0, 300.0, 400.0])
@pytest.mark.parametrize("fuel_lb", [5.0, 50.0])
def test_interior_optimum_overall_ratio(branch, payload_lb, fuel_lb):
    """Figs 34/35 (R14): for every payload and fuel load an interior optimum n exists."""
    sol = solve(branch, payload=payload_lb * LB, bounds=fixed(fuel_lb))
    assert sol.status == "optimal"
    assert not any("overall_ratio" in a for a, _ in sol.active)
    n = sol["overall_ratio"]
    assert 0.3 < n < 0.6
    for other in (0.85 * n, 1.2 * n):
        o = solve(branch, payload=payload_lb * LB, bounds=fixed(fuel_lb, other), x0=sol)
        assert not o.success or o.objective < sol.objective * (1 - 1e-4)


@pytest.mark.parametrize("fuel_lb", [5.0, 50.0])
@pytest.mark.parametrize("payload_lb", [200.0, 400.0])
def test_h_beats_x(fuel_lb, payload_lb):
    """Figs 34/35 (R14): H-type beats X-type at the same n and at their optima (lighter transmission, R2)."""
    for n in (0.35, 0.45, 0.7, 1.0):
        h = solve(H, payload=payload_lb * LB, bounds=fixed(fuel_lb, n))
        x = solve(X, payload=payload_lb * LB, bounds=fixed(fuel_lb, n))
        assert h.success and x.success
        assert h["range"] > x["range"] and h["transmission_mass"] < x["transmission_mass"]
    h = solve(H, payload=payload_lb * LB, bounds=fixed(fuel_lb))
    x = solve(X, payload=payload_lb * LB, bounds=fixed(fuel_lb))
    assert h.objective > x.objective * 1.01  # MODEL_NOTES R14: "H by a few %" (measured 2-3 %)


def test_range_grows_near_linearly_with_fuel():
    """Fig 39 (R15): the optimised X-type range grows monotonically and near-linearly with fuel capacity.

    W_f0 = 5..50 lb at W_p = 400 lb. "Near-linear" is judged by the R^2 of a straight-line fit > 0.995:
    the model's range per lb of fuel falls slowly as the extra fuel makes the vehicle heavier (measured
    R^2 = 0.9994, increments 25.2 -> 21.7 mi per 5 lb); a battery-like peak (Figs 14/15) would fail it badly.
    """
    fuel = np.linspace(5, 50, 10)
    s = solver(X)
    rng, prev = [], None
    for wf in fuel:
        sol = s.solve(parameter_values(P, 400 * LB), bounds=fixed(wf), x0=prev)
        assert sol.status == "optimal"
        rng.append(sol["range"] / MI)
        prev = sol
    rng = np.array(rng)
    assert np.all(np.diff(rng) > 0)
    fit = np.polyfit(fuel, rng, 1)
    r2 = 1 - np.sum((np.polyval(fit, fuel) - rng) ** 2) / np.sum((rng - rng.mean()) ** 2)
    assert r2 > 0.995


def _fig40_design():
    return fixed(50, 0.45)


def test_speed_of_minimum_fuel_flow_is_below_speed_of_maximum_range():
    """Figs 40a/41b: n = 0.45 H-type, W_f0 = 50 lb, W_p = 400 lb - the fuel flow is least at a lower speed
    than the range is largest. Both NLP optima equal the reference speed searches (speeds to 1e-5: flat)."""
    rng = solve(H, bounds=_fig40_design())
    ff = solve(H, ("cruise.fuel_flow", "min"), bounds=_fig40_design())
    assert rng.status == "optimal" and ff.status == "optimal"
    assert ff["cruise_speed"] < 0.8 * rng["cruise_speed"]  # measured 25.1 vs 40.2 m/s
    d = ic.close_design(50 * LB, 400 * LB, 0.45, H, P)
    assert ff["cruise_speed"] == pytest.approx(ref.fuel_flow_minimum(d, H, P)["speed"], rel=1e-5)
    assert rng["cruise_speed"] == pytest.approx(ref.max_range(50 * LB, 400 * LB, 0.45, H, P)["speed"], rel=1e-5)


def test_collective_falls_from_hover_value():
    """Fig 41a: the collective is theta_75,h = 10 deg in hover and falls as speed builds up (to ~7 deg near
    25 m/s for the Fig 40 design); lighter fuel nodes need less collective."""
    s = solver(H)
    prev = None
    thetas = []
    for v in (0.5, 5.0, 10.0, 15.0, 20.0, 25.0):
        sol = s.solve(parameter_values(P, 400 * LB), bounds={**_fig40_design(), "cruise_speed": (v, v)}, x0=prev)
        assert sol.status == "optimal"
        thetas.append(sol["cruise.collective"])
        nodes = [sol[f"cruise.{k}.collective"] for k in range(5)]
        assert all(b < a for a, b in zip(nodes, nodes[1:], strict=False))
        prev = sol
    assert thetas[0] == pytest.approx(math.radians(10.0), abs=math.radians(0.01))  # 0.5 m/s: hover to 0.01 deg
    assert all(b < a for a, b in zip(thetas, thetas[1:], strict=False))
    assert thetas[-1] < math.radians(7.5)
    opt = solve(H, bounds=_fig40_design())
    assert opt["cruise.collective"] < math.radians(9.0)


# node convergence of the fuel integration (D7) --------------------------------------------------------------
@pytest.mark.parametrize("schedule", ["single", "per_node"])
def test_range_converges_with_nodes(schedule):
    """Issue 4: relative change < 0.1 % from the default K = 5 to K = 9 (measured ~1e-9: Simpson on a smooth
    integrand over a few % of the mass)."""
    r = {k: solve(H, bounds=fixed(50), cruise_speed_schedule=schedule, cruise_nodes=k) for k in (3, 5, 9)}
    assert all(s.status == "optimal" for s in r.values())
    assert abs(r[9]["range"] / r[5]["range"] - 1) < 1e-3
    assert abs(r[9]["range"] / r[5]["range"] - 1) <= abs(r[5]["range"] / r[3]["range"] - 1) + 1e-12


# sensitivities ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["payload_mass", "structural_fraction", "fuel_lhv", "tip_speed_hover",
                                  "engine_power_density"])
def test_sensitivities_match_finite_differences(name):
    base = parameter_values(P, 400 * LB)
    s = solver(H)
    sol = s.solve(base, bounds=fixed(15))
    h = 1e-4 * base[name]
    up = s.solve({**base, name: base[name] + h}, bounds=fixed(15), x0=sol)
    dn = s.solve({**base, name: base[name] - h}, bounds=fixed(15), x0=sol)
    assert up.status == dn.status == "optimal"
    fd = (up.objective - dn.objective) / (2 * h)
    assert sol.sensitivities[name] == pytest.approx(fd, rel=1e-4)  # issue 4: relative 1e-4


def test_sensitivity_to_fixed_fuel_mass():
    s = solver(H)
    base = parameter_values(P, 400 * LB)
    mf = 15 * LB
    sol = s.solve(base, bounds=fixed(15))
    h = 1e-4 * mf
    up = s.solve(base, bounds={"fuel_mass": (mf + h,) * 2}, x0=sol)
    dn = s.solve(base, bounds={"fuel_mass": (mf - h,) * 2}, x0=sol)
    assert sol.sensitivities["fuel_mass"] == pytest.approx((up.objective - dn.objective) / (2 * h), rel=1e-4)


# infeasible corners -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("branch", [H, X], ids=["H", "X"])
def test_engine_infeasible_corner_is_reported(branch):
    """n = 0.1: the engine would turn so fast that no rising-branch engine gives the hover torque (D1)."""
    sol = solve(branch, bounds=fixed(15, 0.1))
    assert sol.status == "infeasible" and not sol.success
    names = [n for n, _ in sol.violated]
    assert any(n in ("hover.engine_sizing", "hover.engine_rising_branch") or n.endswith("throttle_limit")
               for n in names)
    d = ic.close_design(15 * LB, 400 * LB, 0.1, branch, P)
    assert not d["converged"] and d["reason"].startswith("engine")
    # building and starting at the corner does not raise either
    start = ic.start_point(branch, {"fuel_mass": 15 * LB, "overall_ratio": 0.1}, 400 * LB, P)
    assert all(math.isfinite(v) for v in start.values())


def test_infeasible_corner_through_a_problem_file():
    p = problem_from_dict({"architecture": "ic_engine", "payload": "400 lb",
                           "design": {"fuel_mass": "15 lb", "overall_ratio": 0.1}, "objective": "range"})
    res = solve_problem(p, speed_sweep=False)
    assert res.best is None and res.status == "infeasible"
    assert all(any(n.startswith("hover.engine") or "throttle" in n for n, _ in s.violated) for s in res.solutions)


# invariants and variants ------------------------------------------------------------------------------------
@pytest.mark.parametrize("branch", [H, X], ids=["H", "X"])
def test_physical_invariants_at_optimum(branch):
    sol = solve(branch, bounds=fixed(15))
    n_r = 4
    parts = (n_r * sol["rotor_mass"] + sol["engine_mass"] + sol["transmission_mass"] + sol["fuel_tank_mass"]
             + sol["structure_mass"])
    assert sol["empty_mass"] == pytest.approx(parts, rel=1e-12)
    assert sol["gross_mass"] == pytest.approx(parts + sol["fuel_mass"] + sol["payload_mass"], rel=1e-9)
    ratio = sol["stage_ratio_I"] * sol["stage_ratio_II"] * sol["stage_ratio_III"]
    assert ratio == pytest.approx(sol["overall_ratio"], rel=1e-9)
    assert all(P.stage_ratio_min - 1e-9 <= sol[k] <= P.stage_ratio_max + 1e-9
               for k in ("stage_ratio_I", "stage_ratio_II", "stage_ratio_III"))
    eta = 0.97**3
    assert sol["hover.engine_power"] == pytest.approx(n_r * sol["hover.rotor_power"] / eta, rel=1e-12)
    assert sol["hover.rotor_speed"] == pytest.approx(sol["overall_ratio"] * sol["hover.engine_speed"], rel=1e-12)
    for k in range(5):
        assert sol[f"cruise.{k}.tip_speed"] == pytest.approx(550 * units.FT, rel=1e-12)
        assert sol[f"cruise.{k}.engine_speed"] == pytest.approx(sol["hover.engine_speed"], rel=1e-12)
        assert 0 < sol[f"cruise.{k}.throttle"] <= 1 + 1e-9
        assert 0 < sol[f"cruise.{k}.engine_efficiency"] < 0.45
    assert sol["cruise.4.mass"] == pytest.approx(sol["gross_mass"] - sol["fuel_mass"], rel=1e-12)
    assert sol["hover.throttle"] == P.throttle_hover
    assert sol["hover.piston_speed"] <= engine.RISING_BRANCH_RATIO * P.piston_speed_torque * P.throttle_hover + 1e-9
    assert sol["hover_endurance"] == pytest.approx(sol["fuel_mass"] / sol["hover.fuel_flow"], rel=1e-12)


@pytest.mark.parametrize("variant", [{"induced_velocity_equation": "as_printed"}, {"drag_area_mass_unit": "lb"}])
def test_variants_agree_with_reference_at_fixed_design(variant):
    """V1/V6 are one switch each, honoured alike by the NLP and the reference node trims."""
    sol = solve(H, bounds=fixed(15, 0.45, 15.0), **variant)
    assert sol.status == "optimal"
    d = ic.close_design(15 * LB, 400 * LB, 0.45, H, P)
    c = ic.cruise_numeric(d, 15.0, H, P, induced_equation=variant.get("induced_velocity_equation", "derived"),
                          drag_in_lb=variant.get("drag_area_mass_unit") == "lb")
    assert sol["range"] == pytest.approx(c["range"], rel=1e-8)
    assert not math.isclose(sol["range"], solve(H, bounds=fixed(15, 0.45, 15.0))["range"], rel_tol=1e-3)


def test_fixed_split_is_honoured_and_costs_range():
    """The stage ratios are design variables a problem may fix; a split away from the minimum-mass one makes
    the transmission heavier and the range shorter."""
    free = solve(H, bounds=fixed(15, 0.45))
    forced = solve(H, bounds={**fixed(15, 0.45), "stage_ratio_I": (1.0, 1.0), "stage_ratio_II": (0.9, 0.9)})
    assert forced.status == "optimal"
    assert forced["stage_ratio_III"] == pytest.approx(0.45 / 0.9, rel=1e-9)
    assert forced["transmission_mass"] > free["transmission_mass"] and forced["range"] < free["range"]


def test_warm_start_reuses_solver_and_agrees_with_cold_start():
    s = solver(H)
    base = {**parameter_values(P, 300 * LB), "payload_mass": 310 * LB}
    prev = s.solve(parameter_values(P, 300 * LB), bounds=fixed(15))
    warm = s.solve(base, bounds=fixed(15), x0=prev)
    cold = s.solve(base, bounds=fixed(15))
    assert warm.status == cold.status == "optimal"
    assert warm.objective == pytest.approx(cold.objective, rel=1e-10)
    assert solver(H) is s  # built once


# problem files ----------------------------------------------------------------------------------------------
def test_shipped_problem_file_solves_via_cli(tmp_path, capsys):
    from hybridopt.commands.main import main

    out = tmp_path / "out"
    assert main(["solve", str(ROOT / "problems" / "ic_engine_400lb.yaml"), "--output", str(out)]) == 0
    text = capsys.readouterr().out
    assert "H-type" in text and "X-type" in text and "range" in text
    data = yaml.safe_load((out / "result.yaml").read_text())
    assert data["status"] == "optimal" and data["best_branch"] == "H-type"
    best = next(b for b in data["branches"] if b["branch"] == "H-type")
    r = si_value(best["values"]["range"])
    assert 60 * MI < r < 100 * MI  # measured 77.7 mi (n = 0.39, 78 kt)
    sweep = data["speed_sweep"]
    assert max(x for x in si_values(sweep["range"]) if x == x) <= r * (1 + 1e-6)
    assert (out / "performance_vs_speed.png").stat().st_size > 1000


# missions (the design block and operating-point block shared with hybridopt.missions.mission) ------------------------
def test_single_cruise_mission_is_the_range_problem():
    """One 'cruise: max' segment with the full tank on the same 5 nodes is exactly the Section 3 range (same
    equations, one more variable - the fuel burned - bounded by the fuel loaded): 1e-8; a free hover burns the
    whole tank at a falling mass, so it outlasts the constant-mass hover endurance of the design point."""
    from hybridopt.missions import mission as M

    b = fixed(15, 0.45)
    pv = {**parameter_values(P, 400 * LB), "mission.payload": 400 * LB}
    guess = {"payload_mass": 400 * LB, "fuel_mass": 15 * LB}
    plain = solve(H, bounds=b)
    mis = M.build("ic_engine", H, ic.Options(), M.Mission((M.Segment("cruise", distance="max"),), nodes=5), P,
                  objective="range", guess=guess).solve(pv, bounds=b)
    assert mis.status == "optimal"
    assert mis["range"] == pytest.approx(plain["range"], rel=1e-8)
    assert mis["fuel_used"] == pytest.approx(15 * LB, rel=1e-8)
    hov = M.build("ic_engine", H, ic.Options(), M.Mission((M.Segment("hover"),), nodes=5), P,
                  objective="hover_time", guess=guess).solve(pv, bounds=b)
    assert hov.status == "optimal"
    assert plain["hover_endurance"] < hov["hover_time"] < 1.05 * plain["hover_endurance"]
