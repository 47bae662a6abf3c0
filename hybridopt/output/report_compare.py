"""Outputs of a comparison and of an architecture map: the comparison table, ``result.yaml`` with its
``comparison:`` list, payload-range CSV files, ``map.csv``; each architecture's full result in its subfolder."""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path
from typing import Any

import yaml

from hybridopt.output import report, yaml_text
from hybridopt.output.result import OK
from hybridopt.output.tables import _number, csv_text
from hybridopt.util.files import make_folder, write_text_atomic
from hybridopt.util.quantities import display_unit, kind_of, label, sigma_display, to_display

TABLE = (("gross_mass", "gross"), ("empty_mass", "empty"), ("battery_mass", "battery"), ("fuel_mass", "fuel"),
         ("mission.battery_charge_used", "charge used"), ("fuel_used", "fuel used"), ("mission_time", "time"))


def _q(v: float, kind: str, sigma: float | None = None) -> dict[str, Any]:
    """``{value, unit}`` in SI, with ``sigma`` (SI) where one is given."""
    from hybridopt.util.quantities import si_unit

    q = {"value": v if math.isfinite(v) else None, "unit": si_unit(kind)}
    if sigma is not None:
        q["sigma"] = sigma if math.isfinite(sigma) else None
    return q


def _cell(sol: Any, name: str, system: str) -> str:
    if sol is None or name not in sol.values:
        return "-"
    if name in ("battery_mass", "mission.battery_charge_used") and \
            abs(sol.values.get("battery_mass", 1.0)) < report.ABSENT_MASS:
        return "none"  # no battery (the no-battery family's), as the single solve's summary says it
    if name == "mission.battery_charge_used":
        return f"{100 * sol[name]:.0f} %"
    v, u = sol.display(name, system)
    return f"{report._fmt(v)} {u}".strip()


def _fixed_text(cmp: Any, arch: str, system: str) -> str:
    from hybridopt.util.quantities import kind_of

    items = [f"{n} = {report._fmt(to_display(v, kind_of(n), system)[0])} {to_display(v, kind_of(n), system)[1]}"
             .strip() for n, v in cmp.fixed(arch)]
    return ", ".join(items) or "nothing (every design variable free)"


def comparison_summary(res: Any, system: str = "us") -> str:
    """The comparison table (one row per architecture), the winner and its margin, what was fixed and what
    ignored per architecture."""
    cmp = res.comparison
    p0 = next(iter(cmp.problems.values()))
    lines = [f"hybridopt comparison: {cmp.name} (payload {report._fmt(to_display(p0.payload, 'mass', system)[0])} "
             f"{display_unit('mass', system)}, objective: {cmp.sense} {cmp.objective})"]
    objs = {a: report.fmt_objective(r.best, system) if r.best is not None else "-" for a, r in res.results.items()}
    width = max(12, *map(len, objs.values()))  # "1,186 +- 98.09 lb" with an uncertainty
    head = f"  {'architecture':<17} {'status':<11} {'best branch':<26} {cmp.objective:>{width}}"
    head += "".join(f" {t:>11}" for _, t in TABLE)
    lines.append(head)
    for arch, r in res.results.items():
        b = r.best
        line = f"  {arch:<17} {r.status:<11} {(b.branch if b else '-'):<26} {objs[arch]:>{width}}"
        line += "".join(f" {_cell(b, n, system):>11}" for n, _ in TABLE)
        lines.append(line)
    lines += verdict_lines(res, system)
    win, margin = res.winner
    if win == "none":
        lines.append("winner: none (no architecture found a feasible design)")
    else:
        objs = res.objectives()
        ranked = sorted((a for a in objs if math.isfinite(objs[a])), key=lambda a: objs[a],
                        reverse=cmp.sense == "max")
        if len(ranked) > 1:
            b, s = res.results[win].best, res.results[ranked[1]].best
            d, u = to_display(abs(b.objective - s.objective), b.objective_kind, system)
            lines.append(f"winner: {win}, {cmp.sense} {cmp.objective} better than {ranked[1]} by {report._fmt(d)} "
                         f"{u} ({margin:.1f} %)")
        else:
            lines.append(f"winner: {win} (the only feasible architecture)")
    lines += spread_lines(res, system)
    lines.append("fixed per architecture (everything else free):")
    lines += [f"  {a}: {_fixed_text(cmp, a, system)}" for a in cmp.architectures]
    ign = {a: v for a, v in cmp.ignored.items() if v}
    if ign:
        lines.append("ignored for an architecture that does not have it:")
        lines += [f"  {a}: {', '.join(v)}" for a, v in ign.items()]
    return "\n".join(lines)


def spread_lines(res: Any, system: str = "us") -> list[str]:
    """Whether the winner is clear under the ``uncertainty`` (:meth:`~hybridopt.trades.compare.
    ComparisonResult.spread`): the difference against its first-order sigma, in words; none without one."""
    sp = res.spread()
    if sp is None:
        return []
    kind = res.results[sp["winner"]].best.objective_kind

    def d(v: float) -> str:
        return report._fmt(sigma_display(v, kind, system))

    unit = display_unit(kind, system)
    verdict = "clear" if sp["clear"] else "not clear"
    return [f"winner {verdict} under the uncertainty: the difference to {sp['runner_up']}, {d(sp['difference'])} "
            f"{unit}, is {sp['z']:.2f} sigma of the difference (+- {d(sp['sigma'])} {unit}, first order, the "
            f"shared parameters moving both designs; {d(sp['independent'])} {unit} if they were independent); "
            f"P({sp['winner']} better) = {100 * sp['probability']:.4g} %"]


