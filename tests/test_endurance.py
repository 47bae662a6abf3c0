"""What ``hover_endurance`` counts per architecture (hybridopt.inputs.endurance), checked against the model's own
numbers, and comparisons refused where the architectures' figures mean different things (issue 27)."""

from __future__ import annotations

import pytest

from hybridopt import architectures
from hybridopt.commands.main import main
from hybridopt.components.parameters import Parameters
from hybridopt.inputs import endurance
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import ProblemError

CMP = "architecture: all\npayload: 400 lb\n"


def _design(name: str, **g: float) -> dict[str, float]:
    """The numeric twin's closed design at the default starting values (no solve)."""
    A = architectures.get(name)
    branch = A.branches()[0]
    return A.design_guess(branch, {**A.default_guess(branch), **g}, Parameters(), A.make_options())


@pytest.mark.parametrize("name,g", [("ic_engine", {}), ("series_hybrid", {"battery_power_fraction": 0.0}),
                                    ("series_hybrid", {"battery_power_fraction": 0.5})])
def test_fuel_architectures_hover_endurance_is_the_full_fuel_over_the_hover_fuel_flow(name, g):
    d = _design(name, **g)
    assert d["hover_endurance"] == pytest.approx(d["fuel_mass"] / d["hover.fuel_flow"], rel=1e-12)
    assert endurance.COUNTED[name] == ("fuel",)


def test_the_hybrids_battery_is_not_counted_and_lasts_far_less():
    """At a battery share of 0.5 the fuel lasts 71 min and the battery 6 min (its design time t_h): the figure
    a comparison would rank is the fuel's alone."""
    d = _design("series_hybrid", battery_power_fraction=0.5)
    assert d["battery_mass"] > 0 and d["hover.battery_time"] == pytest.approx(360.0, rel=1e-6)
    assert d["hover_endurance"] > 10 * d["hover.battery_time"]


def test_uncounted_carriers_per_architecture():
    e = {n: tuple(architectures.get(n).ENERGY) for n in architectures.names()}
    assert endurance.uncounted("battery_electric", e["battery_electric"], {}) == ()
    assert endurance.uncounted("ic_engine", e["ic_engine"], {}) == ()
    assert endurance.uncounted("series_hybrid", e["series_hybrid"], {}) == ("battery",)
    assert endurance.uncounted("series_hybrid", e["series_hybrid"], {"battery_power_fraction": {"min": 0.0}}) == (
        "battery",)
    assert endurance.uncounted("series_hybrid", e["series_hybrid"],
                               {"battery_power_fraction": {"fixed": 0.2}}) == ("battery",)
    assert endurance.uncounted("series_hybrid", e["series_hybrid"], {"battery_power_fraction": {"fixed": 0.0}}) == ()


def test_a_comparison_on_hover_endurance_with_the_hybrids_battery_is_refused(tmp_path, monkeypatch, capsys):
    p = tmp_path / "c.yaml"
    p.write_text(CMP + "objective: hover_endurance\n")
    monkeypatch.chdir(tmp_path)
    assert main(["solve", str(p), "--output", str(tmp_path / "never")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{p}, line 3: objective: hover_endurance means different things" in err
    assert "series_hybrid's counts its fuel only, not its battery (which lasts only hover.battery_time)" in err
    assert "battery_power_fraction: 0" in err and not (tmp_path / "never").exists()


@pytest.mark.parametrize("text,key", [
    (CMP + "objective: {maximize: hover_endurance / gross_mass}\n", "objective"),
    (CMP + "objective: gross_mass\nconstraints: [hover_endurance >= 30 min]\n", "constraints"),
    (CMP + "objective: gross_mass\ndesign:\n  series_hybrid: {battery_power_fraction: 0.3}\nconstraints: "
     "['hover_endurance >= 30 min']\n", "constraints"),
])
def test_every_use_of_hover_endurance_in_a_comparison_is_checked(tmp_path, text, key):
    p = tmp_path / "c.yaml"
    p.write_text(text)
    with pytest.raises(ProblemError, match="hover_endurance means different things") as e:
        load_problem(p)
    assert e.value.key == key


@pytest.mark.parametrize("text", [
    CMP + "objective: hover_endurance\ndesign:\n  series_hybrid: {battery_power_fraction: 0}\n",
    "architecture: [battery_electric, ic_engine]\npayload: 400 lb\nobjective: hover_endurance\n",
    CMP + "objective: gross_mass\nconstraints: [range >= 10 mi]\n",
])
def test_like_with_like_comparisons_load(tmp_path, text):
    p = tmp_path / "c.yaml"
    p.write_text(text)
    assert load_problem(p).problems
