"""The architecture interface: registration checks, optional defaults, the shipped architectures."""

from __future__ import annotations

import pickle
import types

import pytest

from hybridopt import architectures
from hybridopt.architectures import interface
from hybridopt.architectures import series_hybrid as sh
from hybridopt.components.parameters import DeSmidt2020

SHIPPED = ("battery_electric", "ic_engine", "series_hybrid")


@pytest.fixture
def registry():
    """Restore the registry after a test that registers architectures (other tests iterate ``names()``)."""
    modules, loaded = dict(interface._MODULES), dict(interface._LOADED)
    yield
    interface._MODULES.clear()
    interface._MODULES.update(modules)
    interface._LOADED.clear()
    interface._LOADED.update(loaded)


def _copy_of(name: str, drop: tuple[str, ...] = ()) -> types.ModuleType:
    """A new module with the required members of a shipped architecture, less ``drop``."""
    src = architectures.get(name).module
    mod = types.ModuleType(f"copy_of_{name}")
    for member in interface.REQUIRED:
        if member not in drop:
            setattr(mod, member, getattr(src, member))
    return mod


def test_a_module_lacking_members_is_refused_naming_every_one(registry):
    drop = ("design_block", "point_guess", "QUANTITIES")
    with pytest.raises(architectures.ArchitectureError) as e:
        architectures.register("incomplete", _copy_of("battery_electric", drop))
    msg = str(e.value)
    assert msg.startswith("architecture 'incomplete' lacks: ")
    for member in drop:
        assert f"{member} ({interface.REQUIRED[member].what})" in msg
    assert "design_block (the sizing closure block)" in msg
    assert "build" not in msg.split("lacks: ")[1]  # members it has are not named
    assert "incomplete" not in architectures.names()


def test_an_empty_module_is_told_every_required_member():
    found = architectures.problems(types.ModuleType("empty"))
    assert len(found) == 1
    assert all(f"{m} (" in found[0] for m in interface.REQUIRED)


def test_members_of_the_wrong_kind_and_unknown_energy_are_named(registry):
    mod = _copy_of("battery_electric")
    mod.OBJECTIVES = ["range"]
    mod.build = "not a function"
    mod.ENERGY = ("fuel", "hydrogen")
    with pytest.raises(architectures.ArchitectureError) as e:
        architectures.register("odd", mod)
    msg = str(e.value)
    assert "lacks" not in msg
    assert "OBJECTIVES (expected a mapping, got list)" in msg
    assert "build (expected a function, got str)" in msg
    assert "ENERGY must name one or more of ('fuel', 'battery'), got ('fuel', 'hydrogen')" in msg


def test_the_shipped_architectures_are_available():
    assert set(SHIPPED) <= set(architectures.names())


@pytest.mark.parametrize("name", architectures.names())
def test_every_shipped_architecture_passes_the_check(name):
    arch = architectures.get(name)
    assert isinstance(arch, architectures.Architecture)
    assert architectures.problems(arch.module) == []
    assert arch is architectures.get(name)  # checked once, then cached
    assert set(arch.SIZING_VARIABLES) <= set(arch.DESIGN_VARIABLES)
    assert set(arch.OBJECTIVES) <= set(arch.QUANTITIES)
    branches = arch.branches()
    assert branches and all(isinstance(b.name, str) and b.n_rotors >= 4 and isinstance(b.inactive, frozenset)
                            for b in branches)
    hash(arch.make_options(next(iter(arch.OBJECTIVES))))  # options key the solver cache


def test_optional_members_fall_back_to_their_defaults(registry):
    arch = architectures.register("minimal", _copy_of("battery_electric"))
    for member, (_, default) in interface.OPTIONAL.items():
        assert getattr(arch, member) is default
    assert arch.SWEEP_OUTPUTS == ()
    assert arch.SPEED_SWEEP_KEYS[0] == "range" and len(arch.SPEED_PANELS) == 4
    spec = {"n_rotors": (4,), "drive": ("geared",)}
    assert arch.adjust_branches(spec, {"gear_ratio": {"fixed": 1.0}}, explicit=set()) is spec
    with pytest.raises(AttributeError, match="architecture 'minimal' has no member 'NOT_A_MEMBER'"):
        _ = arch.NOT_A_MEMBER
    assert "minimal" in architectures.names()


def test_an_architecture_s_own_optional_members_win_over_the_defaults():
    arch = architectures.get("series_hybrid")
    assert arch.SWEEP_OUTPUTS is sh.SWEEP_OUTPUTS
    assert arch.SPEED_PANELS is sh.SPEED_PANELS
    spec = {"n_rotors": (4,), "stage_I": ("geared", "direct"), "stage_II": ("geared", "direct")}
    assert arch.adjust_branches(spec, {"gear_ratio_I": {"fixed": 1.0}}, explicit=set())["stage_I"] == ("direct",)
    assert architectures.get("battery_electric").SWEEP_OUTPUTS == ()


def test_an_architecture_pickles_by_name():
    arch = architectures.get("ic_engine")
    assert pickle.loads(pickle.dumps(arch)) is arch


def test_unknown_architecture_names_the_available_ones():
    with pytest.raises(KeyError, match="unknown architecture 'fuel_cell'; available: battery_electric"):
        architectures.get("fuel_cell")


def test_a_registered_architecture_solves_like_the_module_it_wraps(registry):
    """Adding an architecture is a module and one register call: the copy solves to the original's optimum."""
    copy = architectures.register("battery_copy", _copy_of("battery_electric"))
    orig = architectures.get("battery_electric")
    results = []
    for arch in (orig, copy):
        branch = arch.branches()[0]
        options = arch.make_options("range")
        solver = arch.build(branch, options, DeSmidt2020)
        start = arch.start_point(branch, {"battery_mass": 200.0}, 181.4, DeSmidt2020, options)
        sol = solver.solve({**DeSmidt2020.as_dict(), "payload_mass": 181.4}, x0=start)
        assert sol.success
        results.append(sol["range"])
    assert results[1] == pytest.approx(results[0], rel=1e-12)
    assert results[0] > 1e4  # a real range [m], not an empty solve
