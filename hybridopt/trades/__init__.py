"""Trade studies on built solvers: sweeps and Pareto fronts (``studies``), comparisons of architectures
(``compare``), architecture maps (``archmap``) and the random reliability campaign (``campaign``).

May import: every layer below it (up to and including ``hybridopt.solvers``).
"""
