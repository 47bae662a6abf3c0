"""The mission-profile figure: mass, power and the energy used over the mission's time, segment by segment.

Its numbers come from :func:`hybridopt.missions.profile.mission_profile` (the mission's own outputs); this
module only draws them. No altitude: the model flies every segment at one atmosphere.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hybridopt.output.plots.style import (
    STYLE,  # noqa: E402
    save_figure_atomic,  # noqa: E402
)
from hybridopt.util.quantities import display_unit, fmt, to_display, words  # noqa: E402


def _d(v: float, kind: str, system: str) -> float:
    return to_display(v, kind, system)[0] if v is not None and math.isfinite(v) else math.nan


def _steps(rows: list[dict[str, Any]], key: str, kind: str, system: str) -> tuple[list[float], list[float]]:
    """A per-segment quantity as steps over time: constant within each flown segment."""
    xs, ys = [], []
    for r in rows:
        if r["t1"] > r["t0"]:
            xs += [_d(r["t0"], "time", system), _d(r["t1"], "time", system), math.nan]
            v = _d(r[key], kind, system)
            ys += [v, v, math.nan]
    return xs, ys


def _ramps(rows: list[dict[str, Any]], k0: str, k1: str, kind: str, system: str, scale: float = 1.0
           ) -> tuple[list[float], list[float]]:
    """A quantity at each segment's ends, joined: linear within a segment, a step where the time stands still
    (a payload change)."""
    xs, ys = [], []
    for r in rows:
        xs += [_d(r["t0"], "time", system), _d(r["t1"], "time", system)]
        ys += [scale * _d(r[k0], kind, system), scale * _d(r[k1], kind, system)]
    return xs, ys


def _segment_label(ax: Any, r: dict[str, Any], t0: float, t1: float, system: str) -> None:
    """A flown segment named above the axes over its span (with its distance); an instant one (a payload
    change, a reserve kept) written upright at its time, inside the axes."""
    if t1 > t0:
        dist = r["d1"] - r["d0"]
        text = r["label"] + (f"\n{fmt(_d(dist, 'distance', system), 3)} {display_unit('distance', system)}"
                             if dist > 0 else "")
        ax.annotate(text, ((t0 + t1) / 2, 1.0), xycoords=("data", "axes fraction"), ha="center", va="bottom",
                    fontsize=6)
        return
    dm = r["m1"] - r["m0"]
    text = r["label"].replace("_", " ") + (f" {fmt(_d(dm, 'mass', system), 3)} {display_unit('mass', system)}"
                                           if dm else "")
    ax.annotate(text, (t0, 0.5), xycoords=("data", "axes fraction"), rotation=90, ha="right", va="center",
                fontsize=6)


def mission_profile_plot(rows: list[dict[str, Any]], path: str | Path, title: str = "", system: str = "us"
                         ) -> Path:
    """Mass, power draws and energy used (fuel burned and/or battery charge used) over time, one band per
    segment (named at the top, with its distance), written to ``path``.

    ``rows``: SI profile rows of :func:`hybridopt.missions.profile.mission_profile`.
    """
    path = Path(path)
    has_fuel = any(r["fuel1"] > 0 for r in rows)
    has_charge = any(r["charge1"] > 1e-9 for r in rows)
    powers = [k for k in ("battery_power", "engine_power") if any(math.isfinite(r[k]) for r in rows)]
    with plt.rc_context(STYLE):
        n = 2 + (1 if has_fuel or has_charge else 0)
        fig, axes = plt.subplots(n, 1, figsize=(7, 2.0 * n + 0.8), sharex=True)
        xs, ys = _ramps(rows, "m0", "m1", "mass", system)
        axes[0].plot(xs, ys, color="k", marker="o")
        axes[0].set_ylabel(f"mass [{display_unit('mass', system)}]")
        for key, style in zip(powers, ("-", "--"), strict=False):
            xs, ys = _steps(rows, key, "power", system)
            axes[1].plot(xs, ys, color="k", ls=style, marker="none", label=words(key))
        axes[1].set_ylabel(f"power [{display_unit('power', system)}]")
        if powers:
            axes[1].legend(fontsize=7)
        if has_fuel or has_charge:
            ax = axes[2]
            if has_fuel:
                xs, ys = _ramps(rows, "fuel0", "fuel1", "mass", system)
                ax.plot(xs, ys, color="k", marker="s", label=f"fuel burned [{display_unit('mass', system)}]")
                ax.set_ylabel(f"fuel burned [{display_unit('mass', system)}]")
            if has_charge:
                target = ax.twinx() if has_fuel else ax
                xs, ys = _ramps(rows, "charge0", "charge1", "dimensionless", system, 100.0)
                target.plot(xs, ys, color="0.4", ls="--", marker="^", label="battery charge used [%]")
                target.set_ylabel("battery charge used [%]")
        t_end = _d(rows[-1]["t1"], "time", system) if rows else 0.0
        for r in rows:
            t0, t1 = _d(r["t0"], "time", system), _d(r["t1"], "time", system)
            for ax in axes:
                ax.axvline(t0, color="0.6", lw=0.6, ls=":")
            _segment_label(axes[0], r, t0, t1, system)
        axes[1].set_ylim(bottom=0)
        axes[-1].set_xlabel(f"mission time [{display_unit('time', system)}]")
        axes[-1].set_xlim(0, max(t_end, 1e-9))
        fig.suptitle(textwrap.fill(title or "Mission profile", 90), y=0.995, fontsize=9)
        fig.tight_layout()
        save_figure_atomic(fig, path)
        plt.close(fig)
    return path
