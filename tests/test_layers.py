"""Layering rules: the documented order of the sub-packages and no import cycle, every import read, inside
functions too (issue 24); plotting only in plotting code, short functions, the validation package's public names,
components importing only physics, and the mission builder's flight-order bookkeeping (issue 10)."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

from hybridopt.architectures import battery_electric as be
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.inputs.loader import load_problem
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


_PHYSICS_IMPORTS = {"hybridopt.util.elementary", "hybridopt.util.units"}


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


# The layers (issue 24) ---------------------------------------------------------------------------------------
#: the documented order of docs/architecture.md: a module imports its own folder and the folders before it only
LAYERS = ("util", "components", "optimizer", "architectures", "reference", "missions", "inputs", "output",
          "solvers", "trades", "validation", "hot_and_high", "safety_study", "commands", "__main__")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in PACKAGE.rglob("*.py")}


def _targets(node: ast.AST) -> list[str]:
    """The package modules an import statement loads (``from a.b import c``: ``a.b.c`` where that is a module)."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names if a.name.split(".")[0] == "hybridopt"]
    if isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").split(".")[0] == "hybridopt":
        return [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in MODULES else node.module
                for a in node.names]
    return []


def import_graph(modules: dict[str, Path] = MODULES) -> dict[str, set[tuple[str, int]]]:
    """module -> {(imported module, line)}: every import statement of the file, inside functions too. The
    package root is no target: lower layers read only its ``__version__``, and it imports inside functions."""
    graph = {}
    for name, path in modules.items():
        graph[name] = {(t, n.lineno) for n in ast.walk(ast.parse(path.read_text())) for t in _targets(n)
                       if t not in (name, "hybridopt")}
    return graph


def layer(module: str) -> int:
    parts = module.split(".")
    return LAYERS.index(parts[1]) if len(parts) > 1 else len(LAYERS)  # the package root: the public API, on top


def downward(graph: dict[str, set[tuple[str, int]]]) -> list[str]:
    """The imports that point down the order (a module importing a later layer)."""
    return sorted(f"{m}:{line} imports {t}" for m, ts in graph.items() for t, line in ts if layer(t) > layer(m))


def cycles(graph: dict[str, set[tuple[str, int]]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan, iterative)."""
    edges = {m: sorted({t for t, _ in ts}) for m, ts in graph.items()}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found = []
    for root in sorted(edges):
        if root in index:
            continue
        work = [(root, iter(edges[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        x = stack.pop()
                        comp.append(x)
                        if x == v:
                            break
                    if len(comp) > 1:
                        found.append(sorted(comp))
            elif w not in index:
                index[w] = low[w] = len(index)
                stack.append(w)
                work.append((w, iter(edges.get(w, ()))))
            elif w in stack:
                low[v] = min(low[v], index[w])
    return found


def test_every_import_points_up_the_layers():
    assert downward(import_graph()) == []


def test_no_import_cycle_even_through_imports_inside_functions():
    assert cycles(import_graph()) == []


def test_the_layer_checks_catch_a_downward_import_and_a_cycle():
    graph = {"hybridopt.util.a": {("hybridopt.output.b", 3)}, "hybridopt.output.b": {("hybridopt.util.a", 5)},
             "hybridopt.util.c": set()}
    assert downward(graph) == ["hybridopt.util.a:3 imports hybridopt.output.b"]
    assert cycles(graph) == [["hybridopt.output.b", "hybridopt.util.a"]]


def test_every_folder_is_a_documented_layer():
    """Each folder of the package is a layer of the order, documented in docs/architecture.md in that order,
    with an ``__init__`` docstring that says what it holds; at most 12 modules directly in the package."""
    folders = sorted(p.parent.name for p in PACKAGE.glob("*/__init__.py"))
    assert set(folders) <= set(LAYERS), set(folders) - set(LAYERS)
    for folder in folders:
        assert ast.get_docstring(ast.parse((PACKAGE / folder / "__init__.py").read_text())), folder
    doc = (ROOT / "docs" / "architecture.md").read_text()
    rows = [line.split("|")[2].strip(" `/").removeprefix("hybridopt/").removesuffix(".py")
            for line in doc.splitlines() if line.startswith("| ") and "`hybridopt/" in line]
    assert [r for r in rows if r in LAYERS] == [x for x in LAYERS if x in rows] and set(folders) <= set(rows)
    assert len(list(PACKAGE.glob("*.py"))) <= 12
