"""Series-hybrid study rows: the stage ratios (R11, with the parts beyond Eq 81's cap), quad against octo (R12),
battery-assisted hover (R13) and range against fuel (R15), default model and closest reading, with Figs 51-54,
61 and 66-68 redrawn (the report's values drawn over them)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import numpy as np

from hybridopt.inputs.problem import Problem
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
    linear_fit_r2,
    near,
    row,
    sweep,
    xy,
)

GB, DD = "N_r=4, I geared, II geared", "N_r=4, I direct, II direct"
GD = "N_r=4, I geared, II direct"
FREE, MIN_EGG = "free generator speed", "minimum m_egg (Fig 47)"
VARIANTS = ("derived", "closest")


def hybrid_study_rows(problems: Path, figdir: Path) -> list[Row]:
    """R11, R12, R13 and R15 (hybrid)."""
    return [stage_ratio_row(problems, figdir), octo_row(problems, figdir), gamma_row(problems, figdir),
            fuel_row(problems, figdir)]


def _beyond_eq81(p: Problem) -> Problem:
    """Fig 52's map extended where the report states results: n_gbI beyond Eq 81's cap of 2, n_gbII towards 1."""
    return dataclasses.replace(p, params=p.params.replace(stage_ratio_max=3.0),
                               overrides={**p.overrides, "stage_ratio_max": 3.0}, payload=400 * LB,
                               sweep={"gear_ratio_I": [1.5, 2.0, 2.5, 3.0],
                                      "gear_ratio_II": [0.3, 0.6, 0.8, 0.9, 0.95, 0.99]},
                               branch_spec={**p.branch_spec, "stage_I": ("geared",)})


def _r11(problems: Path, variant: str, figdir: Path) -> tuple[list[Check], str]:
    m52 = sweep(problems, "fig52_hybrid_ratio_map", variant)
    best_n2, series = {}, []
    for wp in m52.problem.sweep["payload"]:
        for n1 in m52.problem.sweep["gear_ratio_I"]:
            xs, ys = xy(m52, GB, "gear_ratio_II", "range", payload=wp, gear_ratio_I=n1)
            series.append((f"W_p = {units.convert(wp, 'lb'):.0f} lb, n_gbI = {n1:g}", xs, list(np.array(ys) / MI)))
            if math.isclose(n1, 2.0):
                best_n2[units.convert(wp, "lb")] = xs[int(np.nanargmax(ys))]
    ext = sweep(problems, "fig52_hybrid_ratio_map", variant, edit=_beyond_eq81, tag="+beyond_eq81")
    by_n1 = {n1: np.nanmax(xy(ext, GB, "gear_ratio_II", "range", gear_ratio_I=n1)[1]) for n1 in
             ext.problem.sweep["gear_ratio_I"]}
    steps = [by_n1[b] / by_n1[a] - 1 for a, b in zip(list(by_n1)[:-1], list(by_n1)[1:], strict=True)]
    xs2, ys2 = xy(ext, GB, "gear_ratio_II", "range", gear_ratio_I=2.0)
    one = np.array(xy(ext, GD, "gear_ratio_II", "range", gear_ratio_I=2.0)[1], float)
    r_one = float(np.nanmax(one)) if np.isfinite(one).any() else math.nan
    series += [(f"beyond Eq 81, W_p = 400 lb, n_gbI = {n1:g}", xy(ext, GB, "gear_ratio_II", "range",
                                                                  gear_ratio_I=n1)[0],
                list(np.array(xy(ext, GB, "gear_ratio_II", "range", gear_ratio_I=n1)[1]) / MI))
               for n1 in ext.problem.sweep["gear_ratio_I"] if n1 > 2.0]
    series.append(("n_gbII = 1 (no gearbox: mass drop-out), n_gbI = 2, W_p = 400 lb", [1.0], [r_one / MI]))
    tag = "" if variant == "derived" else f"_{CLOSEST_LABEL.replace('+', '')}"
    vplots.figure(series, "n_gbII", "maximum range [mi]", "Fig 52: hybrid range over the stage ratios"
                  + ("" if variant == "derived" else f" ({CLOSEST_LABEL})"), figdir / f"fig52_hybrid_ratios{tag}.png",
                  refs=[{"kind": "vband", "lo": 0.2, "hi": 0.3, "label": "best n_gbII ~0.2-0.3"}])
    g51 = sweep(problems, "fig51_53_hybrid_range_vs_payload", variant)
    gain = {}
    for wp in (100 * LB, 400 * LB):
        a = g51.column("range", GB, payload=wp, fuel_mass=15 * LB)
        b = g51.column("range", DD, payload=wp, fuel_mass=15 * LB)
        gain[round(units.convert(wp, "lb"))] = 100 * (a[0] / b[0] - 1) if a and b else math.nan
    if variant == "derived":
        _figure_51_53(g51, figdir)
    checks = [near(f"best n_gbII (n_gbI = 2) at {k:.0f} lb", v, 0.25, 0.05, fmt=".2f") for k, v in best_n2.items()]
    checks += [Check("gain of 2.0/0.3 over direct at 100 lb", gain[100], -math.inf, 0.0, 5.0, "%", trend=True,
                     fmt=".1f"),
               near("gain of 2.0/0.3 over direct at 400 lb (Fig 53 vs 51: 28 vs 18 mi)", gain[400],
                    100 * (28 / 18 - 1), 15.0, "%", trend=gain[400] > gain[100], fmt=".1f"),
               claim("gears help more at high payload", gain[400] > gain[100]),
               claim("gains diminish beyond n_gbI = 2 (each step smaller)", all(b < a for a, b in zip(
                   steps[:-1], steps[1:], strict=True)), fail=QUALITATIVE),
               claim("mass drop-out: range jumps up at n_gbII = 1", r_one > ys2[-1], fail=QUALITATIVE)]
    txt = ("best n_gbII (n_gbI = 2) " + ", ".join(f"{v:g} at {k:.0f} lb" for k, v in best_n2.items())
           + f"; 2.0/0.3 gain over direct {gain[100]:+.1f} % at 100 lb, {gain[400]:+.1f} % at 400 lb; range "
           "steps n_gbI 1.5->2->2.5->3 (Eq 81 cap lifted) " + "/".join(f"{100 * s:+.1f}" for s in steps)
           + f" %; n_gbII 0.99 -> 1 (no gearbox): {ys2[-1] / MI:.1f} -> {r_one / MI:.1f} mi")
    return checks, txt


def _figure_51_53(g51: Any, figdir: Path) -> None:
    series = []
    for br in (GB, DD):
        for wf in g51.problem.sweep["fuel_mass"]:
            xs, ys = xy(g51, br, "payload", "range", fuel_mass=wf)
            series.append((f"{'2.0/0.3' if br == GB else 'direct'}, W_f0 = {units.convert(wf, 'lb'):.0f} lb",
                           [units.convert(x, "lb") for x in xs], list(np.array(ys) / MI)))
    vplots.figure(series, "design payload [lb]", "maximum range [mi]", "Figs 51/53: hybrid range vs payload",
                  figdir / "fig51_53_hybrid_payload.png", optima=False,
                  refs=[{"kind": "point", "x": 400.0, "y": 28.0, "label": "~28 mi, 2.0/0.3, W_f0 = 15 lb"},
                        {"kind": "point", "x": 400.0, "y": 18.0, "marker": "P",
                         "label": "~18 mi, direct, W_f0 = 15 lb"}])


def stage_ratio_row(problems: Path, figdir: Path) -> Row:
    """R11 (Figs 51-53): the best n_gbII, gains beyond n_gbI = 2, the drop-out at n_gbII = 1, and where the
    gears help (high payload, not low)."""
    (cd, td), (cv, tv) = (_r11(problems, v, figdir) for v in VARIANTS)
    return row("R11", "Figs 52/53", "best n_gbII ~0.2-0.3; range significantly extended by gears; benefits of "
               "n_gbI diminish above 2; mass drop-out as n_gbII -> 1; gears help at high payload, not at low",
               td, cd, rule=FREE, variant=tv, variant_checks=cv,
               note="the magnitude: the default model's gear benefit at 400 lb is a fraction of the report's "
               "(Fig 53 vs 51: +56 %); under the closest reading it is close. The benefit comes from the motor "
               "copper loss a TQ^2 that a stage-II reduction cuts; with a = 0.25 (E6) that loss is small, with "
               "the report's a = 0.658 (V5) it is large, so V5 is the reading the report's gear benefit needs.")


def octo_row(problems: Path, figdir: Path) -> Row:
    """R12 (Figs 61/62): octorotor direct drive against the geared quad."""
    out = {}
    for variant in VARIANTS:
        g51 = sweep(problems, "fig51_53_hybrid_range_vs_payload", variant)  # solved for R11
        octo = sweep(problems, "fig61_64_hybrid_quad_vs_octo", variant)
        q_d = octo.column("range", DD, payload=400 * LB, fuel_mass=15 * LB)
        o_d = octo.column("range", "N_r=8, I direct, II direct", payload=400 * LB, fuel_mass=15 * LB)
        q_g = g51.column("range", GB, payload=400 * LB, fuel_mass=15 * LB)
        o62 = sweep(problems, "fig62_hybrid_quad_octo_ratios", variant)
        o_g = float(np.nanmax(o62.column("range", "N_r=8, I geared, II geared")))
        qd, od, qg = (x[0] if x else math.nan for x in (q_d, o_d, q_g))
        out[variant] = ([near("octo direct / quad 2.0/0.3", 100 * (od / qg - 1), 0.0, 5.0, "%", trend=od > qd,
                              fmt=".1f"),
                         Check("octo best geared / octo direct", 100 * (o_g / od - 1), -math.inf, 3.0, 2.0, "%",
                               trend=o_g / od - 1 < (qg / qd - 1), fmt=".1f")],
                        f"W_p = 400 lb, W_f0 = 15 lb: quad direct {qd / MI:.1f}, quad 2.0/0.3 {qg / MI:.1f}, "
                        f"octo direct {od / MI:.1f}, octo best geared {o_g / MI:.1f} mi")
        if variant == "derived":
            series = []
            for br in (DD, "N_r=8, I direct, II direct"):
                for wf in octo.problem.sweep["fuel_mass"]:
                    xs, ys = xy(octo, br, "payload", "range", fuel_mass=wf)
                    series.append((f"{br.split(',')[0]}, W_f0 = {units.convert(wf, 'lb'):.0f} lb",
                                   [units.convert(x, "lb") for x in xs], list(np.array(ys) / MI)))
            series.append(("quad 2.0/0.3, W_f0 = 15 lb (Fig 53)", [400.0], [qg / MI]))
            vplots.figure(series, "design payload [lb]", "maximum range [mi]", "Fig 61: quad vs octo, direct drive "
                          "(report: octo direct ~ quad geared)", figdir / "fig61_hybrid_octo.png", optima=False)
    return row("R12", "Figs 61/62", "octorotor direct drive gains about what gearboxes give the quad; gears add "
               "little to the octorotor", out["derived"][1], out["derived"][0], rule=FREE,
               variant=out["closest"][1], variant_checks=out["closest"][0])


def _r13(problems: Path, variant: str, figdir: Path) -> tuple[list[Check], str]:
    gam = sweep(problems, "fig66_69_hybrid_gamma", variant)
    br = gam.branches[0]
    txt, series, weights, first, gains, spreads = [], [], [], [], [], []
    for th in gam.problem.sweep["hover_time"]:
        xs, ys = xy(gam, br, "battery_power_fraction", "range", hover_time=th)
        gm = np.array(xy(gam, br, "battery_power_fraction", "gross_mass", hover_time=th)[1], float)
        y = np.array(ys, float)
        series.append((f"t_h = {th / 60:.0f} min", xs, list(y / MI)))
        weights.append((f"t_h = {th / 60:.0f} min", xs, [units.convert(x, "lb") for x in gm]))
        gains.append(100 * (np.nanmax(y) / y[0] - 1))
        spreads.append(100 * (np.nanmax(gm) - np.nanmin(gm)) / gm[0])
        first.append(y[0])
        txt.append(f"t_h = {th / 60:.0f} min: range {y[0] / MI:.1f} -> max {np.nanmax(y) / MI:.1f} mi "
                   f"({gains[-1]:+.0f} %), gross weight spread {spreads[-1]:.1f} %")
    tag = "" if variant == "derived" else f"_{CLOSEST_LABEL.replace('+', '')}"
    vplots.figure(series, "battery power fraction gamma_bpf", "maximum range [mi]",
                  f"Figs 66/69: battery-assisted hover (direct drive, {MIN_EGG})" + (
                      "" if variant == "derived" else f", {CLOSEST_LABEL}"), figdir / f"fig66_hybrid_gamma{tag}.png")
    vplots.figure(weights, "battery power fraction gamma_bpf", "gross weight [lb]",
                  "Fig 68: gross weight vs gamma_bpf (report: flat at 6 min, rising at 9 and 12)",
                  figdir / f"fig68_hybrid_gamma_weight{tag}.png", optima=False)
    falls = bool(np.all(np.diff(first) < 0))
    checks = [Check(f"best gain over gamma_bpf = 0 at t_h = {th / 60:.0f} min", g, 0.0, 5.0, 2.5, "%",
                    trend=falls, fmt=".0f") for th, g in zip(gam.problem.sweep["hover_time"], gains, strict=True)]
    checks += [claim("range falls with t_h", falls),
               Check("gross weight spread at t_h = 6 min", spreads[0], 0.0, 2.0, 1.0, "%", trend=True, fmt=".1f"),
               claim("gross weight spread grows with t_h (9, 12 min)", bool(np.all(np.diff(spreads) > 0)))]
    return checks, "; ".join(txt)


def _thr0(problems: Path, variant: str) -> float:
    """The largest cruise throttle of the gamma_bpf = 0, t_h = 6 min design of the Figs 66-69 study."""
    gam = sweep(problems, "fig66_69_hybrid_gamma", variant)
    r = next(r for r in gam.rows if r["battery_power_fraction"] == 0 and math.isclose(r["hover_time"], 360.0))
    return max((v for k, v in r.items() if k.startswith("cruise.") and k.endswith("throttle")
                and isinstance(v, float) and math.isfinite(v)), default=math.nan)


def gamma_row(problems: Path, figdir: Path) -> Row:
    """R13 (Figs 66-68): battery-assisted hover over the battery power fraction gamma_bpf."""
    (cd, td), (cv, tv) = (_r13(problems, v, figdir) for v in VARIANTS)
    return row("R13", "Figs 66-68", "battery-assisted hover: only minor range benefits (here: <= 5 %); range "
               "falls with t_h; gross weight flat at t_h = 6 min, rising at 9 and 12", td, cd, rule=MIN_EGG,
               variant=tv, variant_checks=cv,
               note="the report's own mechanism (Sec 6: a smaller engine used fully in cruise) is the tool's too; "
               "the size of the gain follows how far below full throttle the gamma_bpf = 0 engine cruises "
               f"(largest cruise throttle at gamma_bpf = 0, t_h = 6 min: {_thr0(problems, 'derived'):.2f} default, "
               f"{_thr0(problems, 'closest'):.2f} under {CLOSEST_LABEL}). With the default model's low cruise "
               "power (E1 fixed, a = 0.25) the hover-sized engine idles in cruise and shrinking it pays (+18-20 %); "
               "under the closest reading cruise already needs the whole engine (R8) and the assist gains about "
               "half as much (the variant column), i.e. the report's 'minor' gains go with its higher cruise power.")


def fuel_row(problems: Path, figdir: Path) -> Row:
    """R15 (hybrid, Fig 54): the hybrid range scales about linearly with the fuel capacity."""
    out = {}
    for variant in VARIANTS:
        fuel = sweep(problems, "fig54_hybrid_range_vs_fuel", variant)
        r2s, series = [], []
        for br in (GB, DD):
            for wp in fuel.problem.sweep["payload"]:
                xs, ys = xy(fuel, br, "fuel_mass", "range", payload=wp)
                r2, y = linear_fit_r2(xs, ys)
                r2s.append(r2)
                series.append((f"{'2.0/0.3' if br == GB else 'direct'}, W_p = {units.convert(wp, 'lb'):.0f} lb",
                               [units.convert(v_, "lb") for v_ in xs], list(y / MI)))
        if variant == "derived":
            vplots.figure(series, "fuel capacity [lb]", "maximum range [mi]", "Fig 54: hybrid range vs fuel "
                          "capacity (report: ~linear, not saturating)", figdir / "fig54_hybrid_fuel.png", optima=False)
        out[variant] = ([Check("least R^2 of a linear fit", min(r2s), 0.99, 1.0, 0.0, trend=min(r2s) > 0.9,
                               fmt=".4f")], f"linear fit R^2 = {min(r2s):.4f}-{max(r2s):.4f} over W_f0 = 5-50 lb")
    return row("R15 (hybrid)", "Fig 54", "hybrid range scales ~linearly with fuel, not saturating", out["derived"][1],
               out["derived"][0], rule=FREE, variant=out["closest"][1], variant_checks=out["closest"][0])
