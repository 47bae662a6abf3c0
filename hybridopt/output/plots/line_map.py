"""The figure of a one-axis architecture map (``hybridopt map --x NAME=...`` alone): each architecture's
objective against the axis, the winner's stretch of the axis shaded in its colour, infeasible points left out
(a gap in the line) and marked on the axis."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hybridopt.output.plots.style import STYLE  # noqa: E402
from hybridopt.util.quantities import kind_of, label, to_display  # noqa: E402

OK = ("optimal", "acceptable")


def _spans(xs: list[float], winners: list[str]) -> list[tuple[float, float, str]]:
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
    from hybridopt.output.plots.compare import _color, finish

    cmp, x = result.comparison, result.x
    okind = kind_of(cmp.objective)
    xs = [to_display(r["x"], x.kind, system)[0] for r in result.rows]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(7, 4.2))
        colors = {a: _color(a, k) for k, a in enumerate(cmp.architectures)} | {"none": "0.85"}
        for lo, hi, w in _spans(xs, [r["winner"] for r in result.rows]):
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
