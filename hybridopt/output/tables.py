"""Tables to hand on: ``summary.csv`` of a solve (one row per branch), ``comparison.csv`` of a comparison (one
row per architecture), units in the headers and the display system's units in the cells; and ``--xlsx``: every
CSV file a command wrote, as the sheets of one workbook (openpyxl, the optional extra ``xlsx``).

A failed branch's row has no objective value: its ``why`` cell says why in words (:mod:`hybridopt.output.answers`);
a solved one's ``binding limits`` cell names what limits it.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from hybridopt.util.files import _write_atomic, write_text_atomic
from hybridopt.util.quantities import kind_of, label, to_display

OK = ("optimal", "acceptable")


def _number(v: Any, kind: str, system: str) -> str:
    if v is None or not isinstance(v, float | int) or not math.isfinite(v):
        return ""
    x = to_display(float(v), kind, system)[0]
    return "0" if abs(x) < 1e-9 else f"{x:.6g}"  # IPOPT's round-off is 0, not 3.9e-12


def _names(result: Any) -> list[str]:
    """The quantities of a solve's table: objective, the architecture's summary rows and the mission's."""
    rows = result.problem.arch.SUMMARY
    names = ["gross_mass", "empty_mass", *rows["design"], *(n for n, each in rows["masses"] if not each),
             *(f"{n}_total" for n, each in rows["masses"] if each), *rows["performance"]]
    if result.problem.mission is not None:
        names += ["takeoff_mass", "mission_time", "fuel_used", "mission.battery_charge_used"]
    return list(dict.fromkeys(names))


def _value(sol: Any, name: str, n_rotors: int) -> float | None:
    """A summary quantity of a solution; ``<mass>_total``: a per-rotor mass times the rotor count (the
    summary's totals on the vehicle)."""
    if name.endswith("_total"):
        v = sol.values.get(name.removesuffix("_total"))
        return None if v is None else n_rotors * v
    return sol.values.get(name)


def summary_table(result: Any, system: str = "us") -> tuple[list[str], list[list[str]]]:
    """(header, rows) of ``summary.csv``: one row per branch (best first marked), its status, objective and
    the summary's quantities (units in the header), the binding limits or why it has no design."""
    from hybridopt.output.answers import active_words, failure_words

    p = result.problem
    okind = result.solutions[0].objective_kind if result.solutions else kind_of(p.objective)
    names = [n for n in _names(result) if any(n.removesuffix("_total") in s.values for s in result.solutions)]
    head = ["branch", "best", "status", label(f"{p.objective} ({p.sense})", okind, system)]
    head += [label(n, kind_of(n.removesuffix("_total")), system) for n in names] + ["binding limits",
                                                                                      "why no design"]
    why = list(getattr(result, "infeasibility", {}).get("lines") or [])
    rows = []
    for s in result.solutions:
        ok = s.status in OK
        row = [s.branch, "yes" if s is result.best else "", s.status, _number(s.objective if ok else None, okind,
                                                                              system)]
        n_rotors = getattr(s.branch_value, "n_rotors", 1)
        row += [_number(_value(s, n, n_rotors) if ok else None, kind_of(n.removesuffix("_total")), system)
                for n in names]
        row += ["; ".join(active_words(s, p, system)) if ok else "",
                "" if ok else "; ".join(why[:2] or [failure_words(s, p, system)])]
        rows.append(row)
    return head, rows


def csv_text(head: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """The CSV text of a table."""
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(head)
    w.writerows(rows)
    return buf.getvalue()


def write_summary_csv(result: Any, folder: Path, system: str = "us") -> Path:
    """``summary.csv`` of a solve (:func:`summary_table`)."""
    return write_text_atomic(Path(folder) / "summary.csv", csv_text(*summary_table(result, system)))


class XlsxUnavailable(RuntimeError):
    """``--xlsx`` without openpyxl installed."""


def _cell(text: str) -> Any:
    """A CSV cell as a spreadsheet value: a number where it reads as one (a spreadsheet computes with it)."""
    try:
        v = float(text)
    except ValueError:
        return text
    return v if math.isfinite(v) else text


def write_workbook(csv_files: Sequence[Path], path: Path, provenance: dict[str, Any] | None = None) -> Path:
    """One workbook at ``path`` with a sheet per CSV file (its name, relative to the workbook's folder, as the
    sheet's title; numbers as numbers), and a first ``about`` sheet with the provenance; written atomically.
    Raises :class:`XlsxUnavailable` without openpyxl (``pip install "hybridopt-vtol[xlsx]"``)."""
    try:
        from openpyxl import Workbook
    except ImportError:
        raise XlsxUnavailable('--xlsx needs openpyxl: pip install "hybridopt-vtol[xlsx]"') from None
    wb = Workbook()
    about = wb.active
    about.title = "about"
    for k, v in (provenance or {}).items():
        about.append([str(k), str(v)])
    used: set[str] = {"about"}
    for f in csv_files:
        rel = f.relative_to(path.parent) if f.is_relative_to(path.parent) else Path(f.name)
        title = _title(str(rel.with_suffix("")).replace("/", " "), used)
        ws = wb.create_sheet(title)
        with open(f, newline="") as fh:
            for i, row in enumerate(csv.reader(fh)):
                ws.append(row if i == 0 else [_cell(c) for c in row])
    return _write_atomic(path, wb.save)


def _title(name: str, used: set[str]) -> str:
    """A unique sheet title of at most 31 characters (Excel's limit), without the characters it refuses."""
    base = "".join(ch for ch in name if ch not in "[]:*?/\\")[:31] or "table"
    title, i = base, 2
    while title in used:
        title = f"{base[:28]}~{i}"
        i += 1
    used.add(title)
    return title
