"""The solve path: a problem's solvers built once and cached, its parameter values, the branch solves and
off-design missions (``orchestrator``); the one robust way a built solver is solved (``robust``); why no
branch is feasible (``infeasibility``); work done by a forked child on the second CPU (``forked``).

May import: every layer below it (``util``, ``components``, ``optimizer``, ``architectures``, ``missions``,
``inputs``, ``output``).
"""
