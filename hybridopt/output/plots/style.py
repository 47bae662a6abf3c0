"""The look every figure shares: line styles, markers and colours that cycle together (readable in grey)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from cycler import cycler

from hybridopt.output.plots.figure_text import declutter
from hybridopt.util import files

#: line styles, markers and colours that cycle together, so that curves stay apart when printed in grey
_CYCLE = cycler(color=["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf", "#7f7f7f"],
                linestyle=["-", "--", ":", "-.", (0, (5, 1, 1, 1)), (0, (3, 1, 1, 1, 1, 1)), (0, (1, 1)),
                           (0, (8, 2))],
                marker=["o", "s", "^", "D", "v", "P", "X", "h"])  # no star: it marks an optimum
STYLE = {"figure.dpi": 110, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9, "axes.titlesize": 10,
         "axes.prop_cycle": _CYCLE, "lines.markersize": 3.5}


def save_figure_atomic(fig: Any, path: str | Path, **kw: Any) -> Path:
    """Save a figure atomically (:func:`hybridopt.util.files.save_figure_atomic`) with its annotations moved off
    every other text first (:func:`hybridopt.output.plots.figure_text.declutter`): what every plot calls."""
    declutter(fig)
    return files.save_figure_atomic(fig, path, **kw)
