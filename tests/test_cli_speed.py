"""Issue 14 (command speed): what the faster command path must keep. No timings here (benchmarks/run.py's
``bench_cli`` measures them): matplotlib stays unloaded without plots, the --json document is built only when
printed, a saved figure has the pixels of a plain savefig, and the speed plot's fixed layout keeps every label
inside the figure and clear of the next panel."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from hybridopt.commands import main as cli  # noqa: E402
from hybridopt.inputs.loader import load_problem  # noqa: E402
from hybridopt.output import report  # noqa: E402
from hybridopt.output.plots import standard as plots  # noqa: E402
from hybridopt.solvers.orchestrator import solve  # noqa: E402
from hybridopt.util.files import FIGURE_DPI, save_figure_atomic  # noqa: E402
from hybridopt.util.units import KNOT  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "problems" / "quickstart.yaml"


def test_a_solve_without_plots_never_loads_matplotlib(tmp_path):
    code = ("import sys; from hybridopt.commands import main as cli; "
            f"rc = cli.main(['solve', {str(QUICK)!r}, '--no-plots', '--quiet', '--output', {str(tmp_path)!r}]); "
            "print(rc, 'matplotlib' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["0", "False"]
    assert (tmp_path / "result.yaml").is_file() and not list(tmp_path.glob("*.png"))


def test_the_json_document_is_built_only_when_printed(tmp_path, monkeypatch, capsys):
    calls = []
    real = report.result_dict
    monkeypatch.setattr(report, "result_dict", lambda *a, **k: calls.append(1) or real(*a, **k))
    assert cli.main(["solve", str(QUICK), "--no-plots", "--quiet", "--output", str(tmp_path / "a")]) == 0
    assert calls == []  # result.yaml is written by result_files.write_result, not through this name
    assert cli.main(["solve", str(QUICK), "--no-plots", "--json", "--output", str(tmp_path / "b")]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert calls == [1] and doc["result"]["best_branch"] == "N_r=4, geared"
    written = report.read_result(tmp_path / "b")
    got, file = doc["result"]["branches"][0]["values"]["range"], written["branches"][0]["values"]["range"]
    assert got["unit"] == file["unit"] == "mi" and got["value"] == pytest.approx(file["value"], rel=1e-15)


def test_a_saved_tight_figure_has_the_pixels_of_a_plain_savefig_in_one_draw(tmp_path):
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1, 2], [3, 1, 2], marker="o")
    ax.set_xlabel("forward speed [kt]")
    ax.set_ylabel("a long label of the vertical axis [hp]")
    fig.tight_layout()
    plain = io.BytesIO()
    fig.savefig(plain, format="png", dpi=FIGURE_DPI)  # the layout engine still on: the reference pixels
    draws = []
    fig.canvas.mpl_connect("draw_event", lambda event: draws.append(event))
    save_figure_atomic(fig, tmp_path / "f.png")
    plt.close(fig)
    assert len(draws) == 1  # savefig drew once (the layout engine tight_layout leaves behind drew twice)
    plain.seek(0)
    assert np.array_equal(mpimg.imread(plain), mpimg.imread(tmp_path / "f.png"))


def _boxes(fig):
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    return [ax.get_tightbbox(r) for ax in fig.axes], fig.bbox, r


@pytest.fixture(scope="module")
def solved():
    names = ("quickstart", "hybrid_400lb", "ic_engine_400lb")
    return {n: solve(load_problem(ROOT / "problems" / f"{n}.yaml")) for n in names}


def _check_speed_layout(fig):
    boxes, page, r = _boxes(fig)
    for b in boxes:  # every label, tick label and offset text inside the figure
        assert b.x0 >= page.x0 - 0.5 and b.x1 <= page.x1 + 0.5 and b.y0 >= page.y0 - 0.5 and b.y1 <= page.y1 + 0.5
    tl, tr, bl, br = boxes
    assert tl.x1 < tr.x0 and bl.x1 < br.x0  # a right panel's labels clear the left panel
    assert tl.y0 > bl.y1 and tr.y0 > br.y1  # the lower row's offset text clear of the upper row
    title = next(t for t in fig.texts if t.get_text() == fig.get_suptitle())
    assert title.get_window_extent(r).y0 > max(tl.y1, tr.y1)
    for text in fig.texts:  # the active-constraint line under the panels
        if text.get_text().startswith("active at the optimum"):
            assert text.get_window_extent(r).y1 < min(bl.y0, br.y0)


@pytest.mark.parametrize("system", ["us", "si"])
@pytest.mark.parametrize("name", ["quickstart", "hybrid_400lb", "ic_engine_400lb"])
def test_the_speed_plot_layout_keeps_labels_inside_and_apart(solved, name, system, monkeypatch):
    res = solved[name]
    saved = []
    monkeypatch.setattr(plots, "save_figure_atomic", lambda fig, path, **kw: saved.append(fig) or Path(path))
    monkeypatch.setattr(plots.plt, "close", lambda fig: None)
    plots.performance_vs_speed(res.speed_sweep, Path("unused.png"), f"{res.problem.name}: {res.best.branch}",
                               res.problem.arch.SPEED_PANELS, optimum=res.best.values,
                               active=[n for n, _ in res.best.active], system=system)
    _check_speed_layout(saved[0])
    plt.close(saved[0])


def test_the_speed_plot_layout_holds_wide_tick_labels(monkeypatch):
    """Five-digit values, small fractions (an offset label) and an active line: still inside and apart."""
    v = [s * KNOT for s in np.linspace(2.0, 140.0, 30)]
    sweep = {"speed": v, "range": list(np.linspace(1e3, 9.9e4, 30)), "cruise.battery_power": list(np.linspace(
        1.2e4, 9.8e4, 30)), "cruise.tip_speed": list(np.linspace(1e-5, 3e-5, 30)),
        "cruise.motor_current": list(np.linspace(10010.0, 10090.0, 30)), "feasible": [True] * 25 + [False] * 5}
    saved = []
    monkeypatch.setattr(plots, "save_figure_atomic", lambda fig, path, **kw: saved.append(fig) or Path(path))
    monkeypatch.setattr(plots.plt, "close", lambda fig: None)
    plots.performance_vs_speed(sweep, Path("unused.png"), "wide", active=["lower bound of gear_ratio"], system="si")
    _check_speed_layout(saved[0])
    plt.close(saved[0])
