"""Battery-electric rows: the Section 2 findings of Figs 11-22 (S2-a..d), Table 3 (R5) and the range level (R6).

Each row function solves (or reuses) its studies, redraws its figures into ``figdir`` (the report's stated values
drawn over them) and returns one table row; :func:`battery_electric_rows` keeps the report's order, which is
also the order the studies are solved in.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hybridopt.output.plots import validation as vplots
from hybridopt.util import units
from hybridopt.validation.common import (
    CLOSEST_LABEL,
    LB,
    MI,
    QUALITATIVE,
    Check,
    Row,
    claim,
    curve_family,
    near,
    ok,
    row,
    sweep,
    xy,
)

GEARED, DIRECT = "N_r=4, geared", "N_r=4, direct drive"
#: Table 3 (E9: rows are battery weights at W_p = 400 lb): best n_gb for endurance and range
TABLE3 = {250: 0.19, 500: 0.23, 750: 0.24}
#: Sec 5: the battery-electric maximum range saturates at about 25-30 mi
R6_BAND = (25.0, 30.0)


def battery_electric_rows(problems: Path, figdir: Path) -> list[Row]:
    """S2-a..d, R5 and R6, with Figs 11-22 redrawn into ``figdir``."""
    return [optimum_battery_row(problems, figdir), gearing_row(problems, figdir),
            current_voltage_row(problems, figdir), gear_ratio_row(problems, figdir), table3_row(problems),
            range_level_row(problems)]


def optimum_battery_row(problems: Path, figdir: Path) -> Row:
    """S2-a (Figs 11/12): an optimum battery mass maximises hover endurance and range."""
    rng = sweep(problems, "fig11_12_direct_drive")
    end = sweep(problems, "fig11_direct_drive_endurance")
    interior: list[bool] = []
    for res, ykey, yunit, ylabel, fig in ((end, "hover_endurance", "min", "hover endurance [min]", "fig11"),
                                          (rng, "range", "mi", "maximum range [mi]", "fig12a")):
        series = curve_family(res, DIRECT, "battery_mass", ykey, "payload", "W_p", "lb", yunit, "lb", interior)
        vplots.figure(series, "battery weight [lb]", ylabel, f"{fig.capitalize()}: direct drive, N_r = 4 "
                      "(report: an interior optimum battery weight on every curve)", figdir / f"{fig}_direct_drive.png")
    series = []
    for wp in rng.problem.sweep["payload"]:
        xs, ys = xy(rng, DIRECT, "battery_mass", "cruise_speed", payload=wp)
        series.append((f"W_p = {units.convert(wp, 'lb'):.0f} lb", [units.convert(v, "lb") for v in xs],
                       [units.convert(v, "kt") for v in ys]))
    vplots.figure(series, "battery weight [lb]", "speed for max range [kt]", "Fig 12b: direct drive",
                  figdir / "fig12b_direct_drive_speed.png", optima=False)
    return row("S2-a", "Figs 11/12", "an optimum battery mass maximises hover endurance and range",
               f"interior maximum on {sum(interior)}/{len(interior)} curves (W_p = 100-400 lb)",
               [claim(f"interior maximum on every curve ({sum(interior)}/{len(interior)})", all(interior))])


def gearing_row(problems: Path, figdir: Path) -> Row:
    """S2-b (Figs 14/15, weights of Figs 13/16 at the report's W_p = 200 lb): n_gb = 0.2 against direct drive."""
    gr = sweep(problems, "fig14_15_gearing_range")
    ge = sweep(problems, "fig14_15_gearing_endurance")
    gains, heavier = [], []
    for res, ykey, yunit, ylabel, fig in ((ge, "hover_endurance", "min", "hover endurance [min]", "fig14"),
                                          (gr, "range", "mi", "maximum range [mi]", "fig15")):
        series = []
        for br in (GEARED, DIRECT):
            for wp in res.problem.sweep["payload"]:
                xs, ys = xy(res, br, "battery_mass", ykey, payload=wp)
                series.append((f"{'n_gb = 0.2' if br == GEARED else 'direct'}, W_p = {units.convert(wp, 'lb'):.0f} lb",
                               [units.convert(v, "lb") for v in xs], [units.convert(v, yunit) for v in ys]))
        for wp in res.problem.sweep["payload"]:
            xg, yg = xy(res, GEARED, "battery_mass", ykey, payload=wp)
            xd, yd = xy(res, DIRECT, "battery_mass", ykey, payload=wp)
            gains.append((ykey, units.convert(wp, "lb"), np.nanmax(yg) / np.nanmax(yd) - 1))
            heavier.append(xg[int(np.nanargmax(yg))] >= xd[int(np.nanargmax(yd))])
        refs = [{"kind": "hband", "lo": R6_BAND[0], "hi": R6_BAND[1], "label": "max range 25-30 mi (Sec 5)"}] \
            if ykey == "range" else []
        vplots.figure(series, "battery weight [lb]", ylabel, f"{fig.capitalize()}: n_gb = 0.2 vs direct drive",
                      figdir / f"{fig}_gearing.png", refs=refs)
    wp13 = 200 * LB  # the report's Figs 13/16 are drawn at W_p = 200 lb
    for br, fig in ((DIRECT, "fig13"), (GEARED, "fig16")):
        parts = ("rotor_mass", "motor_mass", "gearbox_mass", "esc_mass", "structure_mass", "gross_mass")
        series = []
        for part in parts:
            xs, ys = xy(gr, br, "battery_mass", part, payload=wp13)
            mult = 4 if part in ("rotor_mass", "motor_mass", "gearbox_mass") else 1
            series.append((part.replace("_mass", "") + (" (x4)" if mult > 1 else ""),
                           [units.convert(v, "lb") for v in xs], [mult * units.convert(v, "lb") for v in ys]))
        vplots.figure(series, "battery weight [lb]", "weight [lb]",
                      f"{fig.capitalize()}: component weights, {br}, W_p = 200 lb", figdir / f"{fig}_weights.png",
                      logy=True, optima=False)
    txt = "; ".join(f"{k.replace('hover_endurance', 'endurance')} +{100 * g:.0f} % at {wp:.0f} lb"
                    for k, wp, g in gains)
    checks = [Check(f"{k.replace('hover_endurance', 'endurance')} gain at {wp:.0f} lb", 100 * g, 5.0, math.inf,
                    0.0, "%", trend=g > 0, fmt=".0f") for k, wp, g in gains]
    checks.append(claim("best battery heavier when geared", all(heavier)))
    return row("S2-b", "Figs 14/15", "n_gb = 0.2 significantly (here: by >= 5 %) improves range and hover "
               "endurance over direct drive and allows a heavier battery", txt, checks)


def current_voltage_row(problems: Path, figdir: Path) -> Row:
    """S2-c (Figs 19-22): gear reduction lowers the motor current and raises the motor voltage."""
    d19 = sweep(problems, "fig19_20_direct_wb500")
    g21 = sweep(problems, "fig21_22_geared_wb1250")
    for res, br, fig, label in ((d19, DIRECT, "fig19_20", "direct, W_b = 500 lb"),
                                (g21, GEARED, "fig21_22", "n_gb = 0.2, W_b = 1250 lb")):
        xs = [units.convert(v, "kt") for v in res.column("cruise_speed", br)]
        spec = [("range", "mi", "range [mi]"), ("cruise.battery_power", "kW", "battery power [kW]"),
                ("cruise.tip_speed", "ft/s", "tip speed [ft/s]"), ("cruise.motor_current", "A", "motor current [A]"),
                ("cruise.motor_voltage", "V", "motor voltage [V]")]
        vplots.panels([(lab, [(label, xs, [units.convert(v, u) for v in res.column(k, br)])], [])
                       for k, u, lab in spec], "forward speed [kt]",
                      f"Figs {fig.replace('fig', '').replace('_', '/')}: {label}", figdir / f"{fig}_performance.png")
    vi_d, vi_g = np.array(d19.column("cruise.motor_current")), np.array(g21.column("cruise.motor_current"))
    vv_d, vv_g = np.array(d19.column("cruise.motor_voltage")), np.array(g21.column("cruise.motor_voltage"))
    both = np.isfinite(vi_d) & np.isfinite(vi_g)
    return row("S2-c", "Figs 20/22", "gear reduction lowers motor current and raises motor voltage",
               f"current {np.nanmean(vi_d[both]):.0f} A -> {np.nanmean(vi_g[both]):.0f} A, voltage "
               f"{np.nanmean(vv_d[both]):.0f} V -> {np.nanmean(vv_g[both]):.0f} V (mean over {int(both.sum())} "
               "common speeds)",
               [claim("lower current at every common speed", bool(np.all(vi_g[both] < vi_d[both]))),
                claim("higher voltage at every common speed", bool(np.all(vv_g[both] > vv_d[both])))])


def gear_ratio_row(problems: Path, figdir: Path) -> Row:
    """S2-d (Figs 17/18, Table 3's optima drawn): an optimum gear ratio maximises range and endurance."""
    r17 = sweep(problems, "fig17_18_ratio_endurance")
    r18 = sweep(problems, "fig17_18_ratio_range")
    interior_n: list[bool] = []
    for res, ykey, yunit, ylabel, fig in ((r17, "hover_endurance", "min", "hover endurance [min]", "fig17"),
                                          (r18, "range", "mi", "maximum range [mi]", "fig18")):
        series = curve_family(res, GEARED, "gear_ratio", ykey, "battery_mass", "W_b", "lb", yunit, None, interior_n)
        # Table 3's optimum drawn on the tool's curve of the same battery weight (the report gives no level)
        refs = [{"kind": "point", "x": n, "y": float(np.interp(n, xs, ys)), "marker": mk,
                 "label": f"Table 3 best n_gb = {n} (W_b = {wb} lb)"}
                for (wb, n), (_, xs, ys), mk in zip(TABLE3.items(), series, ("*", "P", "X"), strict=True)]
        vplots.figure(series, "gear ratio n_gb", ylabel, f"{fig.capitalize()}: W_p = 400 lb, N_r = 4",
                      figdir / f"{fig}_ratio.png", refs=refs)
    return row("S2-d", "Figs 17/18", "an optimum gear ratio maximises range and endurance",
               f"interior maximum on {sum(interior_n)}/{len(interior_n)} curves",
               [claim(f"interior maximum on every curve ({sum(interior_n)}/{len(interior_n)})", all(interior_n))])


def _table3_checks(end: list[float], rng: list[float]) -> list[Check]:
    checks = [near(f"{what} n_gb at W_b = {wb} lb", v, n, 0.02, fmt=".2f")
              for what, vals in (("endurance", end), ("range", rng)) for (wb, n), v in zip(TABLE3.items(), vals,
                                                                                          strict=True)]
    checks.append(claim("endurance and range optima within 0.02", all(abs(a - b) <= 0.02 for a, b in zip(
        end, rng, strict=True))))
    checks.append(claim("best n_gb rises with W_b", bool(np.all(np.diff(rng) > 0) and np.all(np.diff(end) > 0))))
    return checks


def table3_row(problems: Path) -> Row:
    """R5 (Table 3): the best gear ratio per battery mass, default model and variant."""
    t3 = {}
    for name in ("table3_endurance", "table3_range"):
        for variant in ("derived", "closest"):
            res = sweep(problems, name, variant)
            t3[(name, variant)] = [r["gear_ratio"] if ok(r) else math.nan for r in res.rows]

    def fmt(v: list[float]) -> str:
        return "/".join(f"{x:.2f}" for x in v)

    return row("R5", "Table 3", "best n_gb 0.19/0.23/0.24 (W_b = 250/500/750 lb), the same for endurance and range",
               f"endurance {fmt(t3[('table3_endurance', 'derived')])}; range {fmt(t3[('table3_range', 'derived')])}",
               _table3_checks(t3[("table3_endurance", "derived")], t3[("table3_range", "derived")]),
               variant=f"endurance {fmt(t3[('table3_endurance', 'closest')])}; range "
               f"{fmt(t3[('table3_range', 'closest')])}",
               variant_checks=_table3_checks(t3[("table3_endurance", "closest")], t3[("table3_range", "closest")]))


def range_level_row(problems: Path) -> Row:
    """R6: the battery-electric range saturates with battery size (n_gb = 0.2, W_p = 400 lb)."""
    r6, peak_inside = {}, {}
    for variant in ("derived", "closest"):
        res = sweep(problems, "fig14_15_gearing_range", variant)
        xs, ys = xy(res, GEARED, "battery_mass", "range", payload=400 * LB)
        k = int(np.nanargmax(ys))
        r6[variant] = float(ys[k]) / MI
        peak_inside[variant] = 0 < k < len(xs) - 1

    def checks(v: str) -> list[Check]:
        return [Check("peak range", r6[v], *R6_BAND, 3.0, "mi", trend=peak_inside[v], fmt=".1f"),
                claim("range peaks (saturates) inside the battery sweep", peak_inside[v], fail=QUALITATIVE)]

    return row("R6", "Sec 5", "battery-electric maximum range saturates at about 25-30 mi",
               f"peak {r6['derived']:.1f} mi (n_gb = 0.2, W_p = 400 lb, best battery)", checks("derived"),
               variant=f"peak {r6['closest']:.1f} mi", variant_checks=checks("closest"),
               note=f"the level moves from {r6['derived']:.0f} mi to {r6['closest']:.0f} mi under {CLOSEST_LABEL}; "
               "V1 alone (Eq 5 as printed, E1) accounts for most of it (MODEL_NOTES V1), so the report's code most "
               "likely used the as-printed Eq 5.")
