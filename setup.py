"""Build hook: ship the top-level ``problems/`` folder inside the package as ``hybridopt/problems/``.

The problem files stay at the top level of a clone (``hybridopt solve problems/quickstart.yaml``, and other
branches edit them there); a wheel carries a copy so that ``hybridopt problems``, ``hybridopt solve NAME`` and
``hybridopt validate`` work without a clone. An editable install reads the clone's folder instead
(:func:`hybridopt.inputs.shipped.problems_dir`). Everything else is configured in pyproject.toml.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent


class BuildPyWithProblems(build_py):
    """``build_py`` that also copies ``problems/*.yaml`` into the built package."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):  # an editable install reads the clone's problems/
            return
        target = Path(self.build_lib) / "hybridopt" / "problems"
        self.mkpath(str(target))
        for f in sorted((HERE / "problems").glob("*.yaml")):
            self.copy_file(str(f), str(target / f.name))


setup(cmdclass={"build_py": BuildPyWithProblems})
