"""Figure of the hot-and-high study (:mod:`hybridopt.hot_and_high`): range per architecture and condition, sized
at the condition and the sea-level design flown there (infeasible points marked, readable in grey)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hybridopt.output.plots.style import save_figure_atomic  # noqa: E402
from hybridopt.util import units  # noqa: E402

_HATCH = {"battery_electric": "", "ic_engine": "//", "series_hybrid": ".."}
_SHADE = {"battery_electric": "0.25", "ic_engine": "0.55", "series_hybrid": "0.8"}


def hot_and_high_figure(rows: Sequence[dict[str, Any]], path: Path) -> Path:
    """Two panels of grouped bars (range [mi] by condition, one bar per architecture); an infeasible point is an
    'x' on the axis with the named limit below it."""
    conds = list(dict.fromkeys(r["condition"] for r in rows))
    archs = list(dict.fromkeys(r["architecture"] for r in rows))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    width = 0.8 / len(archs)
    for ax, key, title in ((axes[0], "sized_range", "sized at the condition"),
                           (axes[1], "flown_range", "sea-level design flown there")):
        for i, arch in enumerate(archs):
            for j, cond in enumerate(conds):
                r = next(x for x in rows if x["architecture"] == arch and x["condition"] == cond)
                x = j + (i - (len(archs) - 1) / 2) * width
                v = r[key]
                if math.isfinite(v):
                    ax.bar(x, units.convert(v, "mi"), width, color=_SHADE[arch], hatch=_HATCH[arch],
                           edgecolor="black", label=arch.replace("_", "-") if j == 0 else None)
                else:
                    ax.plot(x, 0, "x", color="black", markersize=9)
        ax.set_xticks(range(len(conds)), conds)
        ax.set_title(title)
        ax.grid(axis="y", color="0.85")
    axes[0].set_ylabel("range [mi] (x: infeasible)")
    fig.suptitle("400 lb payload, maximum range: battery-electric vs IC engine vs series hybrid")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=len(archs), frameon=False)
    save_figure_atomic(fig, path)
    plt.close(fig)
    return path
