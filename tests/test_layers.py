"""Layering rules of issue 10 for the modules split so far: plotting only in plotting code, the size limits, the
validation package's public names, and the mission builder's flight-order bookkeeping."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

from hybridopt.architectures import battery_electric as be
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.inputs.problem import load_problem
from hybridopt.missions import mission as M
from hybridopt.solvers.orchestrator import parameter_values

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "hybridopt"
# every module of the package (issue 10's rule, once the god modules were split)
SPLIT = sorted(PACKAGE.rglob("*.py"))


def _imports_matplotlib(path: Path) -> bool:
    for node in ast.walk(ast.parse(path.read_text())):
        names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
            [node.module or ""] if isinstance(node, ast.ImportFrom) else []
        if any(n == "matplotlib" or n.startswith("matplotlib.") for n in names):
            return True
    return False


def test_matplotlib_is_imported_only_by_plotting_modules():
    importers = {p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py") if _imports_matplotlib(p)}
    assert importers and all(name.startswith("output/plots/") for name in importers), importers


def test_architectures_and_missions_load_no_plotting_library():
    code = ("import sys, hybridopt.architectures.matching, hybridopt.architectures.series_hybrid, "
            "hybridopt.missions.mission, "
            "hybridopt.solvers.orchestrator; print('matplotlib' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


@pytest.mark.parametrize("path", SPLIT, ids=lambda p: p.relative_to(PACKAGE).as_posix())
def test_functions_stay_short(path):
    """No function over 80 lines (a module may be longer than 500 lines when it is one idea)."""
    src = path.read_text()
    long = {n.name: n.end_lineno - n.lineno + 1 for n in ast.walk(ast.parse(src))
            if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef) and n.end_lineno - n.lineno + 1 > 80}
    assert not long, long


def test_validation_package_keeps_its_public_names():
    from hybridopt import validation

    for name in ("validate", "closest", "CLOSEST", "CLOSEST_LABEL", "PENDING", "ARCHS", "transmission_rows",
                 "battery_electric_rows", "ic_engine_rows", "series_hybrid_rows", "section5_rows"):
        assert hasattr(validation, name), name
    be_p = validation.closest(load_problem(ROOT / "problems" / "fig14_15_gearing_range.yaml"))
    assert be_p.variants["induced_velocity_equation"] == "as_printed"
    assert be_p.params.motor_copper_coeff == pytest.approx(0.658)
    ic = load_problem(ROOT / "problems" / "fig39_ic_range_vs_fuel.yaml")
    # the IC engine has no electric motor: the copper coefficient override is not applied to it
    assert validation.closest(ic).params.motor_copper_coeff == ic.params.motor_copper_coeff


def test_transmission_rows_reproduce_table_4(tmp_path):
    from hybridopt.validation import transmission_rows

    rows = {r["id"]: r for r in transmission_rows(tmp_path)}
    assert list(rows) == ["R1", "R2", "R3"]
    assert "ratios 0.96" in rows["R1"]["model"] and rows["R1"]["verdict"].startswith("reproduced")
    assert {p.name for p in tmp_path.glob("*.png")} == {"fig31_transmission.png", "fig32a_H_ratios.png",
                                                         "fig33a_X_ratios.png"}


def test_mission_state_is_carried_from_segment_to_segment():
    """Unknowns declared in flight order, one radius for every radius leg, the payload drop carried to the
    landing mass, the segment times summed and the reserve kept in the charge bound."""
    segs = (M.Segment("hover"), M.Segment("cruise", distance="max"), M.Segment("payload_change", mass_change=-45.0),
            M.Segment("cruise", distance="radius"), M.Segment("cruise", distance="radius", speed=25.0),
            M.Segment("reserve", energy_fraction=0.1))
    s = M.build("battery_electric", be.Branch(4, True), be.Options(), M.Mission(segs), P, objective="range",
                guess={"payload_mass": 181.0, "battery_mass": 800.0})
    free = [v for v in s.nlp.variables if v.startswith("mission") and v.split(".")[-1] in
            ("duration", "speed", "distance", "radius")]
    assert free == ["mission.0.hover.duration", "mission.1.cruise.speed", "mission.1.cruise.distance",
                    "mission.3.cruise.speed", "mission.radius"]
    assert list(s.nlp.groups)[-1] == "mission.battery_charge"
    assert list(s.nlp.checks) == ["mission.2.payload_change.payload on board >= 0"]
    pv = {**parameter_values(P, 181.0), "mission.payload": 100.0}
    for hover in (300.0, 3000.0):  # within the charge less the reserve, then beyond it
        x = {"mission.0.hover.duration": hover, "mission.1.cruise.speed": 30.0, "mission.1.cruise.distance": 9e3,
             "mission.3.cruise.speed": 20.0, "mission.radius": 4e3}
        out = s.evaluate(x, pv)
        assert out["landing_mass"] == pytest.approx(out["takeoff_mass"] - 45.0, rel=1e-12)
        assert out["mission_time"] == pytest.approx(hover + 9e3 / 30.0 + 4e3 / 20.0 + 4e3 / 25.0, rel=1e-12)
        assert out["range"] == pytest.approx(9e3) and out["radius"] == pytest.approx(4e3)
        used = out["mission.battery_charge_used"]
        excess = s.residuals(x, pv)["mission.battery_charge"]  # charge per cell beyond 90 % of the capacity
        assert excess == pytest.approx(max(0.0, used - 0.9) * P.cell_capacity, rel=1e-9, abs=1e-9)
        assert (excess > 0) == (hover > 1000.0)


_PHYSICS_IMPORTS = {"hybridopt.util.elementary", "hybridopt.components.parameters", "hybridopt.util.units"}


@pytest.mark.parametrize("path", sorted((PACKAGE / "components").glob("*.py")), ids=lambda p: p.name)
def test_components_import_no_solver_or_orchestration(path):
    """Components are pure physics: they import the elementary-function shim, units, parameters and other
    components only (never nlp, solving, api, architectures, mission, problem files or plotting)."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("hybridopt"):
            mods = [f"hybridopt.{a.name}" for a in node.names] if node.module == "hybridopt" else [node.module]
            for mod in mods:
                assert mod.startswith(("hybridopt.util", "hybridopt.components")), (path.name, mod)
        if isinstance(node, ast.Import):
            for a in node.names:
                assert not a.name.startswith("hybridopt") or a.name in _PHYSICS_IMPORTS, (path.name, a.name)


