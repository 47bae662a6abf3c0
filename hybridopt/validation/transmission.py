"""Transmission rows (MODEL_NOTES R1-R3): Table 4 and Figs 31-33 from the minimum-mass stage split."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hybridopt.components import transmission
from hybridopt.output.plots import validation as vplots
from hybridopt.util import units
from hybridopt.validation.common import Row, claim, near, row


def transmission_rows(figdir: Path) -> list[Row]:
    """R1-R3: the minimum-mass transmission split (Table 4, Figs 31-33), with Figs 31-33 redrawn into
    ``figdir``."""
    P, W = 100 * units.HP, 5000 * units.RPM
    t4 = transmission.minimum_mass_split(0.2, P, W, layout="H")
    ratios = ", ".join(f"{x:.3f}" for x in t4.stage_ratios)
    masses = ", ".join(f"{x:.2f}" for x in t4.stage_masses)
    off = t4.total_mass / 48.3 - 1
    report_ratios, report_masses = (0.966, 0.524, 0.395), (4.97, 5.26, 8.21)
    checks = [near(f"n_{s}", x, r, 0.005, fmt=".3f") for s, x, r in zip(("I", "II", "III"), t4.stage_ratios,
                                                                          report_ratios, strict=True)]
    checks += [near(f"m_{s}", 100 * (x / r - 1), 0.0, 1.0, "%", fmt=".2f")
               for s, x, r in zip(("I", "II", "III"), t4.stage_masses, report_masses, strict=True)]
    checks.append(near("total mass", 100 * off, 0.0, 1.0, "%", fmt=".2f"))
    rows = [row("R1", "Table 4", "H, n = 0.2, 100 hp, 5000 RPM: ratios 0.966/0.524/0.395; stage masses "
                "4.97/5.26/8.21 kg; total 48.3 kg",
                f"ratios {ratios}; stage masses {masses} kg; total {t4.total_mass:.2f} kg ({100 * off:+.2f} %; "
                "1 hp = 750 W would explain most of it)", checks)]
    ns = np.linspace(0.2, 1.0, 33)
    h = [transmission.minimum_mass_split(n, P, W, layout="H") for n in ns]
    x = [transmission.minimum_mass_split(n, P, W, layout="X") for n in ns]
    saving = [1 - a.total_mass / b.total_mass for a, b in zip(h, x, strict=True)]
    rows.append(row("R2", "Fig 31", "H about 30 % lighter than X over 0.2 <= n <= 1",
                    f"H lighter by {100 * min(saving):.1f}-{100 * max(saving):.1f} %",
                    [near("least saving", 100 * min(saving), 30.0, 5.0, "%", fmt=".1f"),
                     near("largest saving", 100 * max(saving), 30.0, 5.0, "%", fmt=".1f"),
                     claim("H lighter at every n", min(saving) > 0)]))

    def crossing(layout: str) -> float:
        lo, hi = 0.1, 0.6
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            if transmission.minimum_mass_split(mid, P, W, layout=layout).stage_ratios[0] > 1:
                hi = mid
            else:
                lo = mid
        return 0.5 * (lo + hi)

    ch, cx = crossing("H"), crossing("X")
    rows.append(row("R3", "Figs 32/33", "n_I > 1 once n > 0.2 (H) / n > 0.3 (X); all stages < 1 below",
                    f"n_I crosses 1 at n = {ch:.3f} (H), {cx:.3f} (X)",
                    [near("H crossing", ch, 0.2, 0.02, fmt=".3f"), near("X crossing", cx, 0.3, 0.02, fmt=".3f")]))
    xw = [units.convert(s.total_mass * 9.81, "lbf") for s in x]
    vplots.figure([("H-type", list(ns), [units.convert(s.total_mass * 9.81, "lbf") for s in h]),
                   ("X-type", list(ns), xw), ("0.7 x X-type (the report's 'H about 30 % lighter')", list(ns),
                                              [0.7 * w for w in xw])],
                  "overall ratio n", "minimum transmission weight [lb]",
                  "Fig 31: minimum transmission weight (100 hp, 5000 RPM)", figdir / "fig31_transmission.png",
                  refs=[{"kind": "point", "x": 0.2, "y": units.convert(48.3 * 9.81, "lbf"),
                         "label": "Table 4 total 48.3 kg (H, n = 0.2)"}], optima=False)
    for layout, sols, fig, n_cross in (("H", h, "fig32", 0.2), ("X", x, "fig33", 0.3)):
        refs = [{"kind": "vline", "x": n_cross, "label": f"n_I > 1 once n > {n_cross}"},
                {"kind": "hline", "y": 1.0, "label": "stage ratio 1"}]
        if layout == "H":
            refs += [{"kind": "point", "x": 0.2, "y": r, "label": f"Table 4 n_{s} = {r}"}
                     for s, r in zip(("I", "II", "III"), report_ratios, strict=True)]
        vplots.figure([(f"stage {s}", list(ns), [sol.stage_ratios[i] for sol in sols])
                       for i, s in enumerate(("I", "II", "III"))], "overall ratio n", "stage ratio",
                      f"{fig.capitalize()}a: minimum-weight {layout}-type stage ratios",
                      figdir / f"{fig}a_{layout}_ratios.png", refs=refs, optima=False)
    return rows
