"""Figures to hand on (issue 26): 200 dpi, and no two drawn labels overlapping (the drawn text extents read
back), on the figures of the shipped problems; the comparison's mass breakdown in the run's units.

The fast set draws the figures of a solve, a mission with off-design cases, a sweep, a comparison's payload-
range and one- and two-axis maps built from rows (no solve); ``-m slow`` solves and draws every shipped
problem."""

from __future__ import annotations

from pathlib import Path

import matplotlib.image
import pytest

from hybridopt.inputs import map_axes, shipped
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.map_axes import Axis
from hybridopt.output import report, report_compare
from hybridopt.output.plots import compare as plots_compare
from hybridopt.output.plots import figure_text, style
from hybridopt.output.plots import mission as plots_mission
from hybridopt.output.plots import standard as plotmod
from hybridopt.output.result import MapResult
from hybridopt.solvers.orchestrator import solve
from hybridopt.trades import archmap
from hybridopt.trades.studies import pareto, run_sweep

MODULES = (plotmod, plots_compare, plots_mission)  # the one-axis map saves through plots_compare.finish


@pytest.fixture
def drawn(monkeypatch):
    """Figures as they would be saved (after the save path's declutter), kept instead of written."""
    figs: list[tuple[str, object]] = []

    def keep(fig, path, **kw):
        figure_text.declutter(fig)
        figs.append((Path(path).name, fig))
        return Path(path)

    for m in MODULES:
        monkeypatch.setattr(m, "save_figure_atomic", keep)
    return figs


def _clean(figs, drawn_some: bool = True) -> None:
    assert figs or not drawn_some
    bad = {name: figure_text.overlaps(fig) for name, fig in figs}
    assert not any(bad.values()), {k: v[:3] for k, v in bad.items() if v}


def _draw(name: str, folder: Path) -> None:
    p = load_problem(shipped.resolve(name), allow_large_sweep=True)
    if hasattr(p, "problems"):
        from hybridopt.trades.compare import solve_comparison

        report_compare.write_comparison(solve_comparison(p), folder)
    elif p.sweep:
        report.write_study(run_sweep(p), folder)
    elif p.pareto:
        report.write_study(pareto(p, p.pareto["versus"], points=p.pareto["points"]), folder)
    else:
        report.write_result(solve(p), folder)


@pytest.mark.parametrize("name", ["quickstart", "lightest_400lb"])
def test_no_label_overlaps_on_shipped_problems(name, drawn, tmp_path):
    _draw(name, tmp_path)
    _clean(drawn)


def _map(one_axis: bool) -> MapResult:
    cmp = load_problem(shipped.resolve("map_payload_distance"))
    archs = cmp.architectures
    x = Axis("payload", tuple((a, "payload") for a in archs), "mass", tuple(45.0 * i for i in range(1, 6)))
    y = map_axes.one_axis(cmp) if one_axis else Axis(
        "mission.outbound.distance", tuple((a, "mission.1.cruise.set.distance") for a in archs), "distance",
        tuple(8e3 * j for j in range(1, 5)))
    rows = []
    for yv in y.values:
        for i, xv in enumerate(x.values):
            objs = {a: 300.0 + k * 20 * (i - 2) + yv / 1e3 for k, a in enumerate(archs)}
            row = {"x": xv, "y": yv}
            for a in archs:
                bad = a == "battery_electric" and yv > 20e3
                row |= {f"{a}.objective": float("nan") if bad else objs[a], f"{a}.status":
                        "infeasible" if bad else "optimal", f"{a}.branch": "b", f"{a}.violated": ""}
            row["winner"], row["margin"] = archmap.winner({a: row[f"{a}.objective"] for a in archs}, "min")
            rows.append(row)
    return MapResult(cmp, x, y, rows)


@pytest.mark.parametrize("one_axis", [True, False])
def test_maps_drawn_from_rows_have_no_overlaps(one_axis, drawn, tmp_path):
    plots_compare.map_plot(_map(one_axis), tmp_path / "map.png", "si")
    _clean(drawn)
    fig = drawn[0][1]
    assert fig.axes[0].get_xlabel() == "payload [kg]"  # the run's unit system


def test_figures_are_200_dpi(tmp_path):
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(3, 2))
    style.save_figure_atomic(fig, tmp_path / "f.png")
    assert matplotlib.image.imread(tmp_path / "f.png").shape[:2] == (400, 600)


def test_overlap_check_sees_an_overlap():
    """The check itself: two texts drawn on top of each other are found."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.text(0.5, 0.5, "one label")
    ax.text(0.5, 0.5, "another label")
    assert figure_text.overlaps(fig) == [("one label", "another label")]
    ax.annotate("moved", (0.5, 0.5), xytext=(0, 0), textcoords="offset points")
    figure_text.declutter(fig)
    assert ("one label", "moved") not in figure_text.overlaps(fig)


@pytest.mark.slow
@pytest.mark.parametrize("name", shipped.names())
def test_no_label_overlaps_on_every_shipped_problem(name, drawn, tmp_path):
    _draw(name, tmp_path)
    _clean(drawn, drawn_some=False)  # an infeasible problem draws nothing
