"""Faults: an unwritable output is refused before any solve; every file is written atomically with the umask's
mode; Ctrl-C stops serial and parallel studies, keeps and writes the solved points, exits 130; concurrent runs
into one folder leave only whole files."""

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

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "problems" / "quickstart.yaml"
POSIX = pytest.mark.skipif(os.name != "posix", reason="POSIX signals, umask and ptys")


@pytest.fixture(autouse=True, scope="module")
def _sigint_deliverable():
    """Ctrl-C must reach these tests and the processes they start. A suite started as a background job of a
    non-interactive shell inherits SIGINT ignored (POSIX; a child keeps an ignored signal across exec), and six
    of these tests then failed: the default handler is restored for this module's tests."""
    if not hasattr(signal, "SIGINT") or signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
        yield
        return
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def _no_solve(monkeypatch):
    """Make every solve entry point fail the test: the output check must come first."""
    import hybridopt.solvers.orchestrator
    import hybridopt.trades.studies
    import hybridopt.validation  # noqa: F401 - imported first, so its own `from api import solve` stays real
    from hybridopt.architectures import matching

    def boom(*a, **k):
        raise AssertionError("solved before the output folder was checked")

    for mod, name in ((hybridopt.solvers.orchestrator, "solve"), (hybridopt.trades.studies, "run_sweep"),
                      (hybridopt.trades.studies, "pareto"),
                      (matching, "match")):
        monkeypatch.setattr(mod, name, boom)


def _bad_outputs(tmp_path: Path) -> dict[str, str]:
    afile = tmp_path / "file.txt"
    afile.write_text("not a folder")
    return {"under a file": str(afile / "sub"), "is a file": str(afile), "empty": "",
            "name too long": str(tmp_path / ("x" * 300)), "NUL in name": str(tmp_path / "a\0b")}


COMMANDS = {
    "solve": lambda o: ["solve", str(QUICK), "--output", o],
    "sweep": lambda o: ["sweep", str(QUICK), "--set", "payload=100lb:400lb:3", "--output", o],
    "pareto": lambda o: ["pareto", str(QUICK), "--versus", "hover_endurance", "--points", "3", "--output", o],
    "sensitivity": lambda o: ["sensitivity", str(QUICK), "--output", o],
    "validate": lambda o: ["validate", "--problems", str(ROOT / "problems"), "--output", o],
    "match": lambda o: ["match", "--ratio", "1.5", "--output", o],
}


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_unwritable_output_is_exit_2_before_any_solve(command, tmp_path, monkeypatch, capsys):
    _no_solve(monkeypatch)
    import hybridopt.validation

    monkeypatch.setattr(hybridopt.validation, "transmission_rows", lambda *a: pytest.fail("validated"))
    for why, out in _bad_outputs(tmp_path).items():
        before = sorted(tmp_path.rglob("*"))
        assert main(COMMANDS[command](out)) == 2, why
        err = capsys.readouterr().err.strip()
        assert err.startswith("error: ") and "output" in err and "\n" not in err, (why, err)
        assert sorted(tmp_path.rglob("*")) == before, why  # nothing written


def test_unwritable_output_messages_name_the_cause(tmp_path, capsys):
    bad = _bad_outputs(tmp_path)
    for why, text in (("under a file", "file.txt is a file, not a folder"), ("is a file", "is a file, not a folder"),
                      ("empty", "not a valid folder name"), ("name too long", "ong"), ("NUL in name", "NUL")):
        with pytest.raises(outputs.OutputError, match=text):
            outputs.check_output_folder(bad[why])
    outputs.check_output_folder(tmp_path / "new" / "deeper")  # a missing but creatable folder is fine...
    assert not (tmp_path / "new").exists()  # ...and the check creates nothing


@POSIX
@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0, reason="root writes into a 0o500 folder")
def test_read_only_folder_is_refused(tmp_path, monkeypatch, capsys):
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o500)
    _no_solve(monkeypatch)
    assert main(COMMANDS["sweep"](str(ro / "out"))) == 2
    assert "Permission denied" in capsys.readouterr().err


def test_plot_into_an_unwritable_result_folder_is_refused(tmp_path, monkeypatch, capsys):
    folder = tmp_path / "s"
    assert main(["sweep", str(QUICK), "--set", "payload=100lb:400lb:3", "--output", str(folder), "--no-plots"]) == 0
    capsys.readouterr()

    def denied(path, name):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(outputs, "_open_temp", denied)
    assert main(["plot", str(folder)]) == 2
    assert capsys.readouterr().err.startswith("error: output folder")
    assert not list(folder.glob("*.png"))


def test_atomic_writer_keeps_the_old_file_and_no_temp_on_failure(tmp_path):
    target = tmp_path / "a.csv"
    outputs.write_text_atomic(target, "old\n")

    class Broken:
        def savefig(self, f, **kw):
            f.write(b"half a PNG")
            raise RuntimeError("renderer failed")

    with pytest.raises(RuntimeError):
        outputs.save_figure_atomic(Broken(), target)
    assert target.read_text() == "old\n" and sorted(p.name for p in tmp_path.iterdir()) == ["a.csv"]
    outputs.write_text_atomic(target, "new\n")
    assert target.read_text() == "new\n" and len(list(tmp_path.iterdir())) == 1


