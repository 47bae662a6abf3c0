"""Figures of a comparison: the grouped mass breakdown, payload-range (payload-endurance) diagrams of several
frozen designs on one plot, and the architecture map (regions by winner, margin contours, infeasible cells)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from hybridopt.output.plots.style import (
    STYLE,  # noqa: E402
    save_figure_atomic,  # noqa: E402
)
from hybridopt.output.result import branch_of  # noqa: E402
from hybridopt.util.quantities import display_unit, kind_of, label, to_display  # noqa: E402

OK = ("optimal", "acceptable")
COLORS = {"battery_electric": "tab:blue", "ic_engine": "tab:red", "series_hybrid": "tab:green", "none": "0.85"}
MARKERS = {"battery_electric": "x", "ic_engine": "+", "series_hybrid": "1"}


def _color(arch: str, i: int) -> str:
    return COLORS.get(arch, f"C{i + 3}")


def grouped_mass_breakdown(res: Any, path: Path, system: str = "us") -> list[Path]:
    """Component masses of every architecture's best design side by side (one group per component)."""
    items: dict[str, dict[str, float]] = {}
    for arch, r in res.results.items():
        if r.best is None:
            continue
        n_r = branch_of(r.problem, r.best).n_rotors
        for lab, name, per_rotor in r.problem.arch.MASS_ITEMS:
            if name in r.best.values:
                items.setdefault(lab, {})[arch] = (n_r if per_rotor else 1) * r.best[name]
    archs = [a for a, r in res.results.items() if r.best is not None]
    if not archs:
        return []
    unit = display_unit("mass", system)
    with plt.rc_context(STYLE):
        # horizontal bars: the component names read level, never rotated into each other
        fig, ax = plt.subplots(figsize=(7.5, 1.0 + 0.25 * len(items) * max(1.0, len(archs) / 2)))
        width = 0.8 / len(archs)
        ys = np.arange(len(items))[::-1]
        for k, arch in enumerate(archs):
            vals = [to_display(items[lab].get(arch, 0.0), "mass", system)[0] for lab in items]
            gross = to_display(res.results[arch].best["gross_mass"], "mass", system)[0]
            ax.barh(ys - (k - (len(archs) - 1) / 2) * width, vals, width, color=_color(arch, k),
                    label=f"{arch} (gross {gross:.0f} {unit})")
        ax.set_yticks(ys, list(items))
        ax.set_xlabel(f"mass [{unit}]")
        ax.set_ylabel("component")
        ax.set_title(f"Mass breakdown by architecture: {res.comparison.name}")
        ax.legend(fontsize=7)
        fig.tight_layout()
        save_figure_atomic(fig, path)
        plt.close(fig)
    return [path]


def payload_range_plot(curves: list[tuple[str, list[dict[str, Any]], str]], path: Path, title: str,
                       system: str = "us") -> Path:
    """The aircraft payload-range (or payload-endurance) diagram: payload up, range (endurance) across, one
    curve per frozen design ``(label, off-design sweep rows, objective)``; each ends at its last feasible
    payload, and the first payload it cannot lift is drawn dashed with the limit named."""
    from hybridopt.util.quantities import kind_of

    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        obj = curves[0][2]
        kind = kind_of(obj)
        ends = 0
        for k, (lab, rows, _) in enumerate(curves):
            ok = sorted((r for r in rows if r["status"] in OK), key=lambda r: r["payload"])
            color = _color(lab, k)
            ax.plot([to_display(r["objective"], kind, system)[0] for r in ok],
                    [to_display(r["payload"], "mass", system)[0] for r in ok], "o-", ms=3, color=color, label=lab)
            bad = sorted((r for r in rows if r["status"] not in OK), key=lambda r: r["payload"])
            above = [r for r in bad if not ok or r["payload"] > ok[-1]["payload"]]
            if above:
                first = above[0]
                pl = to_display(first["payload"], "mass", system)[0]
                ax.axhline(pl, color=color, ls="--", lw=0.8)
                # stacked below the line (several designs may end at the same payload), short and wrapped:
                # the whole reason is in the CSV's limit column
                ax.annotate(_end_note(lab, first, pl, display_unit("mass", system)), (0, pl), fontsize=6,
                            xytext=(3, -9 - 16 * ends), textcoords="offset points", color=color, va="top")
                ends += 1
        ax.set_xlabel(label(obj, kind, system))
        ax.set_ylabel(label("payload", "mass", system))
        ax.set_xlim(left=0)
        ax.set_title(title)
        ax.legend(fontsize=7)
        fig.tight_layout()
        save_figure_atomic(fig, path)
        plt.close(fig)
    return path


