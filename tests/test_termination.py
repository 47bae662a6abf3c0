"""SIGTERM and SIGHUP stop a study as Ctrl-C does (the finished points written, exit 143 / 129, one line); no
worker outlives its parent, whatever ends it (``kill -9`` included); a killed run's temporary files are removed
by the next run into its folder."""

from __future__ import annotations

import csv
import os
import re
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from hybridopt.commands.main import main
from hybridopt.util import files as outputs
from hybridopt.util import termination

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "problems" / "quickstart.yaml"
MAP = ROOT / "problems" / "map_payload_distance.yaml"
LINUX = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="/proc, ptys and PR_SET_PDEATHSIG")

RUNS = {
    "sweep": lambda out: ["sweep", str(QUICK), "--set", "payload=100lb:400lb:2000", "--output", str(out),
                          "--no-plots", "--workers", "2"],
    "map": lambda out: ["map", str(MAP), "--x", "payload=100lb:500lb:40", "--y",
                        "mission.outbound.distance=5mi:60mi:40", "--output", str(out), "--no-plots",
                        "--workers", "2"],
}


def _session(sid: int) -> list[int]:
    """The live (not zombie) processes of session ``sid``."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid and fields[0] != "Z":  # fields after the name: state, ppid, pgrp, session
            pids.append(int(entry))
    return pids


def _signal_parent(command: str, sig: int, out: Path, after_points: int = 3
                   ) -> tuple[subprocess.Popen[str], str, str, list[int]]:
    """Run ``command`` in its own session (stderr on a pty: the progress line shows), send ``sig`` to the parent
    process alone once ``after_points`` are solved and its workers run; return (process, stdout, stderr, the
    processes of the session still alive 5 s after the signal)."""
    import pty

    master, slave = pty.openpty()
    proc = subprocess.Popen([sys.executable, "-m", "hybridopt.commands.main", *RUNS[command](out)],
                            stdout=subprocess.PIPE, stderr=slave, text=True, start_new_session=True)
    os.close(slave)
    err, sent = b"", None
    deadline = time.monotonic() + 90
    try:
        while time.monotonic() < deadline and sent is None:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    chunk = os.read(master, 4096)
                except OSError:
                    break
                if not chunk:
                    break
                err += chunk
            done = [int(m) for m in re.findall(rb"(\d+)/\d+ (?:map )?points", err)]
            if done and max(done) >= after_points and len(_session(proc.pid)) >= 3:
                os.kill(proc.pid, sig)
                sent = time.monotonic()
        assert sent is not None, f"no progress seen: {err.decode(errors='replace')[-500:]}"
        stdout = ""
        if sig != signal.SIGKILL:
            stdout, _ = proc.communicate(timeout=60)  # the stdout pipe closes: no worker holds it open
        else:
            proc.wait(timeout=30)
        while time.monotonic() < sent + 5 and _session(proc.pid):
            time.sleep(0.1)
        left = _session(proc.pid)
        while select.select([master], [], [], 0)[0]:  # the last lines; never a blocking read (a live orphan
            try:  # would hold the pty open)
                chunk = os.read(master, 1 << 16)
            except OSError:
                break
            if not chunk:
                break
            err += chunk
    finally:
        for pid in _session(proc.pid):  # never leave a process behind, even when the test fails
            os.kill(pid, signal.SIGKILL)
        os.close(master)
    return proc, stdout, err.decode(errors="replace"), left


@LINUX
@pytest.mark.parametrize("command,sig", [("sweep", signal.SIGTERM), ("map", signal.SIGTERM),
                                         pytest.param("sweep", signal.SIGHUP, marks=pytest.mark.slow)],
                         ids=["sweep-TERM", "map-TERM", "sweep-HUP"])  # SIGHUP's fast test: the plain solve's
def test_sigterm_writes_the_finished_points_stops_the_workers_exits_143(command, sig, tmp_path):
    out = tmp_path / "o"
    proc, stdout, stderr, left = _signal_parent(command, sig, out)
    assert left == [], f"processes of the run alive 5 s after {signal.Signals(sig).name}: {left}"
    assert proc.returncode == 128 + sig, stderr  # 143 (SIGTERM), 129 (SIGHUP)
    assert "Traceback" not in stderr
    last = [line for line in stderr.replace("\r", "\n").splitlines() if line.strip()][-1]
    assert last == f"stopped by {signal.Signals(sig).name}: the points solved so far are written", stderr
    assert "INTERRUPTED" in stdout
    if command == "sweep":
        with open(out / "sweep.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        meta = yaml.safe_load((out / "study.yaml").read_text())
        assert meta["interrupted"] is True and meta["points"] == len(rows)
        assert 3 <= len(rows) < 4000 and all(r["status"] == "optimal" for r in rows)
    else:
        meta = yaml.safe_load((out / "map.yaml").read_text())
        assert meta["interrupted"] is True
        with open(out / "map.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        assert len(rows) == 1600  # every cell is listed; the unsolved ones say so
        solved = [r for r in rows if r["battery_electric status"] != "not solved"]
        assert 1 <= len(solved) < 1600


@LINUX
@pytest.mark.parametrize("command", sorted(RUNS))
def test_kill_9_of_the_parent_leaves_no_worker(command, tmp_path):
    proc, _, _, left = _signal_parent(command, signal.SIGKILL, tmp_path / "o")
    assert proc.returncode == -signal.SIGKILL
    assert left == [], f"processes of the run alive 5 s after kill -9 of the parent: {left}"


def test_sighup_is_exit_129_and_sigterm_143_in_a_plain_solve(tmp_path, capsys, monkeypatch):
    """Outside a study the signal ends the command with nothing written and one line."""
    from hybridopt.solvers import orchestrator as api

    monkeypatch.setenv("HYBRIDOPT_FORK", "0")  # one process: the signal reaches the one running the solve
    for sig, code in ((signal.SIGHUP, 129), (signal.SIGTERM, 143)):
        def solve(*a, _sig=sig, **k):
            os.kill(os.getpid(), _sig)
            time.sleep(1)  # the handler runs at once; never reached
            raise AssertionError("not stopped")

        monkeypatch.setattr(api, "solve_branch", solve)
        assert main(["solve", str(QUICK), "--output", str(tmp_path / "o"), "--no-plots"]) == code
        assert capsys.readouterr().err.strip() == f"stopped by {signal.Signals(sig).name}"
        assert not (tmp_path / "o").exists()
        assert signal.getsignal(sig) is signal.SIG_DFL  # restored after the command


def test_a_signal_in_a_guarded_solve_is_an_interrupt_even_with_sigint_ignored(monkeypatch):
    """A SIGTERM inside IPOPT: CasADi swallows the interrupt its handler raises; the guard still reports it,
    also when SIGINT is ignored (a background job), where no SIGINT handler of the guard is installed."""
    from hybridopt.util import interrupts

    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with termination.handled():
            with interrupts.guard() as hit:
                try:
                    os.kill(os.getpid(), signal.SIGTERM)
                    time.sleep(0.01)
                except KeyboardInterrupt:  # what CasADi would turn into a failed solve
                    pass
            assert hit and termination.received() == signal.SIGTERM
            assert termination.exit_code(130) == 143 and termination.exit_code(2) == 2
    finally:
        signal.signal(signal.SIGINT, old)


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_the_next_run_removes_a_killed_runs_temp_files_and_keeps_a_live_ones(tmp_path):
    folder = tmp_path / "o"
    folder.mkdir()
    host = termination.temp_name("x").split(".")[2].split("-")[0]
    dead = folder / f".sweep.csv.{host}-{_dead_pid()}-0badf00d.tmp"
    live = folder / f".sweep.csv.{host}-{os.getpid()}-0badf00d.tmp"  # a concurrent writer: kept
    other_host = folder / f".sweep.csv.{'%04x' % (int(host, 16) ^ 1)}-{_dead_pid()}-0badf00d.tmp"
    old = folder / ".sweep.csv.0123456789ab.tmp"  # the former naming, two days old
    young = folder / ".study.yaml.0123456789ab.tmp"
    users = folder / ".notes.tmp"  # not a name of ours
    for p in (dead, live, other_host, old, young, users):
        p.write_text("partial")
    os.utime(old, (time.time() - 2 * 86400,) * 2)
    os.utime(users, (time.time() - 2 * 86400,) * 2)
    assert main(["sweep", str(QUICK), "--set", "payload=100lb:400lb:3", "--output", str(folder),
                 "--no-plots", "--quiet"]) == 0
    assert not dead.exists() and not old.exists()
    assert live.exists() and other_host.exists() and young.exists() and users.exists()
    assert (folder / "sweep.csv").exists()


def test_temp_names_hold_the_writer(tmp_path):
    name = termination.temp_name("sweep.csv")
    assert re.fullmatch(rf"\.sweep\.csv\.[0-9a-f]{{4}}-{os.getpid()}-[0-9a-f]{{8}}\.tmp", name)
    outputs.write_text_atomic(tmp_path / "a.txt", "x")
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]
