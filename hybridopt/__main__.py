"""``python -m hybridopt``: the same command line as the ``hybridopt`` script."""

from hybridopt.entry import run

run()
