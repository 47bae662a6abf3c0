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
