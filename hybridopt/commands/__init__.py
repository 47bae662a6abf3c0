"""The command line: the ``hybridopt`` console script (``entry``), its commands (``main``), the comparison
and map commands (``compare``), the flag checks done before anything is solved (``checks``) and what is
printed where (``console``).

The top layer: may import every other layer.
"""
