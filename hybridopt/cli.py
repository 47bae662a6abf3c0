"""Command line: ``hybridopt solve FILE``, ``schema``, ``validate``, ``transmission ...``.

Exit status: 0 solved, 1 infeasible or failed (the result file says why), 2 bad input (one message, no
traceback, nothing written).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from hybridopt import units

EPILOG = """examples:
  hybridopt solve problems/quickstart.yaml
  hybridopt solve problems/fig17_18_table3_wb500.yaml --units si --output out/table3
  hybridopt schema > problem.schema.json
  hybridopt validate                       # regenerates results/validation.md and results/figures/
  hybridopt transmission --ratio 0.2 --power "100 hp" --speed "5000 RPM" --layout H
"""


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="hybridopt", description="Joint sizing and optimisation of multirotor "
                                 "VTOL UAV propulsion (after ARL-CR-0850).", epilog=EPILOG,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("solve", help="solve a YAML problem file", epilog=EPILOG,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("file", help="problem file (YAML), see docs/problem-files.md")
    s.add_argument("--units", choices=("us", "si"), default="us", help="display units of the summary")
    s.add_argument("--output", help="output folder (overrides the file's 'output')")
    s.add_argument("--no-plots", action="store_true", help="write the result file only")
    s.add_argument("--verbose", action="store_true", help="show IPOPT's iteration log")
    sub.add_parser("schema", help="print the JSON Schema of problem files")
    v = sub.add_parser("validate", help="compare with the report's numbers, redraw its figures, write "
                       "results/validation.md")
    v.add_argument("--problems", default="problems", help="folder of the shipped problem files")
    v.add_argument("--output", default="results", help="folder for validation.md and figures/")
    t = sub.add_parser("transmission", help="minimum-mass stage split of an H or X transmission (Eqs 79-81)")
    t.add_argument("--ratio", type=float, required=True, help="overall ratio n = rotor/engine speed")
    t.add_argument("--power", default="100 hp", help="design input power, e.g. '100 hp'")
    t.add_argument("--speed", default="5000 RPM", help="design input speed, e.g. '5000 RPM'")
    t.add_argument("--layout", choices=("H", "X"), default="H")
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hybridopt`` console script."""
    args = _parser().parse_args(argv)
    if args.command == "schema":
        from hybridopt.problem import json_schema

        print(json.dumps(json_schema(), indent=2))
        return 0
    if args.command == "transmission":
        return _transmission(args)
    if args.command == "validate":
        from hybridopt.validation import validate

        print(f"wrote {validate(args.problems, args.output)}")
        return 0
    return _solve(args)


def _solve(args: argparse.Namespace) -> int:
    from hybridopt import report
    from hybridopt.api import solve
    from hybridopt.problem import ProblemError, load_problem

    try:
        problem = load_problem(args.file)
    except ProblemError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.verbose:
        problem.verbose = True
    out = args.output or problem.output
    if problem.sweep:
        from hybridopt.api import run_sweep

        sweep = run_sweep(problem)
        print(report.sweep_summary(sweep, args.units))
        written = report.write_sweep(sweep, out, plots=not args.no_plots)
        print("wrote: " + ", ".join(str(w) for w in written))
        return 0 if any(r["status"] in ("optimal", "acceptable") for r in sweep.rows) else 1
    result = solve(problem)
    print(report.summary(result, args.units))
    written = report.write_result(result, out, plots=not args.no_plots)
    print("wrote: " + ", ".join(str(w) for w in written))
    return 0 if result.best is not None else 1


def _transmission(args: argparse.Namespace) -> int:
    from hybridopt.components.transmission import minimum_mass_split

    try:
        power = units.parse_quantity(args.power, "power")
        speed = units.parse_quantity(args.speed, "angular_speed")
    except units.UnitError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if power <= 0 or speed <= 0:
        print("error: power and speed must be positive", file=sys.stderr)
        return 2
    r = minimum_mass_split(args.ratio, power, speed, layout=args.layout)
    print(f"{args.layout}-type transmission, n = {args.ratio:g}, {args.power}, {args.speed}: {r.status}")
    if not r.success:
        return 1
    for i, (n, m, k) in enumerate(zip(r.stage_ratios, r.stage_masses, r.multiplicities, strict=True)):
        print(f"  stage {'I' * (i + 1) if i < 3 else i + 1:<4} ratio {n:.4f}  mass {m:.3f} kg (x{k})")
    print(f"  total mass {r.total_mass:.3f} kg")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
