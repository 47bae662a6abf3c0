"""Standard figures of a solved problem (matplotlib, headless): mass breakdown and performance vs speed."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hybridopt import units  # noqa: E402

STYLE = {"figure.dpi": 110, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9, "axes.titlesize": 10}


def mass_breakdown(sol: Any, path: Path, mass_items: list[tuple[str, str, bool]], n_rotors: int) -> Path:
    """Horizontal bar chart of the component weights [lb] of a solution (the report's Figs 13/16/57/58)."""
    items = [(label, (n_rotors if per_rotor else 1) * sol[name]) for label, name, per_rotor in mass_items
             if name in sol.values]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(6, 3.2))
        names = [k for k, _ in items]
        vals = [units.convert(v, "lb") for _, v in items]
        ax.barh(names, vals, color="tab:blue")
        for i, v in enumerate(vals):
            ax.text(v, i, f" {v:.0f}", va="center")
        ax.set_xlabel("weight [lb]")
        ax.set_title(f"Component weights, gross {units.convert(sol['gross_mass'], 'lb'):.0f} lb ({sol.branch})")
        ax.invert_yaxis()
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
    return path


def performance_vs_speed(sweep: dict[str, list[float]], path: Path, title: str = "") -> Path:
    """Range, battery power, tip speed and motor current vs forward speed (the report's Figs 19-22)."""
    v = [units.convert(s, "kt") for s in sweep["speed"]]
    panels = [("range", "mi", "range [mi]"), ("cruise.battery_power", "kW", "battery power [kW]"),
              ("cruise.tip_speed", "ft/s", "tip speed [ft/s]"), ("cruise.motor_current", "A", "motor current [A]")]
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(2, 2, figsize=(8, 5.5), sharex=True)
        for ax, (key, unit, label) in zip(axes.flat, panels, strict=True):
            y = [units.convert(x, unit) if math.isfinite(x) else math.nan for x in sweep[key]]
            ax.plot(v, y, "o-", ms=3)
            ax.set_ylabel(label)
        for ax in axes[1]:
            ax.set_xlabel("forward speed [kt]")
        fig.suptitle(title or "Forward-flight performance of the optimised design")
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
    return path


def standard_plots(result: Any, folder: Path) -> list[Path]:
    """The standard plots of a problem result, as PNG files in ``folder``."""
    p = result.problem
    n_r = next(b.n_rotors for b in p.branches() if b.name == result.best.branch)
    out = [mass_breakdown(result.best, folder / "mass_breakdown.png", p.arch.MASS_ITEMS, n_r)]
    if result.speed_sweep and result.speed_sweep.get("speed"):
        out.append(performance_vs_speed(result.speed_sweep, folder / "performance_vs_speed.png",
                                        f"{result.problem.name}: {result.best.branch}"))
    return out


def sweep_plot(result: Any, path: Path) -> Path:
    """Objective over the last swept name, one curve per branch and combination of the other names."""
    from hybridopt.nlp import to_display
    from hybridopt.report import _objective_kind

    p = result.problem
    x_name = result.names[-1]
    others = result.names[:-1]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(6.5, 4))
        groups: dict[tuple[Any, ...], list[dict[str, Any]]] = {}
        for r in result.rows:
            groups.setdefault((r["branch"], *(r[k] for k in others)), []).append(r)
        for key, rows in groups.items():
            xs = [to_display(r[x_name], _objective_kind(x_name, p.arch), "us")[0] for r in rows]
            ys = [to_display(r["objective"], _objective_kind(p.objective, p.arch), "us")[0]
                  if r["status"] in ("optimal", "acceptable") else math.nan for r in rows]
            label = key[0] + "".join(
                f", {k} = {to_display(v, _objective_kind(k, p.arch), 'us')[0]:.3g} "
                f"{to_display(v, _objective_kind(k, p.arch), 'us')[1]}" for k, v in zip(others, key[1:], strict=True))
            ax.plot(xs, ys, "o-", ms=3, label=label)
        xu = to_display(1.0, _objective_kind(x_name, p.arch), "us")[1]
        yu = to_display(1.0, _objective_kind(p.objective, p.arch), "us")[1]
        ax.set_xlabel(f"{x_name} [{xu}]" if xu else x_name)
        ax.set_ylabel(f"{p.objective} [{yu}]" if yu else p.objective)
        ax.set_title(p.name)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
    return path


def line_figure(series: list[tuple[str, list[float], list[float]]], xlabel: str, ylabel: str, title: str,
                path: Path, *, logy: bool = False) -> Path:
    """One axes with labelled curves ``(label, x, y)``, the report's figure type for trade curves."""
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for label, x, y in series:
            ax.plot(x, y, "o-", ms=2.5, label=label)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if logy:
            ax.set_yscale("log")
        ax.set_title(title)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
    return path


def panel_figure(x: list[float], panels: list[tuple[str, list[float]]], xlabel: str, title: str, path: Path
                 ) -> Path:
    """Stacked panels sharing one x axis (the report's forward-flight performance figures)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(len(panels), 1, figsize=(5.5, 1.8 * len(panels)), sharex=True)
        for ax, (label, y) in zip(axes, panels, strict=True):
            ax.plot(x, y, "o-", ms=2.5)
            ax.set_ylabel(label)
        axes[-1].set_xlabel(xlabel)
        fig.suptitle(title)
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
    return path