def test_quantity_registry_is_the_one_source_of_kinds_and_dimensions():
    """kind_of covers every output of every architecture's NLP with a known kind; the architectures'
    QUANTITIES dimensions are the registry's; parameter kinds follow their units."""
    from hybridopt import architectures
    from hybridopt.architectures import blocks
    from hybridopt.util import quantities

    for name in architectures.names():
        arch = architectures.get(name)
        br = arch.branches()[0]
        solver = arch.build(br, arch.make_options("range"))
        for out, (_, kind, _) in solver.nlp.outputs.items():
            assert kind in quantities.KINDS, (name, out, kind)
        for q, dim in arch.QUANTITIES.items():
            assert dim == quantities.KINDS[quantities.kind_of(q)].dimension
    assert quantities.kind_of("mission.1.cruise.speed") == "speed"  # a flight speed, not a rotor speed
    assert quantities.kind_of("hover.rotor_speed") == "angular_speed"
    assert quantities.kind_of("cruise.3.tip_speed") == "tip_speed"
    assert quantities.kind_of_unit("1/h") == "c_rate" and quantities.kind_of_unit("m/s^2") == "acceleration"
    assert quantities.to_display(1609.344, "distance", "us") == pytest.approx((1.0, "mi"))
    assert quantities.label("payload", "mass", "si") == "payload [kg]" and quantities.label("n", "dimensionless") == "n"
    assert not hasattr(blocks, "_KINDS")
