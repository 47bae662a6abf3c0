"""Figures of ``hybridopt validate``: the tool's curves with the report's stated values drawn over them.

Series are told apart by marker and line style as well as colour; each curve's maximum (the optimum) is
marked, and so is every feasibility edge (where a curve stops because the design has no solution there).
Reference marks (``refs``) carry the report's numbers: points, horizontal or vertical bands and lines.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hybridopt.output.plots.style import (
    STYLE,  # noqa: E402
    save_figure_atomic,  # noqa: E402
)

Series = tuple[str, Sequence[float], Sequence[float]]
#: a reference mark: {"kind": "point"|"hband"|"vband"|"hline"|"vline", "x"/"y"/"lo"/"hi": ..., "label": ...}
Ref = dict[str, Any]

_MARKERS = ("o", "s", "^", "v", "D", "P", "X", "<", ">", "*")
_LINES = ("-", "--", "-.", ":")
_REPORT = "0.15"  # the report's values in near-black, so they read in grey print too


def _draw_refs(ax: Any, refs: Sequence[Ref]) -> None:
    for r in refs:
        label = f"report: {r['label']}"
        kind = r["kind"]
        if kind == "point":
            ax.plot([r["x"]], [r["y"]], marker=r.get("marker", "*"), ms=11, mfc="none", color=_REPORT, mew=1.4,
                    ls="none", label=label)
        elif kind == "hband":
            ax.axhspan(r["lo"], r["hi"], color=_REPORT, alpha=0.12, hatch="//", label=label)
        elif kind == "vband":
            ax.axvspan(r["lo"], r["hi"], color=_REPORT, alpha=0.12, hatch="\\\\", label=label)
        elif kind == "hline":
            ax.axhline(r["y"], color=_REPORT, ls=(0, (6, 2)), lw=1.1, label=label)
        elif kind == "vline":
            ax.axvline(r["x"], color=_REPORT, ls=(0, (6, 2)), lw=1.1, label=label)


def _edges(x: Sequence[float], y: Sequence[float]) -> list[tuple[float, float]]:
    """The last solved point before (or first after) a run of unsolved ones: feasibility edges."""
    fin = [math.isfinite(v) for v in y]
    out = []
    for i in range(len(y) - 1):
        if fin[i] and not fin[i + 1]:
            out.append((x[i], y[i]))
        elif not fin[i] and fin[i + 1]:
            out.append((x[i + 1], y[i + 1]))
    return out


def _curves(ax: Any, series: Sequence[Series], optima: bool) -> None:
    styles = itertools.cycle(itertools.product(_LINES, _MARKERS)) if len(series) > 4 else \
        iter(zip(_LINES, _MARKERS, strict=False))
    edge_label, opt_label = "feasibility edge", "optimum (tool)"
    for label, x, y in series:
        ls, mk = next(styles)
        (line,) = ax.plot(x, y, ls=ls, marker=mk, ms=3, lw=1.2, label=label)
        for ex, ey in _edges(x, y):
            ax.plot([ex], [ey], marker="|", ms=14, mew=2, color=line.get_color(), ls="none", label=edge_label)
            edge_label = "_nolegend_"
        finite = [(yy, xx) for xx, yy in zip(x, y, strict=True) if math.isfinite(yy)]
        if optima and finite:
            yy, xx = max(finite)
            ax.plot([xx], [yy], marker="o", ms=8, mfc="none", color=line.get_color(), mew=1.5, ls="none",
                    label=opt_label)
            opt_label = "_nolegend_"


def figure(series: Sequence[Series], xlabel: str, ylabel: str, title: str, path: Path, *,
           refs: Sequence[Ref] = (), optima: bool = True, logy: bool = False) -> Path:
    """One axes of labelled curves ``(label, x, y)`` (display units) with the report's values ``refs``."""
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(7, 4.4))
        _draw_refs(ax, refs)
        _curves(ax, series, optima)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if logy:
            ax.set_yscale("log")
        ax.set_title(title)
        ax.legend(fontsize=6, ncol=2 if len(series) + len(refs) > 8 else 1)
        fig.tight_layout()
        save_figure_atomic(fig, path)
        plt.close(fig)
    return path


def panels(panels_: Sequence[tuple[str, Sequence[Series], Sequence[Ref]]], xlabel: str, title: str, path: Path,
           *, optima_in_first: bool = True) -> Path:
    """Stacked panels sharing one x axis, each ``(ylabel, series, refs)``; the optimum marked in the first."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(len(panels_), 1, figsize=(6.2, 2.0 * len(panels_)), sharex=True)
        for i, (ax, (ylabel, series, refs)) in enumerate(zip(axes, panels_, strict=True)):
            _draw_refs(ax, refs)
            _curves(ax, series, optima_in_first and i == 0)
            ax.set_ylabel(ylabel)
            ax.legend(fontsize=6)
        axes[-1].set_xlabel(xlabel)
        fig.suptitle(title)
        fig.tight_layout()
        save_figure_atomic(fig, path)
        plt.close(fig)
    return path