def _end_note(lab: str, row: dict[str, Any], payload: float, unit: str) -> str:
    """'ic_engine cannot lift 500 lb: engine throttle would be 1.047 > 1 at the vertical takeoff', wrapped."""
    import textwrap

    why = row.get("limit") or row.get("violated") or row["status"]
    if why.startswith("vertical ") and "(" in why:  # the first limit of 'vertical takeoff infeasible (...)'
        why = why[why.index("(") + 1:].rstrip(")")
    return textwrap.fill(f"{lab} cannot lift {payload:.0f} {unit}: {why.split('; ')[0]}", 60)


def payload_range_plots(results: dict[str, Any], folder: Path, system: str = "us") -> list[Path]:
    """One payload-range plot per off-design payload sweep name, with every result (architecture) having it."""
    names: dict[str, list[tuple[str, list[dict[str, Any]], str]]] = {}
    for arch, r in results.items():
        for name, rows in r.off_design_sweeps.items():
            case = next(c for c in r.problem.off_design if c["name"] == name)
            if "payload" in case["sweep"] and "fuel_fraction" not in case["sweep"]:
                names.setdefault(name, []).append((arch, rows, case["objective"]))
    out = []
    for name, curves in names.items():
        stem = "".join(ch if ch.isalnum() else "_" for ch in name).strip("_")
        out.append(payload_range_plot(curves, Path(folder) / f"payload_{curves[0][2]}_{stem}.png",
                                      f"Payload-{curves[0][2]} of the frozen designs: {name}", system))
    if len(results) == 1:  # one design's cases (conditions, payloads) overlaid, one figure per objective
        by_objective: dict[str, list[tuple[str, list[dict[str, Any]], str]]] = {}
        for name, curves in names.items():
            by_objective.setdefault(curves[0][2], []).append((name, curves[0][1], curves[0][2]))
        for obj, curves in by_objective.items():
            if len(curves) > 1:
                out.append(payload_range_plot(curves, Path(folder) / f"payload_{obj}_all_cases.png",
                                              f"Payload-{obj} of the frozen design: every case", system))
    return out


def map_plot(result: Any, path: Path, system: str = "us") -> Path:
    """Regions coloured by winner, contours of the winner's margin [%], infeasible cells marked per
    architecture."""
    from matplotlib.colors import ListedColormap

    if result.y.flat:  # a one-axis map: a line plot
        return line_map_plot(result, path, system)
    cmp, x, y = result.comparison, result.x, result.y
    archs = cmp.architectures
    order = [*archs, "none"]
    nx, ny = len(x.values), len(y.values)
    xs = np.array([to_display(v, x.kind, system)[0] for v in x.values])
    ys = np.array([to_display(v, y.kind, system)[0] for v in y.values])
    win = np.zeros((ny, nx))
    margin = np.full((ny, nx), np.nan)
    for r, (j, i) in zip(result.rows, ((j, i) for j in range(ny) for i in range(nx)), strict=True):
        win[j, i] = order.index(r["winner"])
        margin[j, i] = r["margin"]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(7, 4.8))
        cmap = ListedColormap([_color(a, k) for k, a in enumerate(order)])
        ax.pcolormesh(xs, ys, win, cmap=cmap, vmin=-0.5, vmax=len(order) - 0.5, shading="nearest", alpha=0.45)
        if nx > 1 and ny > 1 and np.isfinite(margin).sum() > 3:
            finite = margin[np.isfinite(margin)]
            levels = [lv for lv in (1, 2, 5, 10, 20, 50, 100) if finite.min() < lv < finite.max()]
            if levels:
                cs = ax.contour(xs, ys, np.where(np.isfinite(margin), margin, np.nan), levels=levels, colors="k",
                                linewidths=0.6)
                ax.clabel(cs, fmt="%g %%", fontsize=6)
        for k, a in enumerate(archs):
            bad = [(to_display(r["x"], x.kind, system)[0], to_display(r["y"], y.kind, system)[0])
                   for r in result.rows if r[f"{a}.status"] not in OK]
            if bad:
                ax.scatter(*zip(*bad, strict=True), marker=MARKERS.get(a, "x"), color=_color(a, k), s=18,
                           label=f"{a} infeasible")
        for k, a in enumerate(order):
            if any(r["winner"] == a for r in result.rows):
                ax.fill_between([], [], color=_color(a, k), alpha=0.45, label=f"{a} wins" if a != "none"
                                else "none feasible")
        finish(fig, ax, path, (label(x.name, x.kind, system), label(y.name, y.kind, system)),
               f"Architecture map: {cmp.sense} {cmp.objective} (contours: winner's margin)", 6)
    return path


