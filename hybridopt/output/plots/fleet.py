"""The calibration figure of ``hybridopt validate`` (issue 25): predicted against published, with the +-20 %
band, for the report's model, the calibrated model and its leave-one-out predictions."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hybridopt.output.plots.style import save_figure_atomic  # noqa: E402


def predicted_vs_published(rows: Sequence[Mapping[str, Any]], path: Path, unit: str = "kg") -> Path:
    """Scatter of predicted vs published [``unit``] per vehicle: ``rows`` of {label, published, before, after,
    leave_one_out}; the diagonal and the +-20 % band."""
    pub = [r["published"] for r in rows]
    vals = [v for r in rows for v in (r["published"], r["before"], r["after"], r["leave_one_out"])
            if v is not None and math.isfinite(v)]
    lo, hi = 0.8 * min(vals), 1.25 * max(vals)
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    try:
        xs = [lo, hi]
        ax.fill_between(xs, [0.8 * x for x in xs], [1.2 * x for x in xs], color="0.88", label="+-20 %")
        ax.plot(xs, xs, color="0.3", lw=1.0)
        for key, marker, label, color in (("before", "o", "report's model", "0.35"), ("after", "s", "calibrated", "C0"),
                                          ("leave_one_out", "^", "leave-one-out", "C1")):
            pts = [(p, r[key]) for p, r in zip(pub, rows, strict=True) if r[key] is not None and math.isfinite(r[key])]
            ax.scatter([p for p, _ in pts], [v for _, v in pts], marker=marker, label=label, zorder=3,
                       facecolors="none" if key == "before" else color, edgecolors=color)
        for r in rows:
            ax.annotate(r["label"], (r["published"], r["after"]), fontsize=7, xytext=(4, -8),
                        textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(lo, hi)
        ax.set_ylim(lo, hi)
        ax.set_xlabel(f"published [{unit}]")
        ax.set_ylabel(f"predicted [{unit}]")
        ax.set_title("Real vehicles: gross (or empty) mass, predicted vs published")
        ax.legend(loc="upper left", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        save_figure_atomic(fig, path)
    finally:
        plt.close(fig)
    return path