def arch_verdict(r: Any, system: str = "us") -> str:
    """One architecture of a comparison in words: why it has no feasible design (its binding leg, else its
    limits; :mod:`hybridopt.output.answers`), or the limits binding at its optimum."""
    from hybridopt.output.answers import active_words

    b = r.best
    if b is None:
        why = list(getattr(r, "infeasibility", {}).get("lines") or [])
        why = why or [report._failure(s, r.problem, system) for s in r.solutions[:2]]
        return "no feasible design: " + "; ".join(why[:3])
    words = active_words(b, r.problem, system)
    return "limited by " + "; ".join(words) if words else "no limit binding"


def verdict_lines(res: Any, system: str = "us") -> list[str]:
    """:func:`arch_verdict` of every architecture of a comparison, one line each."""
    return [f"  {arch}: {arch_verdict(r, system)}" for arch, r in res.results.items()]


def comparison_dict(res: Any) -> dict[str, Any]:
    """``result.yaml`` of a comparison: the problem, the winner, ``comparison:`` (one entry per architecture,
    its full result below it)."""
    cmp = res.comparison
    win, margin = res.winner
    entries = []
    for arch, r in res.results.items():
        b = r.best
        kind = b.objective_kind if b is not None else "dimensionless"
        entries.append({"architecture": arch, "status": r.status, "best_branch": b.branch if b else None,
                        "objective": _q(b.objective if b else math.nan, kind,
                                        b.sigma.get(b.objective_name) if b is not None and b.sigma else None),
                        "gross_mass": _q(b["gross_mass"] if b and "gross_mass" in b.values else math.nan, "mass"),
                        "fixed": {n: v for n, v in cmp.fixed(arch)}, "ignored": cmp.ignored.get(arch, []),
                        "result": report.result_dict(r)})
    from hybridopt.output.provenance import provenance

    return {"provenance": provenance(cmp.source),
            "problem": {"name": cmp.name, "source": cmp.source, "architectures": cmp.architectures,
                        "objective": cmp.objective, "sense": cmp.sense},
            "status": res.status, "winner": win, "margin_percent": margin if math.isfinite(margin) else None,
            **({"winner_spread": _spread_dict(sp, kind_of(cmp.objective))} if (sp := res.spread()) else {}),
            "comparison": entries}


def _spread_dict(sp: dict[str, Any], kind: str) -> dict[str, Any]:
    """The ``winner_spread`` of a comparison's ``result.yaml``: the difference and its sigmas in SI."""
    return {"runner_up": sp["runner_up"], "difference": _q(sp["difference"], kind),
            "sigma": _q(sp["sigma"], kind), "independent_sigma": _q(sp["independent"], kind),
            "z": sp["z"], "probability": sp["probability"], "clear": bool(sp["clear"])}




def write_comparison(res: Any, folder: str | Path, *, plots: bool = True, system: str = "us") -> list[Path]:
    """``result.yaml`` (with ``comparison:``), each architecture's own result folder, the grouped mass
    breakdown and the payload-range plots of every architecture on one plot per off-design sweep."""
    folder = make_folder(folder)

    written = [write_text_atomic(folder / "result.yaml", yaml_text.dump(comparison_dict(res))),
               write_comparison_csv(res, folder, system)]
    for arch, r in res.results.items():
        sub = make_folder(folder / arch)
        written += report.write_result(r, sub, plots=plots, system=system)
    if plots:
        from hybridopt.output.plots import compare as plots_compare

        written += plots_compare.grouped_mass_breakdown(res, folder / "mass_breakdown.png", system)
        written += plots_compare.payload_range_plots(res.results, folder, system)
    return written


def map_summary(result: Any, system: str = "us") -> str:
    """Where each architecture wins on the map, and the cells none can fly."""
    cmp, x, y = result.comparison, result.x, result.y
    over = x.name if y.flat else f"{x.name} x {y.name}"
    lines = [f"hybridopt map: {cmp.name}, {cmp.sense} {cmp.objective} over {over} "
             f"({len(x.values)} x {len(y.values)} cells, {result.points} solves in {result.wall_time:.1f} s, "
             f"{result.points / max(result.wall_time, 1e-9):.1f} points/s)"
             + (" - INTERRUPTED" if result.interrupted else "")]
    for arch, n, (x0, x1), (y0, y1) in result.verdict():
        ux, uy = display_unit(x.kind, system), display_unit(y.kind, system)
        def d(v: float, kind: str) -> str:
            return report._fmt(to_display(v, kind, system)[0])

        on_y = "" if y.flat else f", {y.name} {d(y0, y.kind)}..{d(y1, y.kind)} {uy}"
        lines.append(f"  {arch:<17} wins {n:>4} cells: {x.name} {d(x0, x.kind)}..{d(x1, x.kind)} {ux}{on_y}"
                     if arch != "none" else f"  no architecture feasible in {n} cells")
    for arch in cmp.architectures:
        bad = sum(1 for r in result.rows if r[f"{arch}.status"] not in OK)
        lines.append(f"  {arch}: infeasible or failed in {bad} of {len(result.rows)} cells")
    return "\n".join(lines)


