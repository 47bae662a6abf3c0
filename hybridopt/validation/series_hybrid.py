"""Series-hybrid rows: the engine/generator matching (R4), the W_p = 400 lb design (R7, R8, R10) and the
virtual gear ratio (R9), with Figs 48-50 and 57-60 redrawn (the report's values drawn over them). The stage
ratio, octorotor, battery-assist and fuel rows are in :mod:`hybridopt.validation.hybrid_studies`."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np

from hybridopt.architectures import matching
from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import Problem
from hybridopt.output.plots import standard as plots
from hybridopt.output.plots import validation as vplots
from hybridopt.output.plots.matching import figure_48_50
from hybridopt.solvers.orchestrator import solve
from hybridopt.util import units
from hybridopt.validation.common import CLOSEST_LABEL, MI, QUALITATIVE, Check, Row, claim, closest, near, row, sweep
from hybridopt.validation.hybrid_studies import hybrid_study_rows

#: the report's 2.0/0.3 stage ratios run on the quadrotor with both stages geared, and the all-direct design
GB, DD = "N_r=4, I geared, II geared", "N_r=4, I direct, II direct"
FREE, MIN_EGG = "free generator speed", "minimum m_egg (Fig 47)"


def series_hybrid_rows(problems: Path, figdir: Path) -> list[Row]:
    """R4, R7, R8, R10, R9, then R11, R12, R13 and R15 (hybrid), with the figures redrawn into ``figdir``
    (the studies are solved in this order)."""
    return ([matching_row(figdir)] + design_rows(problems, figdir) + [virtual_ratio_row(problems, figdir)]
            + hybrid_study_rows(problems, figdir))


def matching_row(figdir: Path) -> Row:
    """R4 (Figs 48-50): the minimum-mass engine/gearbox/generator at 100 hp and the running lines."""
    hp = 100 * units.HP
    report_m = {1.0: 56.6, 0.75: 72.6, 1.5: 57.4}
    v4 = {n: matching.match(hp, n, 1.0, 1.0) for n in report_m}
    design = {n: matching.match(hp, n, 0.95, 0.97 if n != 1.0 else 1.0) for n in report_m}
    eff = {n: matching.mean_running_efficiency(matching.running_line(v4[n])) for n in report_m}
    figure_48_50(figdir)
    order = claim("running-line efficiency: overdrive > direct > reduction", eff[1.5] > eff[1.0] > eff[0.75])

    def checks(ms: dict[float, Any]) -> list[Check]:
        return [near(f"m_egg (n_gbI = {n:g}) vs report", 100 * (ms[n].egg_mass / m - 1), 0.0, 1.0, "%",
                     trend=True, fmt=".1f") for n, m in report_m.items()] + [order]

    return row("R4", "Figs 48-50", "m_egg = 56.6 / 72.6 / 57.4 kg (n_gbI = 1.0 / 0.75 / 1.5, 100 hp); overdrive "
               "running line most efficient, reduction least",
               "design reading (beta_h = 0.95, stage-I loss): " + " / ".join(f"{design[n].egg_mass:.1f}"
                                                                             for n in report_m) + " kg",
               checks(design), rule=MIN_EGG,
               variant="V4 (the matching reading: beta = 1, no stage-I loss; the copper coefficients stay at "
               "Table 6's 0.25): " + " / ".join(f"{v4[n].egg_mass:.1f}" for n in report_m)
               + " kg; running-line efficiency " + " / ".join(f"{eff[n]:.3f}" for n in report_m),
               variant_checks=checks(v4),
               note="the report's quoted masses are matched at full throttle without the stage-I loss (V4), its "
               "design code at beta_h = 0.95 (MODEL_NOTES V4); this row's variant is V4, not the closest set.")


def _by_branch(p: Problem, rule: str = "free") -> dict[str, Any]:
    q = dataclasses.replace(p, variants={**p.variants, "generator_speed_rule": rule})
    return {s.branch: s for s in solve(q, speed_sweep=False).solutions}


def _throttle_max(sol: Any) -> float:
    """The largest cruise throttle over the fuel nodes (1: the engine is at full power)."""
    return max(v for k, v in sol.values.items() if k.startswith("cruise.") and k.endswith(".throttle"))


def design_rows(problems: Path, figdir: Path) -> list[Row]:
    """R7, R8, R10 (Figs 53/57-59, Sec 4.2): the W_p = 400 lb, W_f0 = 15 lb design, geared and direct, under the
    default model and the closest reading, with both design rules."""
    p = load_problem(problems / "hybrid_400lb.yaml")
    d = {(m, r): _by_branch(closest(p) if m == "v" else p, r) for m in ("d", "v") for r in ("free", "min_egg")}
    for sol, fig in ((d[("d", "free")][DD], "fig57_hybrid_weights_direct"),
                     (d[("d", "free")][GB], "fig58_hybrid_weights_geared")):
        plots.mass_breakdown(sol.values, figdir / f"{fig}.png", p.arch.MASS_ITEMS, 4, sol.branch)
    rng = {k: (v[GB]["range"] / MI, v[DD]["range"] / MI) for k, v in d.items()}

    def r7(k: tuple[str, str]) -> list[Check]:
        g, dd = rng[k]
        return [near("range 2.0/0.3", g, 28.0, 4.0, "mi", trend=g > dd, fmt=".1f"),
                near("range direct", dd, 18.0, 3.0, "mi", trend=g > dd, fmt=".1f"),
                near("gear benefit", 100 * (g / dd - 1), 100 * (28 / 18 - 1), 15.0, "%", trend=g > dd, fmt=".0f")]

    def txt(k: tuple[str, str]) -> str:
        g, dd = rng[k]
        return f"{g:.1f} vs {dd:.1f} mi (+{100 * (g / dd - 1):.0f} %)"

    rows = [row("R7", "Fig 53", "W_p = 400 lb, W_f0 = 15 lb: ~28 mi (n_gbI = 2, n_gbII = 0.3) vs ~18 mi direct drive",
                f"{txt(('d', 'free'))}; {MIN_EGG}: {txt(('d', 'min_egg'))}", r7(("d", "free")),
                rule=f"{FREE} (checked); {MIN_EGG} shown", variant=f"{txt(('v', 'free'))}; {MIN_EGG}: "
                f"{txt(('v', 'min_egg'))}", variant_checks=r7(("v", "free")))]

    def r8(k: tuple[str, str]) -> tuple[list[Check], str]:
        g = d[k][GB]
        v, thr = units.convert(g["cruise_speed"], "kt"), _throttle_max(g)
        return ([near("v_mr 2.0/0.3", v, 60.0, 6.0, "kt", trend=True, fmt=".0f"),
                 claim("v_mr is a speed optimum (engine below full throttle)", thr < 0.999, fail=QUALITATIVE)],
                f"{v:.0f} kt (2.0/0.3; largest cruise throttle {thr:.3f}), "
                f"{units.convert(d[k][DD]['cruise_speed'], 'kt'):.0f} kt (direct)")

    (c8d, t8d), (c8v, t8v) = r8(("d", "free")), r8(("v", "free"))
    rows.append(row("R8", "Fig 59", "hybrid speed for max range about 60 kt", t8d, c8d, rule=FREE, variant=t8v,
                    variant_checks=c8v, note="under the closest reading the range still rises with speed where the "
                    "engine (sized at hover, beta_h = 0.95) reaches full throttle: v_mr is the engine's power limit, "
                    "not the bottom of a power bucket, so the 60 kt agreement is not the report's mechanism."))

    def r10(k: tuple[str, str]) -> tuple[list[Check], str]:
        g, dd = d[k][GB], d[k][DD]
        f, fd = 100 * g["fuel_mass"] / g["empty_mass"], 100 * dd["fuel_mass"] / dd["empty_mass"]
        return [near("fuel / empty weight (2.0/0.3)", f, 5.0, 1.0, "%", fmt=".1f")], \
            f"{f:.1f} % (2.0/0.3), {fd:.1f} % (direct)"

    (c10d, t10d), (c10v, t10v) = r10(("d", "free")), r10(("v", "free"))
    rows.append(row("R10", "Sec 4.2", "fuel ~5 % of empty weight (W_p = 400, W_f0 = 15 lb)", t10d, c10d, rule=FREE,
                    variant=t10v, variant_checks=c10v))
    return rows


def _speed_curves(res: Any) -> tuple[dict[str, np.ndarray], ...]:
    v = {b: np.array([units.convert(x, "kt") for x in res.column("cruise_speed", b)]) for b in (GB, DD)}
    vr = {b: np.array(res.column("cruise.virtual_ratio", b), float) for b in (GB, DD)}
    rg = {b: np.array(res.column("range", b), float) / MI for b in (GB, DD)}
    pw = {b: np.array([units.convert(x, "hp") for x in res.column("cruise.engine_power", b)]) for b in (GB, DD)}
    return v, vr, rg, pw


def _r9_checks(v: np.ndarray, vr: np.ndarray, rg: np.ndarray) -> tuple[list[Check], str]:
    fin = np.isfinite(vr) & np.isfinite(rg)
    if not fin.any():
        return [claim("the speed sweep solves", False)], "no speed solved"
    k = int(np.nanargmax(np.where(fin, rg, np.nan)))
    j0 = int(np.argmax(fin))
    kp = int(np.nanargmax(np.where(fin, vr, np.nan)))
    rises = vr[k] > vr[j0]
    return ([near(f"Omega_r/Omega_e at {v[j0]:.0f} kt", vr[j0], 0.3, 0.05, trend=rises, fmt=".2f"),
             near(f"Omega_r/Omega_e at v_mr ({v[k]:.0f} kt)", vr[k], 0.6, 0.05, trend=rises, fmt=".2f"),
             claim("the ratio rises up to v_mr (peak at or after v_mr)", kp >= k, fail=QUALITATIVE)],
            f"{vr[j0]:.2f} at {v[j0]:.0f} kt, {vr[k]:.2f} at v_mr ({v[k]:.0f} kt), peak {vr[kp]:.2f} at "
            f"{v[kp]:.0f} kt")


def virtual_ratio_row(problems: Path, figdir: Path) -> Row:
    """R9 (Figs 59/60, direct and geared): the virtual gear ratio Omega_r/Omega_e over forward speed."""
    out = {}
    for variant in ("derived", "closest"):
        v, vr, rg, pw = _speed_curves(sweep(problems, "fig59_60_hybrid_vs_speed", variant))
        out[variant] = _r9_checks(v[GB], vr[GB], rg[GB])
        lab = {GB: "2.0/0.3", DD: "direct"}
        tag = "" if variant == "derived" else f"_{CLOSEST_LABEL.replace('+', '')}"
        vplots.panels([("range [mi]", [(lab[b], v[b], rg[b]) for b in (GB, DD)],
                        [{"kind": "vline", "x": 60.0, "label": "v_mr ~ 60 kt"}]),
                       ("engine power [hp]", [(lab[b], v[b], pw[b]) for b in (GB, DD)], []),
                       ("virtual ratio", [(lab[b], v[b], vr[b]) for b in (GB, DD)],
                        [{"kind": "point", "x": 5.0, "y": 0.3, "label": "~0.3 near hover"},
                         {"kind": "point", "x": 60.0, "y": 0.6, "label": "~0.6 at v_mr"}])],
                      "forward speed [kt]", f"Figs 59/60: hybrid, W_p = 400 lb, W_f0 = 15 lb, {MIN_EGG}"
                      + ("" if variant == "derived" else f", {CLOSEST_LABEL}"),
                      figdir / f"fig59_60_hybrid_speed{tag}.png")
    return row("R9", "Fig 60", "virtual gear ratio Omega_r/Omega_e ~0.3 near hover, ~0.6 at v_mr",
               out["derived"][1], out["derived"][0], rule=MIN_EGG, variant=out["closest"][1],
               variant_checks=out["closest"][0],
               note="not explained. The level at v_mr is set by the motor speed the rotor needs (Omega_m = "
               "Omega_r / n_gbII) against the engine speed of minimum fuel flow for the cruise power; the tool's "
               "engine runs faster at cruise than a ratio of 0.6 allows. Best hypothesis: the report's running "
               "line is its Fig 48-50 line (full-throttle matching, V4) rather than the design's free engine "
               "speed, which would lower Omega_e at part power.")
