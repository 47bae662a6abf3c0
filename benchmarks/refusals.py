"""Seconds to refuse an oversized study grid (issue 27: the map of 10 000 x 1 000 cells within 1 s).

    python benchmarks/refusals.py [--repeats N]

Prints the median wall time of the whole command (a new process: start-up, the comparison file loaded, the
axes resolved and the product refused) and of the in-process check alone, for the issue's map from flags and a
sweep product from ``--set``. Each must exit 2.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

CASES = {
    "map 10000 x 1000 (flags)": ["map", str(ROOT / "problems" / "map_payload_distance.yaml"), "--x",
                                 "payload=100lb:500lb:10000", "--y", "mission.outbound.distance=5mi:60mi:1000"],
    "sweep 1000 x 1000 (--set)": ["sweep", str(ROOT / "problems" / "quickstart.yaml"), "--set",
                                  "payload=100lb:400lb:1000", "--set", "battery_mass=100lb:900lb:1000"],
}


def _command(argv: list[str], out: str) -> float:
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "hybridopt", *argv, "--output", out], capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if r.returncode != 2:
        raise SystemExit(f"not refused (exit {r.returncode}): {' '.join(argv)}\n{r.stderr}")
    return dt


def _in_process(argv: list[str], out: str) -> float:
    import contextlib
    import io

    from hybridopt.commands.main import main

    t0 = time.perf_counter()
    with contextlib.redirect_stderr(io.StringIO()):
        code = main([*argv, "--output", out])
    dt = time.perf_counter() - t0
    assert code == 2
    return dt


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "never")
        for label, argv in CASES.items():
            cmd = statistics.median(_command(argv, out) for _ in range(args.repeats))
            _in_process(argv, out)  # the imports and the architectures' first load, outside the figure
            check = statistics.median(_in_process(argv, out) for _ in range(args.repeats))
            print(f"{label:<28} command {cmd:6.3f} s   in process {check:6.3f} s   (target: command <= 1 s)")


if __name__ == "__main__":
    main()
