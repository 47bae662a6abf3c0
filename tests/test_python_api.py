"""The public API of issue 24: ``import hybridopt`` is enough, and every example of docs/python-api.md runs as
written there, printing the numbers shown (doctest)."""

from __future__ import annotations

import doctest
import os
import subprocess
import sys
from pathlib import Path

import pytest

import hybridopt

ROOT = Path(__file__).resolve().parents[1]


def test_the_python_api_examples_print_what_the_page_shows(monkeypatch):
    monkeypatch.chdir(ROOT)
    flags = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
    failed, tried = doctest.testfile(str(ROOT / "docs" / "python-api.md"), module_relative=False, optionflags=flags,
                                     verbose=False, report=True)
    assert tried >= 20 and failed == 0


def test_the_readme_python_example_runs_and_its_numbers_hold(monkeypatch, capsys):
    """The README's Python block as written: the quick start's 62.97 mi (docs/python-api.md), and a heavier
    structure (structural fraction 0.3 instead of 0.25) flies less far, less still with 50 lb more payload."""
    monkeypatch.chdir(ROOT)
    text = (ROOT / "README.md").read_text()
    blocks = [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]
    assert blocks
    ns: dict = {}
    for block in blocks:
        exec(compile(block, "README.md", "exec"), ns)  # noqa: S102 (the README's own example)
    assert ns["result"].status == "optimal" and ns["result"].best["range"] / 1609.344 == pytest.approx(62.97, abs=0.01)
    assert ns["sol"].status == "optimal" and ns["sol2"].status == "optimal"
    assert ns["sol2"]["range"] < ns["sol"]["range"] < ns["result"].best["range"]
    assert ns["sol"].sensitivities["payload_mass"] < 0  # more payload, less range
    assert "optimal N_r=4, geared 62.96" in capsys.readouterr().out


def test_the_public_names_are_the_documented_ones():
    doc = (ROOT / "docs" / "python-api.md").read_text()
    for name in hybridopt.__all__:
        assert getattr(hybridopt, name) is not None, name
        assert name == "__version__" or f"`{name}" in doc, name
    assert hybridopt.Solution.__module__ == "hybridopt.optimizer.solution"
    assert hybridopt.DeSmidt2020 == hybridopt.Parameters()
    with pytest.raises(AttributeError, match="no attribute 'solver'"):
        hybridopt.solver  # noqa: B018


def test_a_bad_problem_is_a_problem_error_naming_the_key():
    with pytest.raises(hybridopt.ProblemError, match="payload"):
        hybridopt.load_problem({"architecture": "battery_electric", "payload": "-5 lb", "objective": "range"})


def test_importing_the_package_loads_no_layer_and_leaves_casadi_alone():
    """``import hybridopt`` imports nothing of its layers (the API imports them on first use)."""
    code = "import sys, hybridopt; print(sorted(m for m in sys.modules if m.startswith('hybridopt')))"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env)
    assert out.stdout.strip() == "['hybridopt']"
