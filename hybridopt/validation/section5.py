"""Section 5 rows (R16, Figs 70-75): the three Table 7 designs at partial payload, on onboard energy and on the
drop-off mission, under the default model and the closest reading; and the same study with every design free."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from hybridopt.components.parameters import DeSmidt2020
from hybridopt.inputs.loader import load_problem
from hybridopt.output.plots import validation as vplots
from hybridopt.solvers.orchestrator import solve
from hybridopt.util import units
from hybridopt.validation.common import CLOSEST_LABEL, LB, MI, Check, Row, claim, closest, row, sweep, xy

ARCHS = (("battery_electric", "battery-electric"), ("ic_engine", "IC engine"), ("series_hybrid", "hybrid"))
R6_BAND = (25.0, 30.0)

#: by architecture label: the solved design, its Fig 70 off-design sweep and its Fig 75 drop-off sweep
Designs = tuple[dict[str, Any], dict[str, list[dict[str, Any]]], dict[str, list[dict[str, Any]]]]


def section5_rows(problems: Path, figdir: Path) -> list[Row]:
    """R16 and S5-free, with Figs 70-75 redrawn into ``figdir`` (the studies are solved in this order)."""
    runs = {v: table7_designs(problems, figdir, v) for v in ("derived", "closest")}
    be_row = energy_figure(problems, figdir)
    dropoff_figures(problems, figdir)
    return [be_row, table7_row(runs), free_designs_row(problems, figdir, *runs["derived"][:2])]


def table7_designs(problems: Path, figdir: Path, variant: str = "derived") -> Designs:
    """The Table 7 designs solved with their off-design sweeps (``variant`` "closest": under the closest
    reading); Figs 70a/70b/75 redrawn."""
    designs, curves, drop = {}, {}, {}
    for arch, label in ARCHS:
        p = load_problem(problems / f"section5_{arch}.yaml")
        res = solve(closest(p) if variant == "closest" else p)
        designs[label] = res.best
        curves[label] = res.off_design_sweeps.get("Fig 70 range vs payload", [])
        drop[label] = res.off_design_sweeps.get("Fig 75 drop-off vs payload", [])
    tag, sub = ("", "") if variant == "derived" else (f"_{CLOSEST_LABEL.replace('+', '')}", f", {CLOSEST_LABEL}")
    pl = {k: [units.convert(r["payload"], "lb") for r in v] for k, v in curves.items()}
    vplots.figure([(k, pl[k], [r["range"] / MI for r in v]) for k, v in curves.items()], "actual payload [lb]",
                  "maximum range [mi]", f"Fig 70a: Table 7 designs (W_p = 400 lb) at partial payload{sub} "
                  "(report: hybrid highest at partial payload)", figdir / f"fig70a_partial_payload_range{tag}.png",
                  optima=False)
    vplots.figure([(k, pl[k], [units.convert(r.get("mission.0.cruise.speed", math.nan), "kt") for r in v])
                   for k, v in curves.items()], "actual payload [lb]", "speed for maximum range [kt]",
                  f"Fig 70b: speed for maximum range{sub} (report at 400 lb: IC fastest, hybrid slowest)",
                  figdir / f"fig70b_partial_payload_speed{tag}.png", optima=False)
    vplots.figure([(k, [units.convert(r["payload"], "lb") for r in v], [r["radius"] / MI for r in v])
                   for k, v in drop.items()], "actual payload [lb]", "drop-off radius [mi]",
                  f"Fig 75: drop-off radius at partial payload (Table 7 designs){sub} (report: hybrid highest)",
                  figdir / f"fig75_dropoff_partial_payload{tag}.png", optima=False)
    return designs, curves, drop


def _be_peak(problems: Path, variant: str) -> tuple[list[Check], str]:
    be = sweep(problems, "fig14_15_gearing_range", variant)
    xs, ys = xy(be, "N_r=4, geared", "battery_mass", "range", payload=400 * LB)
    k = int(np.nanargmax(ys))
    return ([claim("range peaks at an interior battery weight", 0 < k < len(xs) - 1),
             claim("range falls beyond the peak", bool(np.isfinite(ys[-1]) and ys[-1] < ys[k]))],
            f"peak {ys[k] / MI:.1f} mi at W_b = {units.convert(xs[k], 'lb'):.0f} lb; {ys[-1] / MI:.1f} mi at "
            f"{units.convert(xs[-1], 'lb'):.0f} lb")


def energy_figure(problems: Path, figdir: Path) -> Row:
    """Fig 71: range against onboard energy (battery: cells x U_c x Q_c; fuel: mass x LHV); the
    battery-electric part as row R15 (battery-electric)."""
    P = DeSmidt2020
    e71 = []
    be = sweep(problems, "fig14_15_gearing_range")
    xs, ys = xy(be, "N_r=4, geared", "battery_mass", "range", payload=400 * LB)
    e71.append(("battery-electric (n_gb = 0.2)", [m / P.cell_mass * P.cell_voltage * P.cell_capacity / 3.6e6
                                                  for m in xs], list(np.array(ys) / MI)))
    for name, br, label in (("fig39_ic_range_vs_fuel", "X-type", "IC engine (X)"),
                            ("fig54_hybrid_range_vs_fuel", "N_r=4, I geared, II geared", "hybrid (2.0/0.3)")):
        r = sweep(problems, name)
        xs, ys = xy(r, br, "fuel_mass", "range", payload=400 * LB)
        e71.append((label, [m * P.fuel_lhv / 3.6e6 for m in xs], list(np.array(ys) / MI)))
    vplots.figure(e71, "onboard energy [kWh]", "maximum range [mi]", "Fig 71: range vs onboard energy (W_p = "
                  "400 lb)", figdir / "fig71_energy.png",
                  refs=[{"kind": "hband", "lo": R6_BAND[0], "hi": R6_BAND[1],
                         "label": "battery-electric saturates at 25-30 mi"}])
    (cd, td), (cv, tv) = _be_peak(problems, "derived"), _be_peak(problems, "closest")
    return row("R15 (BE)", "Figs 14/71", "battery-electric range does not scale with battery size: it peaks at an "
               "optimum battery and falls beyond (n_gb = 0.2, W_p = 400 lb)", td, cd, variant=tv, variant_checks=cv)


def dropoff_figures(problems: Path, figdir: Path) -> None:
    """Figs 73/74: the drop-off radius of the battery-electric designs and of the three Table 7 designs."""
    f73 = sweep(problems, "fig73_be_dropoff_vs_battery")
    series = []
    for wp in f73.problem.sweep["payload"]:
        xs, ys = xy(f73, "N_r=4, geared", "battery_mass", "objective", payload=wp)
        series.append((f"W_p = {units.convert(wp, 'lb'):.0f} lb", [units.convert(x, "lb") for x in xs],
                       list(np.array(ys) / MI)))
    vplots.figure(series, "battery weight [lb]", "drop-off radius [mi]", "Fig 73a: battery-electric drop-off "
                  "radius (n_gb = 0.2; report: saturates)", figdir / "fig73_be_dropoff.png")
    f74 = {}
    for arch, label in ARCHS:
        r = sweep(problems, f"fig74_dropoff_vs_payload_{arch}")
        f74[label] = ([units.convert(x, "lb") for x in r.column("payload")], [x / MI for x in r.column("objective")])
    vplots.figure([(k, x, y) for k, (x, y) in f74.items()], "design payload [lb]", "drop-off radius [mi]",
                  "Fig 74: drop-off radius vs design payload (report: hybrid highest)", figdir / "fig74_dropoff.png",
                  optima=False)


def _r16(designs: dict[str, Any], curves: dict[str, Any], drop: dict[str, Any]) -> tuple[list[Check], str]:
    rng = {k: d["range"] / MI for k, d in designs.items()}
    spd = {k: units.convert(d.values.get("mission.0.cruise.speed", math.nan), "kt") for k, d in designs.items()}
    part = {k: v[len(v) // 2]["range"] / MI for k, v in curves.items()}  # 200 lb of the 400 lb design payload
    dro = {k: v[len(v) // 2]["radius"] / MI for k, v in drop.items()}
    part_best, drop_best = max(part, key=part.get), max(dro, key=dro.get)
    checks = [claim("full payload: IC longest range", max(rng, key=rng.get) == "IC engine"),
              claim("full payload: battery-electric lowest range", min(rng, key=rng.get) == "battery-electric"),
              Check("full payload: hybrid range / IC range", 100 * (rng["hybrid"] / rng["IC engine"] - 1), -10.0,
                    0.0, 5.0, "%", trend=True, fmt=".1f"),
              claim("full payload: IC fastest", spd["IC engine"] >= max(spd.values()) - 1e-9),
              claim("full payload: hybrid slowest", spd["hybrid"] <= min(spd.values()) + 1e-9),
              claim(f"200 lb actual payload: hybrid longest ({part_best} is)", part_best == "hybrid"),
              claim(f"drop-off at 200 lb: hybrid longest ({drop_best} is)", drop_best == "hybrid")]
    txt = ("full payload range " + ", ".join(f"{k} {v:.1f} mi at {spd[k]:.0f} kt" for k, v in rng.items())
           + "; at 200 lb actual payload " + ", ".join(f"{k} {v:.1f}" for k, v in part.items())
           + f" mi (best: {part_best}); drop-off radius at 200 lb " + ", ".join(f"{k} {v:.1f}" for k, v in dro.items())
           + f" mi (best: {drop_best})")
    return checks, txt


def table7_row(runs: dict[str, Designs]) -> Row:
    """R16: full payload, partial payload and drop-off of the three Table 7 designs, both readings."""
    (cd, td), (cv, tv) = _r16(*runs["derived"]), _r16(*runs["closest"])
    return row("R16", "Sec 5, Figs 70-75", "full payload: IC longest range and fastest, hybrid similar range "
               "(here: within 10 % below IC) at the slowest speed, battery-electric lowest; hybrid best at "
               "partial payload and in the drop-off mission", td, cd, rule="free generator speed (hybrid)",
               variant=tv, variant_checks=cv,
               note="the two readings disagree on Section 5's conclusion, and neither gives all of it: see the "
               "checks of both verdict columns. Under the closest reading the hybrid's engine cruises at full "
               "throttle (R8), so at partial payload the IC engine's constant-speed rotor is the better "
               "machine there.")


def free_designs_row(problems: Path, figdir: Path, designs: dict[str, Any], curves: dict[str, Any]) -> Row:
    """S5-free: the Section 5 study with every design free (each architecture at its own optimum)."""
    pl = {k: [units.convert(r["payload"], "lb") for r in v] for k, v in curves.items()}
    rng = {k: d["range"] / MI for k, d in designs.items()}
    free, free_curves = {}, {}
    for arch, label in ARCHS:
        res = solve(load_problem(problems / f"section5_{arch}_free.yaml"))
        free[label] = res.best
        free_curves[label] = res.off_design_sweeps.get("Fig 70 range vs payload", [])
    vplots.figure([(f"{k} (Table 7)", pl[k], [r["range"] / MI for r in v]) for k, v in curves.items()]
                  + [(f"{k} (free: {free[k].branch})", [units.convert(r["payload"], "lb") for r in v],
                      [r["range"] / MI for r in v]) for k, v in free_curves.items()],
                  "actual payload [lb]", "maximum range [mi]", "Fig 70a with every design free",
                  figdir / "fig70a_free_designs.png", optima=False)
    f_rng = {k: d["range"] / MI for k, d in free.items()}
    f_part = {k: v[len(v) // 2]["range"] / MI for k, v in free_curves.items()}
    gains = [claim(f"free {k} at least its Table 7 range", f_rng[k] >= rng[k] * (1 - 1e-6)) for k in f_rng]
    return row("S5-free", "Sec 5 (extension)", "(not in the report) Section 5 with every design at its own optimum",
               "full payload " + ", ".join(f"{k} {f_rng[k]:.1f} mi ({free[k].branch}; Table 7 {rng[k]:.1f})"
                                           for k in f_rng)
               + "; at 200 lb " + ", ".join(f"{k} {f_part[k]:.1f} mi" for k in f_part)
               + f"; longest at full payload: {max(f_rng, key=f_rng.get)}", gains, rule="free generator speed "
               "(hybrid)")
