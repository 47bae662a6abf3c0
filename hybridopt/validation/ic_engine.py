"""IC-engine rows: the optimum overall ratio and H against X (R14), range against fuel (R15) and the speed
sweep of Figs 40/41 (S3-a), with Figs 34-41 redrawn."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hybridopt.output.plots import validation as vplots
from hybridopt.util import units
from hybridopt.validation.common import MI, Check, Row, claim, linear_fit_r2, near, row, sweep, xy


def ic_engine_rows(problems: Path, figdir: Path) -> list[Row]:
    """R14, R15 (IC) and S3-a, with Figs 34-41 redrawn into ``figdir`` (studies solved in this order)."""
    rows = [overall_ratio_row(problems, figdir)]
    optimised_figures(problems, figdir)
    return rows + [fuel_row(problems, figdir), speed_row(problems, figdir)]


def overall_ratio_row(problems: Path, figdir: Path) -> Row:
    """R14 (Figs 34/35): an optimum overall ratio n exists, and the H layout beats X."""
    interior, h_beats_x, h_gain = [], [], []
    for name, fig in (("fig34_35_ic_range_vs_ratio_wf5", "fig34"), ("fig34_35_ic_range_vs_ratio_wf50", "fig35")):
        res = sweep(problems, name)
        series = []
        for wp in res.problem.sweep["payload"]:
            best = {}
            for br in ("H-type", "X-type"):
                xs, ys = xy(res, br, "overall_ratio", "range", payload=wp)
                ys_a = np.array(ys, float)
                k = int(np.nanargmax(ys_a))
                interior.append(0 < k < len(xs) - 1 and np.isfinite(ys_a[k - 1]) and np.isfinite(ys_a[k + 1]))
                best[br] = ys_a[k]
                series.append((f"{br[0]}, W_p = {units.convert(wp, 'lb'):.0f} lb", xs, list(ys_a / MI)))
            h = np.array(xy(res, "H-type", "overall_ratio", "range", payload=wp)[1], float)
            x = np.array(xy(res, "X-type", "overall_ratio", "range", payload=wp)[1], float)
            both = np.isfinite(h) & np.isfinite(x)
            # ties (to round-off) occur only where the engine-sizing limit fixes both designs alike
            h_beats_x.append(bool(np.all(h[both] >= x[both] * (1 - 1e-9))) and best["H-type"] > best["X-type"])
            h_gain.append(best["H-type"] / best["X-type"] - 1)
        wf = units.convert(res.problem.design["fuel_mass"]["fixed"], "lb")
        vplots.figure(series, "overall gear ratio n", "maximum range [mi]",
                      f"{fig.capitalize()}: IC engine, W_f0 = {wf:.0f} lb (report: interior optimum n, H above X)",
                      figdir / f"{fig}_ic_ratio.png")
    return row("R14", "Figs 34/35", "an optimum overall ratio n exists; H beats X",
               f"interior optimum n on {sum(interior)}/{len(interior)} curves; H >= X at every n and "
               f"> at the optimum on {sum(h_beats_x)}/{len(h_beats_x)} "
               f"(by {100 * min(h_gain):.1f}-{100 * max(h_gain):.1f} %)",
               [claim(f"interior optimum n on every curve ({sum(interior)}/{len(interior)})", all(interior)),
                claim(f"H >= X at every n, > at the optimum ({sum(h_beats_x)}/{len(h_beats_x)})", all(h_beats_x))])


def optimised_figures(problems: Path, figdir: Path) -> None:
    """Figs 36-38: the X-type design with n and speed optimised, over payload and fuel."""
    opt = sweep(problems, "fig36_39_ic_optimised")
    for key, ylabel, conv, fig in (("overall_ratio", "optimum overall ratio n", lambda x: x, "fig36a_ic_ratio"),
                                   ("cruise_speed", "speed for max range [kt]", lambda x: units.convert(x, "kt"),
                                    "fig36c_ic_speed"),
                                   ("gross_mass", "gross weight [lb]", lambda x: units.convert(x, "lb"),
                                    "fig37a_ic_gross"),
                                   ("hover_endurance", "hover endurance [min]", lambda x: x / 60, "fig38a_ic_hover"),
                                   ("range", "maximum range [mi]", lambda x: x / MI, "fig38b_ic_range")):
        series = []
        for wf in opt.problem.sweep["fuel_mass"]:
            xs, ys = xy(opt, "X-type", "payload", key, fuel_mass=wf)
            series.append((f"W_f0 = {units.convert(wf, 'lb'):.0f} lb", [units.convert(x, "lb") for x in xs],
                           [conv(y) for y in ys]))
        vplots.figure(series, "design payload [lb]", ylabel, f"{fig.split('_')[0].capitalize()}: IC engine "
                      "(X-type), n and speed optimised", figdir / f"{fig}.png", optima=False)


def fuel_row(problems: Path, figdir: Path) -> Row:
    """R15 (IC, Fig 39): the IC range scales about linearly with the fuel capacity."""
    fuel = sweep(problems, "fig39_ic_range_vs_fuel")
    r2s, series = [], []
    for wp in fuel.problem.sweep["payload"]:
        xs, ys = xy(fuel, "X-type", "fuel_mass", "range", payload=wp)
        r2, y = linear_fit_r2(xs, ys)
        r2s.append(r2)
        series.append((f"W_p = {units.convert(wp, 'lb'):.0f} lb", [units.convert(v, "lb") for v in xs], list(y / MI)))
    vplots.figure(series, "fuel capacity [lb]", "maximum range [mi]", "Fig 39: IC engine (X-type), n and speed "
                  "optimised (report: ~linear in fuel)", figdir / "fig39_ic_fuel.png", optima=False)
    return row("R15 (IC)", "Fig 39", "IC range scales ~linearly (monotonically) with fuel",
               f"linear fit R^2 = {min(r2s):.4f}-{max(r2s):.4f} over W_f0 = 5-50 lb (W_p = 100-400 lb)",
               [Check("least R^2 of a linear fit", min(r2s), 0.99, 1.0, 0.0, trend=min(r2s) > 0.9, fmt=".4f")])


def speed_row(problems: Path, figdir: Path) -> Row:
    """S3-a (Figs 40/41): minimum fuel flow below the speed of maximum range; the collective falls."""
    sp = sweep(problems, "fig40_41_ic_vs_speed")
    v = np.array(sp.column("cruise_speed"))
    rng = np.array(sp.column("range"), float)
    ff = np.array(sp.column("cruise.fuel_flow"), float)
    col = np.array(sp.column("cruise.collective"), float)
    v_mr, v_mf = v[np.nanargmax(rng)], v[np.nanargmin(ff)]
    kt = [units.convert(x, "kt") for x in v]
    vplots.panels([("range [mi]", [("n = 0.45 H", kt, list(rng / MI))], []),
                   ("engine power [hp]", [("", kt, [units.convert(x, "hp") for x in
                                                    sp.column("cruise.engine_power")])], []),
                   ("collective [deg]", [("", kt, list(np.degrees(col)))],
                    [{"kind": "point", "x": 0.0, "y": 10.0, "label": "10 deg in hover"}]),
                   ("fuel flow [lb/h]", [("", kt, [units.convert(x * 3600, "lb") for x in ff])], [])],
                  "forward speed [kt]", "Figs 40/41: IC engine n = 0.45 H, W_f0 = 50 lb, W_p = 400 lb",
                  figdir / "fig40_41_ic_speed.png")
    col_vmr = float(np.degrees(col[np.nanargmax(rng)]))
    return row("S3-a", "Figs 40/41", "speed of minimum fuel flow below the speed of maximum range; collective "
               "falls from 10 deg in hover",
               f"min fuel flow at {units.convert(v_mf, 'kt'):.0f} kt, max range at {units.convert(v_mr, 'kt'):.0f} "
               f"kt; collective {np.degrees(col[0]):.1f} deg at {units.convert(v[0], 'kt'):.0f} kt -> "
               f"{col_vmr:.1f} deg at v_mr",
               [claim("min-fuel-flow speed below max-range speed", bool(v_mf < v_mr)),
                near("collective near hover", float(np.degrees(col[0])), 10.0, 0.5, "deg", fmt=".1f"),
                claim("collective lower at v_mr", col_vmr < float(np.degrees(col[0])))])