def finish(fig: Any, ax: Any, path: Path, labels: tuple[str, str], title: str, legend_size: float) -> None:
    """A map figure's axis labels, title and legend (outside the axes, on the right); laid out, saved, closed."""
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(title)
    ax.legend(fontsize=legend_size, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save_figure_atomic(fig, path)
    plt.close(fig)


def _finite(v: float) -> bool:
    return v is not None and math.isfinite(v)


# the one-axis map (``hybridopt map --x NAME=...`` alone): each architecture's objective against the axis, the
# winner's stretch of the axis shaded in its colour, infeasible points left out (a gap) and marked on the axis
def _winner_spans(xs: list[float], winners: list[str]) -> list[tuple[float, float, str]]:
    """(from, to, winner) of each run of equal winners, each cell reaching halfway to its neighbours."""
    edges = [xs[0]] + [(a + b) / 2 for a, b in zip(xs, xs[1:], strict=False)] + [xs[-1]]
    out: list[tuple[float, float, str]] = []
    for i, w in enumerate(winners):
        if out and out[-1][2] == w:
            out[-1] = (out[-1][0], edges[i + 1], w)
        else:
            out.append((edges[i], edges[i + 1], w))
    return out


def line_map_plot(result: Any, path: Path, system: str = "us") -> Path:
    """Draw the one-axis map of ``result`` (:class:`hybridopt.output.result.MapResult`) to ``path``."""
    cmp, x = result.comparison, result.x
    okind = kind_of(cmp.objective)
    xs = [to_display(r["x"], x.kind, system)[0] for r in result.rows]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(7, 4.2))
        colors = {a: _color(a, k) for k, a in enumerate(cmp.architectures)} | {"none": "0.85"}
        for lo, hi, w in _winner_spans(xs, [r["winner"] for r in result.rows]):
            ax.axvspan(lo, hi, color=colors.get(w, "0.85"), alpha=0.15, lw=0)
        for a in cmp.architectures:
            ys = [to_display(r[f"{a}.objective"], okind, system)[0] if r[f"{a}.status"] in OK else float("nan")
                  for r in result.rows]
            ax.plot(xs, ys, marker="o", ms=3, color=colors[a], label=a)
            bad = [xv for xv, r in zip(xs, result.rows, strict=True) if r[f"{a}.status"] not in OK]
            if bad:
                ax.plot(bad, [0.0] * len(bad), ls="none", marker="x", color=colors[a], clip_on=False,
                        transform=ax.get_xaxis_transform(), label=f"{a} infeasible")
        finish(fig, ax, path, (label(x.name, x.kind, system), label(f"{cmp.objective} ({cmp.sense})", okind, system)),
               f"Architecture map: {cmp.sense} {cmp.objective}, shaded by the winner", 7)
    return path