def write_map(result: Any, folder: str | Path, *, plots: bool = True, system: str = "us") -> list[Path]:
    """``map.csv`` (x, y with units in the header, winner, margin, each architecture's objective - and its
    first-order sigma with an ``uncertainty`` - status and best branch), ``map.yaml``
    (axes, timing, per-winner regions) and ``map.png``."""
    from hybridopt.util.quantities import kind_of

    folder = make_folder(folder)
    cmp, x, y = result.comparison, result.x, result.y
    okind = kind_of(cmp.objective)
    ys = [] if y.flat else [label(y.name, y.kind, system)]  # a one-axis map has no y column
    head = [label(x.name, x.kind, system), *ys, "winner", "margin [%]"]
    sig = [a for a in cmp.architectures if cmp.problems[a].uncertainty is not None]
    for a in cmp.architectures:
        head += [label(f"{a} {cmp.objective}", okind, system)]
        head += [label(f"{a} {cmp.objective} sigma", okind, system)] if a in sig else []
        head += [f"{a} status", f"{a} branch", f"{a} violated"]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(head)
    for r in result.rows:
        at_y = [] if y.flat else [f"{to_display(r['y'], y.kind, system)[0]:.6g}"]
        line = [f"{to_display(r['x'], x.kind, system)[0]:.6g}", *at_y,
                r["winner"], f"{r['margin']:.4g}" if math.isfinite(r["margin"]) else ""]
        for a in cmp.architectures:
            for v in [r[f"{a}.objective"], *([r[f"{a}.objective sigma"]] if a in sig else [])]:
                line.append(f"{to_display(v, okind, system)[0]:.6g}" if math.isfinite(v) else "")
            line += [r[f"{a}.status"], r[f"{a}.branch"], r[f"{a}.violated"]]
        w.writerow(line)
    from hybridopt.output.provenance import provenance

    meta = {"provenance": provenance(cmp.source),
            "name": cmp.name, "source": cmp.source, "objective": cmp.objective, "sense": cmp.sense, "units": system,
            "x": {"name": x.name, "unit": display_unit(x.kind, system)},
            "y": None if y.flat else {"name": y.name, "unit": display_unit(y.kind, system)},
            "cells": len(result.rows), "solves": result.points, "wall_time_s": result.wall_time,
            "interrupted": result.interrupted, "summary": map_summary(result, system).splitlines()}
    written = [write_text_atomic(folder / "map.csv", buf.getvalue()),
               write_text_atomic(folder / "map.yaml", yaml.safe_dump(meta, sort_keys=False))]
    if plots:
        from hybridopt.output.plots import compare as plots_compare

        written.append(plots_compare.map_plot(result, folder / "map.png", system))
    return written


def comparison_table(res: Any, system: str = "us") -> tuple[list[str], list[list[str]]]:
    """(header, rows) of ``comparison.csv``: one row per architecture, its best branch, objective and the
    comparison table's quantities (units in the header), its verdict in words; the winner marked."""
    cmp = res.comparison
    win, margin = res.winner
    okind = kind_of(cmp.objective)
    kinds = {n: kind_of(n) for n, _ in TABLE}
    head = ["architecture", "winner", "status", "best branch", label(f"{cmp.objective} ({cmp.sense})", okind,
                                                                     system)]
    sigma = any(p.uncertainty is not None for p in cmp.problems.values())  # its first-order sigma beside it
    head += [label(f"{cmp.objective} sigma", okind, system)] if sigma else []
    head += [label(n, kinds[n], system) if n != "mission.battery_charge_used" else "battery charge used [%]"
             for n, _ in TABLE] + ["margin of the winner [%]", "verdict"]
    rows = []
    for arch, r in res.results.items():
        b = r.best
        row = [arch, "yes" if arch == win else "", r.status, b.branch if b else "",
               _number(b.objective if b else None, okind, system)]
        row += [_number(b.sigma.get(b.objective_name) if b is not None and b.sigma else None, okind, system)
                ] if sigma else []
        for n, _ in TABLE:
            v = b.values.get(n) if b is not None else None
            row.append(_number(100 * v if n == "mission.battery_charge_used" and v is not None else v,
                               "dimensionless" if n == "mission.battery_charge_used" else kinds[n], system))
        row += [f"{margin:.4g}" if arch == win and math.isfinite(margin) else "", arch_verdict(r, system)]
        rows.append(row)
    return head, rows


def write_comparison_csv(res: Any, folder: Path, system: str = "us") -> Path:
    """``comparison.csv`` of a comparison (:func:`comparison_table`)."""
    return write_text_atomic(Path(folder) / "comparison.csv", csv_text(*comparison_table(res, system)))
