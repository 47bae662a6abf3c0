"""Figure of the safety study (:mod:`hybridopt.safety_study`): per mission, each configuration's objective without
and with the rotor-out and engine-out requirements (infeasible marked 'x', not applicable left out)."""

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

_SHADE = {"none": "0.9", "rotor out (every failure)": "0.6", "rotor out (1-4, PPNNPN)": "0.75",
          "engine out": "0.4", "rotor and engine out": "0.15"}


def safety_figure(rows: Sequence[dict[str, Any]], missions: Sequence[str], path: Path) -> Path:
    """One panel per mission: grouped bars per configuration (architecture and rotors), one bar per requirement:
    the range [mi] of a maximum-range mission, else the gross mass [lb]."""
    fig, axes = plt.subplots(len(missions), 1, figsize=(15, 4.2 * len(missions)))
    reqs = list(_SHADE)
    for ax, mission in zip(axes, missions, strict=True):
        mine = [r for r in rows if r["mission"] == mission]
        configs = list(dict.fromkeys((r["architecture"], r["configuration"]) for r in mine))
        key, unit = ("range", "mi") if any(math.isfinite(r["range"]) for r in mine) else ("gross_mass", "lb")
        width = 0.8 / len(reqs)
        for j, (arch, label) in enumerate(configs):
            for i, req in enumerate(reqs):
                r = next((x for x in mine if (x["architecture"], x["configuration"], x["requirement"])
                          == (arch, label, req)), None)
                if r is None:
                    continue
                x = j + (i - (len(reqs) - 1) / 2) * width
                if r["feasible"]:
                    ax.bar(x, units.convert(r[key], unit), width, color=_SHADE[req], edgecolor="black",
                           label=req if req not in ax.get_legend_handles_labels()[1] else None)
                else:
                    ax.plot(x, 0, "x", color="black", markersize=8)
        ax.set_xticks(range(len(configs)), [f"{a.replace('_', '-')}\n{lab}" for a, lab in configs])
        ax.set_ylabel(f"{key.replace('_', ' ')} [{unit}] (x: infeasible)")
        ax.set_title(mission)
        ax.grid(axis="y", color="0.85")
        ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
    fig.tight_layout()
    save_figure_atomic(fig, path)
    plt.close(fig)
    return path
