"""``hybridopt plot FOLDER``: redraw the figures of every kind of folder a command writes, from its files alone
(no solve): a solve (``result.yaml``, its payload-range CSV files), a comparison (``result.yaml`` with
``comparison:``, each architecture's subfolder, the overlaid payload-range figures), a sweep or Pareto front
(``study.yaml``), an architecture map (``map.yaml`` and ``map.csv``) and a sensitivity (``sensitivity.yaml``).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import yaml

from hybridopt.util import units
from hybridopt.util.quantities import kind_of_unit, parse_label

#: the files that mark a folder as one this module redraws
MARKERS = ("result.yaml", "study.yaml", "sensitivity.yaml", "map.yaml")


def _number(text: str, unit: str) -> float:
    try:
        v = float(text)
    except ValueError:
        return math.nan
    return units.to_si(v, unit) if unit and unit not in ("-", "%") else v


def payload_rows(path: Path) -> tuple[list[dict[str, Any]], str, str]:
    """(rows in SI, objective name, system) of a ``payload_<objective>_<case>.csv`` file."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        head = next(reader)
        table = list(reader)
    punit, (oname, ounit) = parse_label(head[0])[1], parse_label(head[1])
    system = "si" if punit == "kg" else "us"
    col = {h: i for i, h in enumerate(head)}
    rows = [{"payload": _number(r[0], punit), "objective": _number(r[1], ounit), "status": r[col["status"]],
             "limit": r[col["limit"]]} for r in table]
    return rows, oname, system


def _payload_range(folders: dict[str, Path], out: Path, formats: tuple[str, ...]) -> list[Path]:
    """The payload-range figures of the CSV files in ``folders`` (label -> folder), one per case file name,
    every folder having it on one figure."""
    from hybridopt.output.plots.compare import payload_range_plot

    names = sorted({p.name for f in folders.values() for p in f.glob("payload_*.csv")})
    written = []
    for name in names:
        curves, system = [], "us"
        for label, f in folders.items():
            if (f / name).exists():
                rows, obj, system = payload_rows(f / name)
                curves.append((label, rows, obj))
        for fmt in formats:
            written.append(payload_range_plot(curves, out / name.replace(".csv", f".{fmt}"),
                                              f"Payload-{curves[0][2]} of the frozen designs", system))
    return written


def solve_plots(folder: Path, formats: tuple[str, ...]) -> list[Path]:
    """A solve's figures: the standard ones from ``result.yaml`` and the payload-range ones from its CSV."""
    from hybridopt.output.plots import standard as plots

    data = yaml.safe_load((folder / "result.yaml").read_text())
    label = (data.get("problem") or {}).get("architecture", "design")
    return plots.result_plots(folder, formats) + _payload_range({label: folder}, folder, formats)


def comparison_plots(folder: Path, formats: tuple[str, ...]) -> list[Path]:
    """A comparison's figures: each architecture's own, and every architecture's payload-range on one figure."""
    data = yaml.safe_load((folder / "result.yaml").read_text())
    archs = {e["architecture"]: folder / e["architecture"] for e in data["comparison"]
             if (folder / e["architecture"] / "result.yaml").exists()}
    written = [p for sub in archs.values() for p in solve_plots(sub, formats)]
    return written + _payload_range(archs, folder, formats)


def map_result(folder: Path) -> tuple[Any, str]:
    """(an architecture map read back from ``map.yaml`` and ``map.csv``, SI values, as the map figure reads it;
    the display system it was written in)."""
    from hybridopt.inputs.map_axes import Axis

    meta = yaml.safe_load((folder / "map.yaml").read_text())
    with open(folder / "map.csv", newline="") as f:
        reader = csv.reader(f)
        head = next(reader)
        table = list(reader)
    archs = [h[: -len(" status")] for h in head if h.endswith(" status")]
    col = {h: i for i, h in enumerate(head)}
    xu, yu = meta["x"]["unit"], (meta["y"] or {}).get("unit", "")
    ounit = parse_label(head[col["winner"] + 2])[1]  # the first architecture's objective column
    rows = []
    for r in table:
        row = {"x": _number(r[0], xu), "y": _number(r[1], yu) if meta["y"] else 0.0, "winner": r[col["winner"]],
               "margin": _number(r[col["margin [%]"]], "")}
        for a in archs:
            i = col[f"{a} status"]
            row |= {f"{a}.objective": _number(r[i - 1], ounit), f"{a}.status": r[i], f"{a}.branch": r[i + 1],
                    f"{a}.violated": r[i + 2]}
        rows.append(row)

    def axis(name: str, unit: str, values: list[float]) -> Any:
        return Axis(name, tuple((a, name) for a in archs), kind_of_unit(unit), tuple(dict.fromkeys(values)))

    x = axis(meta["x"]["name"], xu, [r["x"] for r in rows])
    y = axis(meta["y"]["name"], yu, [r["y"] for r in rows]) if meta["y"] else Axis(
        "", tuple((a, "map.one_axis") for a in archs), "dimensionless", (0.0,))
    cmp = SimpleNamespace(architectures=archs, sense=meta["sense"], objective=meta["objective"], name=meta["name"])
    return SimpleNamespace(comparison=cmp, x=x, y=y, rows=rows), meta.get("units", "us")


def map_plots(folder: Path, formats: tuple[str, ...]) -> list[Path]:
    """A map's figure from its files."""
    from hybridopt.output.plots.compare import map_plot

    result, system = map_result(folder)
    return [map_plot(result, folder / f"map.{fmt}", system) for fmt in formats]


def redraw(folder: Path, formats: tuple[str, ...] = ("png",)) -> list[Path]:
    """Redraw the figures of one folder written by hybridopt (any kind: see the module docstring)."""
    from hybridopt.output import report
    from hybridopt.output.plots import standard as plots

    if (folder / "map.yaml").exists():
        return map_plots(folder, formats)
    if (folder / "study.yaml").exists():
        meta, rows = report.read_study(folder)
        return plots.study_plots(meta, rows, folder, formats)
    if (folder / "result.yaml").exists():
        head = yaml.safe_load((folder / "result.yaml").read_text()) or {}
        return comparison_plots(folder, formats) if "comparison" in head else solve_plots(folder, formats)
    meta, rows = report.read_sensitivity(folder)
    return plots.sensitivity_bars(rows, folder / "sensitivity", f"{meta['name']}: {meta['branch']}", formats)
