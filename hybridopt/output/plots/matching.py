"""Figures of the engine / stage-I gearbox / generator matching (ARL-CR-0850 Figs 48-50).

The numbers come from :mod:`hybridopt.architectures.matching` (the matched subsystem, its generator curves and
its minimum-fuel running line); this module only draws them, so that the architecture code imports no
plotting library.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from hybridopt.architectures import blocks, matching  # noqa: E402
from hybridopt.components import engine  # noqa: E402
from hybridopt.components.parameters import DeSmidt2020, Parameters  # noqa: E402
from hybridopt.output.plots.style import (
    STYLE,  # noqa: E402
    save_figure_atomic,  # noqa: E402
)
from hybridopt.util import units  # noqa: E402
from hybridopt.util.quantities import axis_label, display_unit, fmt, to_display  # noqa: E402


def plot_matching(match_: matching.Match, line: list[matching.RunningPoint], path: str | Path,
                  P: Parameters = DeSmidt2020, title: str = "", system: str = "us",
                  report_mass: float | None = None) -> Path:
    """Engine torque-speed map with throttle curves, efficiency contours, generator curves (constant P_g,out,
    Eq 115) and the optimum running line (Figs 48-50), written to ``path`` (PNG); torque, speed and power in the
    display units of ``system`` (the quantity registry's); ``report_mass`` [kg], the report's m_egg for this
    figure, is written next to the tool's."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    v = match_.engine_displacement
    kw = blocks.engine_kwargs(P)
    om_red = float(engine.redline_speed(v, v_max=P.piston_speed_redline, stroke_bore=P.stroke_bore,
                                        n_cylinders=P.n_cylinders))
    om = np.linspace(0.05 * om_red, om_red, 300)
    rpm = om / units.RPM
    tq_wot = engine.torque(om, 1.0, v, **kw)
    tq_f = to_display(1.0, "torque", system)[0]  # display torque per N m
    rpm_f = to_display(units.RPM, "angular_speed", system)[0]  # display speed per rpm
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(7, 4.6))
        for beta in (0.2, 0.4, 0.6, 0.8, 0.95, 1.0):
            tq = engine.torque(om, beta, v, **kw)
            ax.plot(rpm * rpm_f, np.where(tq > 0, tq, np.nan) * tq_f, color="tab:blue", lw=1.4 if beta == 1 else 0.8,
                    marker="none", ls="-")
            j = int(np.nanargmax(np.where(tq > 0, tq, np.nan)))
            ax.annotate(f"beta={beta:g}", (rpm[j] * rpm_f, tq[j] * tq_f), fontsize=6, color="tab:blue")
        tq_grid = np.linspace(0, 1.05 * float(np.nanmax(tq_wot)), 200)
        O, T = np.meshgrid(om, tq_grid)
        eta = engine.efficiency(O, T, v, v_tq=P.piston_speed_torque, power_density=P.engine_power_density,
                                stroke_bore=P.stroke_bore, n_cylinders=P.n_cylinders)
        eta = np.where(T <= engine.torque(O, 1.0, v, **kw), eta, np.nan)
        cs = ax.contour(O / units.RPM * rpm_f, T * tq_f, eta, levels=np.arange(0.10, 0.40, 0.02),
                        colors="tab:green", linewidths=0.6, linestyles="dashed")
        ax.clabel(cs, fontsize=6, fmt="%.2f")
        for p_hp in (50, 60, 70, 80, 90, 100):
            op = matching.operating_points(match_, p_hp * units.HP, om, P, cap_generator_torque=False)
            ax.plot(rpm * rpm_f, op["engine_torque"] * tq_f, color="tab:red", lw=0.8, ls="-.", marker="none")
            j = int(np.nanargmin(np.where(np.isfinite(op["engine_torque"]), op["engine_torque"], np.nan)))
            p_text = f"{fmt(to_display(p_hp * units.HP, 'power', system)[0], 3)} {display_unit('power', system)}"
            ax.annotate(p_text, (rpm[j] * rpm_f, op["engine_torque"][j] * tq_f), fontsize=6, color="tab:red")
        pts = [p for p in line if p.feasible]
        ax.plot([p.engine_speed / units.RPM * rpm_f for p in pts], [p.engine_torque * tq_f for p in pts], "ko",
                ms=4, label="min-fuel running line")
        ax.set_ylim(0, 1.1 * float(np.nanmax(tq_wot)) * tq_f)
        ax.set_xlim(0, rpm[-1] * rpm_f)
        ax.set_xlabel(axis_label("engine_speed", "angular_speed", system))
        ax.set_ylabel(axis_label("engine_torque", "torque", system))
        p_out, p_unit = to_display(match_.power_out, "power", system)
        m_egg, m_unit = to_display(match_.egg_mass, "mass", system)
        ax.set_title(title or (f"n_gb,I = {match_.ratio:g}, P_g,out = {fmt(p_out, 3)} {p_unit}, "
                               f"beta = {match_.throttle:g}, eta_I = {match_.efficiency:g}: "
                               f"m_egg = {fmt(m_egg, 3)} {m_unit}"))
        if report_mass is not None:
            ax.text(0.02, 0.97, f"m_egg: tool {match_.egg_mass:.1f} kg, report {report_mass:.1f} kg "
                    f"({100 * (match_.egg_mass / report_mass - 1):+.1f} %)", transform=ax.transAxes, va="top",
                    fontsize=8, bbox={"boxstyle": "round", "fc": "white", "ec": "0.3"})
        ax.legend(fontsize=7, loc="upper right")
        fig.tight_layout()
        save_figure_atomic(fig, path)
        plt.close(fig)
    return path


def figure_48_50(folder: str | Path = "results/figures", P: Parameters = DeSmidt2020, *, throttle: float = 1.0,
                 efficiency: float = 1.0, system: str = "si") -> list[Path]:
    """Figs 48, 49, 50 (n_gb,I = 1.0, 0.75, 1.5 at P_g,out = 100 hp; V4 reading by default) into ``folder``,
    in SI display units by default (the report's figures give the torque in N m), each with the report's m_egg
    (56.6 / 72.6 / 57.4 kg, Sec 4.1.13)."""
    out = []
    for fig, n, m_report in ((48, 1.0, 56.6), (49, 0.75, 72.6), (50, 1.5, 57.4)):
        m = matching.match(100 * units.HP, n, throttle, efficiency, P)
        path = Path(folder) / f"fig{fig}_matching_n{n:g}.png"
        out.append(plot_matching(m, matching.running_line(m, P=P), path, P, system=system, report_mass=m_report))
    return out