def test_a_write_failure_is_an_output_error_naming_the_file(tmp_path):
    with pytest.raises(outputs.OutputError, match="cannot write .*missing.*a.csv"):
        outputs.write_text_atomic(tmp_path / "missing" / "a.csv", "x")


UMASK_RUN = """
import os, sys
os.umask(int(sys.argv[1], 8))
from hybridopt.commands.main import main
sys.exit(main(sys.argv[2:]))
"""


@POSIX
@pytest.mark.parametrize(("umask", "mode"), [(0o022, 0o644), (0o002, 0o664)])
def test_output_files_follow_the_umask(umask, mode, tmp_path):
    out = tmp_path / "o"
    r = subprocess.run([sys.executable, "-c", UMASK_RUN, oct(umask), "sweep", str(QUICK), "--set",
                        "payload=100lb:400lb:3", "--output", str(out), "--format", "png,pdf"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    files = sorted(out.iterdir())
    assert {p.suffix for p in files} == {".csv", ".yaml", ".png", ".pdf"}
    assert {p.name: oct(p.stat().st_mode & 0o777) for p in files} == {p.name: oct(mode) for p in files}


# Ctrl-C ------------------------------------------------------------------------------------------------------
def _run_and_interrupt(tmp_path: Path, extra: list[str], after_points: int = 20, points: int = 2000
                       ) -> tuple[int, float, str, str, Path]:
    """Start a sweep of ``points`` payloads in its own session with stderr on a pty (so the progress line
    shows), send SIGINT to the whole process group (as a terminal's Ctrl-C does) once ``after_points`` are
    solved; return (exit code, seconds from SIGINT to exit, stdout, stderr, output folder)."""
    import pty

    out = tmp_path / "o"
    master, slave = pty.openpty()
    proc = subprocess.Popen([sys.executable, "-m", "hybridopt.commands.main", "sweep", str(QUICK), "--set",
                             f"payload=100lb:400lb:{points}", "--output", str(out), "--no-plots", *extra],
                            stdout=subprocess.PIPE, stderr=slave, text=True, start_new_session=True)
    os.close(slave)
    err, t_int = b"", None
    deadline = time.monotonic() + 60
    try:
        while time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    chunk = os.read(master, 4096)
                except OSError:  # EIO: the child closed the pty (it exited)
                    break
                if not chunk:
                    break
                err += chunk
            done = [int(m) for m in re.findall(rb"(\d+)/\d+ points", err)]
            if t_int is None and done and max(done) >= after_points:
                os.killpg(proc.pid, signal.SIGINT)
                t_int = time.monotonic()
            if proc.poll() is not None and not ready:
                break
        stdout, _ = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        os.close(master)
    assert t_int is not None, f"no progress seen: {err.decode(errors='replace')[-500:]}"
    return proc.returncode, time.monotonic() - t_int, stdout, err.decode(errors="replace"), out


def _rows(folder: Path) -> list[dict[str, str]]:
    with open(folder / "sweep.csv", newline="") as f:
        return list(csv.DictReader(f))


@POSIX
@pytest.mark.parametrize("workers", ["1", "2"])
def test_ctrl_c_stops_a_sweep_keeps_and_writes_the_solved_points(workers, tmp_path):
    code, dt, stdout, stderr, out = _run_and_interrupt(tmp_path, ["--workers", workers])
    assert code == 130, stderr
    # a hang guard, not the speed target (stops measured at 0.12-0.68 s): rows < all points shows the stop
    assert dt < 15.0
    assert "Traceback" not in stderr and "Error" not in stderr, stderr
    assert "INTERRUPTED" in stdout
    rows = _rows(out)
    assert 20 <= len(rows) < 4000  # at least the points seen solved, far fewer than the whole sweep
    assert all(r["status"] == "optimal" and float(r["objective [mi]"]) > 0 for r in rows)
    meta = yaml.safe_load((out / "study.yaml").read_text())
    assert meta["interrupted"] is True and meta["points"] == len(rows)
    # the kept rows are a prefix of each worker's contiguous chunk: payloads strictly increasing within a run
    pay = [float(r["payload [lb]"]) for r in rows]
    assert sum(b < a for a, b in zip(pay, pay[1:], strict=False)) <= int(workers)


def test_ctrl_c_stops_a_dask_study_and_keeps_the_running_chunks_rows():
    """The client's Ctrl-C sets a cluster-wide event: the running tasks hand back the points they solved."""
    import threading
    from dataclasses import replace

    import distributed

    from hybridopt.inputs.loader import load_problem
    from hybridopt.trades import studies
    from hybridopt.util import units

    p = load_problem(QUICK)
    p = replace(p, sweep={"payload": [units.LB * (100 + 300 * i / 1999) for i in range(2000)]})
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        sent = {}

        def interrupt() -> None:
            sent["t"] = time.monotonic()
            os.kill(os.getpid(), signal.SIGINT)

        threading.Timer(3.5, interrupt).start()  # the workers have built their solvers and solved points
        res = studies.run_sweep(p, scheduler=c.scheduler_address, workers=2)
        dt = time.monotonic() - sent["t"]
    assert res.interrupted and dt < 15.0  # a hang guard (measured 0.68 s); the row count below shows the stop
    assert 0 < len(res.rows) < 4000 and all(r["status"] == "optimal" for r in res.rows)


def test_casadi_swallowed_sigint_raises_keyboard_interrupt():
    """A SIGINT inside IPOPT becomes a failed solve in CasADi; the solver turns it back into Ctrl-C."""
    import threading

    from hybridopt.inputs.loader import load_problem
    from hybridopt.solvers.orchestrator import problem_parameters, problem_solver

    p = load_problem(QUICK)
    solver = problem_solver(p, p.branches()[0])
    params = problem_parameters(p, p.payload)
    threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    statuses = []
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        while time.monotonic() - t0 < 5:
            statuses.append(solver.solve(params).status)
    assert statuses and set(statuses) == {"optimal"}  # never a failed solve in place of the interrupt


@POSIX
def test_ctrl_c_in_a_plain_solve_is_exit_130_without_traceback(tmp_path):
    proc = subprocess.Popen([sys.executable, "-c", "import signal, os, sys\n"
                             "from hybridopt.solvers import orchestrator as api\n"
                             "real = api.solve_branch\n"
                             "def slow(*a, **k):\n"
                             "    os.kill(os.getpid(), signal.SIGINT)\n"
                             "    return real(*a, **k)\n"
                             "api.solve_branch = slow\n"
                             "from hybridopt.commands.main import main\n"
                             f"sys.exit(main(['solve', {str(QUICK)!r}, '--output', {str(tmp_path / 'o')!r}]))\n"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130 and stderr.strip() == "interrupted", stderr
    assert not (tmp_path / "o").exists()


# concurrent runs -----------------------------------------------------------------------------------------------
@POSIX
def test_concurrent_runs_into_one_folder_leave_whole_files(tmp_path):
    from PIL import Image

    out = tmp_path / "shared"
    cmds = [[sys.executable, "-m", "hybridopt.commands.main", "sweep", str(QUICK), "--set", f"payload=100lb:{hi}lb:4",
             "--output", str(out), "--workers", "1"] for hi in (300, 400)]
    procs = [subprocess.Popen(c, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for c in cmds]
    results = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0] * len(procs), [e for _, e in results]
    names = sorted(p.name for p in out.iterdir())
    assert names == ["study.yaml", "sweep.csv", "sweep.png", "weights.png"]  # no temp file left
    rows = _rows(out)
    assert len(rows) == 8 and len({r["payload [lb]"] for r in rows}) == 4  # one whole run's rows, not a mix
    meta = yaml.safe_load((out / "study.yaml").read_text())
    assert meta["points"] == 8 and meta["kind"] == "sweep"
    for png in ("sweep.png", "weights.png"):
        with Image.open(out / png) as im:
            im.load()  # a truncated or interleaved PNG fails here
            assert im.size[0] > 100


@POSIX
def test_ctrl_c_in_the_transmission_command_is_exit_130_not_a_failed_split(capsys, monkeypatch):
    """`hybridopt transmission` solves a small NLP of its own: a Ctrl-C that CasADi turns into a failed solve
    (simulated: the split catches the interrupt and returns a failure) still stops the command (exit 130)."""
    from dataclasses import replace

    from hybridopt.commands.main import main
    from hybridopt.components import transmission

    real = transmission.minimum_mass_split

    def swallowed(*a, **k):
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(1.0)
        except KeyboardInterrupt:
            pass  # what CasADi does inside IPOPT: the solve ends as a failure
        return replace(real(*a, **k), status="NonIpopt_Exception_Thrown", success=False)

    monkeypatch.setattr(transmission, "minimum_mass_split", swallowed)
    assert main(["transmission", "--ratio", "0.2", "--power", "100 hp", "--speed", "5000 RPM",
                 "--layout", "H"]) == 130
    assert "stage" not in capsys.readouterr().out  # no split printed after the interrupt


def test_a_ctrl_c_surfacing_as_system_error_is_an_interrupt():
    """SWIG reports a KeyboardInterrupt raised inside a CasADi call made from C as SystemError (seen in a sweep
    stopped while a solution was converted); `interrupts.translated` turns it back, other SystemErrors pass."""
    from hybridopt.util import interrupts

    def casadi_like():
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as e:
            raise SystemError("<function DM.__array__> returned a result with an exception set") from e

    with pytest.raises(KeyboardInterrupt), interrupts.translated():
        casadi_like()
    with pytest.raises(SystemError), interrupts.translated():
        raise SystemError("something else")
