"""``hybridopt validate``: compare the model with every number and claim of ARL-CR-0850 in scope, redraw the
report's figures, and write ``results/validation.md``.

Covers the components and transmission (MODEL_NOTES R1-R3), the battery-electric vehicle (R5, R6 and the
Section 2 findings of Figs 11-22), the IC engine (R14, R15, Figs 34-41), the series hybrid (R4, R7-R13, R15,
Figs 48-68) and Section 5 (R16, Figs 70-75), then published real vehicles (``vehicles``). Studies are the
shipped problem files, solved under the default model and under the variant set MODEL_NOTES finds closest to
the report (:data:`CLOSEST`, in full: both copper coefficients at 0.658).

One module per part of the report (``transmission``, ``battery_electric``, ``ic_engine``, ``series_hybrid``
and ``hybrid_studies``, ``section5``), each row function returning one table row whose verdicts are computed
from its checks (:class:`common.Check`: the number, the report's value or band and our stated tolerance);
``common`` holds the checks, the memoised studies and their curves, ``table`` the markdown and the JSON.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from hybridopt.output.provenance import file_sha256, provenance
from hybridopt.util.files import write_text_atomic
from hybridopt.validation import common
from hybridopt.validation.battery_electric import battery_electric_rows
from hybridopt.validation.common import CLOSEST, CLOSEST_LABEL, closest
from hybridopt.validation.fleet import fleet_lines
from hybridopt.validation.ic_engine import ic_engine_rows
from hybridopt.validation.section5 import ARCHS, section5_rows
from hybridopt.validation.series_hybrid import series_hybrid_rows
from hybridopt.validation.table import PENDING, json_rows, table_lines
from hybridopt.validation.transmission import transmission_rows
from hybridopt.validation.vehicles import LEFT_OUT, vehicle_rows

__all__ = ["ARCHS", "CLOSEST", "CLOSEST_LABEL", "PENDING", "battery_electric_rows", "closest", "ic_engine_rows",
           "section5_rows", "series_hybrid_rows", "transmission_rows", "validate"]


def validate(problems: str | Path | None = None, output: str | Path = "results") -> Path:
    """Run every in-scope check, redraw the figures into ``output/figures`` and write ``output/validation.md``,
    ``output/validation.json`` (every check's numbers) and ``output/provenance.yaml``; ``problems`` defaults to
    the shipped problem files."""
    from hybridopt.inputs import shipped
    from hybridopt.solvers.orchestrator import clear_cache

    problems = shipped.problems_dir() if problems is None else problems
    clear_cache()  # the table must not depend on solvers built (with other starting values) before
    common.clear()
    problems, output = Path(problems), Path(output)
    figdir = output / "figures"
    figdir.mkdir(parents=True, exist_ok=True)
    # the order matters beyond the table's: studies shared by several rows are solved by the first
    rows = (transmission_rows(figdir) + battery_electric_rows(problems, figdir) + ic_engine_rows(problems, figdir)
            + series_hybrid_rows(problems, figdir) + section5_rows(problems, figdir))
    vehicles = vehicle_rows(problems)
    fleet = fleet_lines(problems, output, figdir)  # before the table: it lists the figures
    lines = table_lines(rows, figdir, vehicles, LEFT_OUT)
    lines[-3:-3] = fleet
    write_text_atomic(output / "validation.json", json_rows(rows, vehicles))
    # the provenance beside the table (not in it): regenerating the same numbers leaves validation.md unchanged
    record = {**provenance(), "problem_files": {p.name: file_sha256(p) for p in sorted(problems.glob("*.yaml"))}}
    write_text_atomic(output / "provenance.yaml", yaml.safe_dump(record, sort_keys=False))
    return write_text_atomic(output / "validation.md", "\n".join(lines))
