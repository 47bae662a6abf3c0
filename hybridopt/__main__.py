"""``python -m hybridopt``: the same command line as the ``hybridopt`` script."""

from hybridopt.commands.entry import run

run()
