"""The IPOPT instances of a :class:`hybridopt.optimizer.nlp.Solver`: one per pattern of fixed unknowns, called through
CasADi function buffers.

Why per pattern: a solve that fixes unknowns by equal bounds (a branch's gear ratios, a frozen design, the
fuel loaded) would otherwise hand IPOPT those unknowns to eliminate itself (``fixed_variable_treatment
make_parameter``): their rows and columns stay in every Jacobian and Hessian evaluation, and IPOPT evaluates
the objective gradient twice per iteration to return their bound multipliers. Here they are NLP parameters
of an instance compiled for that pattern (once, on the first solve with it), and the rows that depend on
fixed unknowns only (constant there) are left out. Their multipliers are computed by the caller from the
Lagrangian's gradient (``lam_x = -d(f + lam_g' g)/dx``), which is what IPOPT returns for them.

Why buffers: a CasADi ``Function`` called from Python with a dict of numpy arrays converts every argument and
result (tens of microseconds per call, about 0.2 ms per IPOPT solve here); a :meth:`casadi.Function.buffer`
reads and writes preallocated numpy arrays in place.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Mapping
from typing import Any

import casadi as ca
import numpy as np

from hybridopt.optimizer import chain as nlp_chain

#: IPOPT's warm-start settings (primal-dual start, small barrier parameter): a neighbouring solve then takes a
#: few iterations instead of re-centring from mu = 0.1. (mu_init 1e-8 took the 12-segment mission's +2 % payload
#: restart from 11 iterations to 6, but moved the warm-started validation sweeps: R14's H-over-X verdict at the
#: optimum fell from 6/6 to 5/6 curves; the warm path is part of the validated numbers, so 1e-6 stays)
WARM_OPTIONS = {"ipopt.warm_start_init_point": "yes", "ipopt.mu_init": 1e-6, "ipopt.warm_start_bound_push": 1e-9,
                "ipopt.warm_start_mult_bound_push": 1e-9, "ipopt.warm_start_slack_bound_push": 1e-9,
                "ipopt.mu_strategy": "monotone"}

#: What a mission's warm start adds (``NLP.warm_options``, set by :func:`hybridopt.missions.mission.build`): slacks and
#: bound multipliers pushed to the barrier parameter itself, so the start lies near the central path IPOPT
#: resumes on. A mission has hundreds of inequality rows, dozens near their bounds, and a payload step changes
#: which are active (12-segment hybrid, +2 %: 11 bounds and 27 rows). With pushes of 1e-9 its warm restart spent
#: iterations on inertia corrections and a blow-up of the dual infeasibility: +2 % payload 11 iterations, +5 % 23,
#: and -2 % stopped 1.3e-5 short of the optimum; with these all take 6 and reach it. Range problems keep 1e-9:
#: there the same pushes gain about half an iteration a restart and moved a feasibility-edge point of R14's
#: validation sweep to the H design's other local optimum (docs/model.md section 6.6).
MISSION_WARM_OPTIONS = {"ipopt.warm_start_bound_push": 1e-6, "ipopt.warm_start_mult_bound_push": 1e-6,
                        "ipopt.warm_start_slack_bound_push": 1e-6}


#: What a mission's cold solve sets (``ipopt_options`` of :func:`hybridopt.missions.mission.build`): IPOPT's
#: monotone barrier update (Fiacco-McCormick) instead of the adaptive one. The adaptive rule let the series
#: hybrid's mission solves oscillate between mu 1e-11 and 1e-3 with a Hessian regularised by up to 1e5 (small
#: steps, 250-500 iterations); on the 4 branches x 2 families x 2 default starts of issue 29's 60 km leg the
#: monotone rule took 2756 iterations against 5353 and succeeded from 13 of 16 starts against 5, at the same optima.
MISSION_COLD_OPTIONS = {"ipopt.mu_strategy": "monotone"}

class Buffered:
    """A CasADi function called in place: ``call(*inputs)`` copies the inputs into preallocated arrays, runs
    the function and returns its outputs (views of its own arrays: copy what must outlive the next call).

    Each thread has its own buffer and arrays (a study's tasks may share a process's cached solvers on
    several threads, e.g. a Dask worker), as CasADi gives each ordinary call its own memory.
    """

    def __init__(self, fn: ca.Function) -> None:
        self.fn = fn
        self._local = threading.local()

    def _own(self) -> _Buffer:
        own = getattr(self._local, "buffer", None)
        if own is None:
            own = self._local.buffer = _Buffer(self.fn)
        return own

    def call(self, *inputs: Any, timed: Any = None) -> list[np.ndarray]:
        """Run on ``inputs``; with ``timed``, the call (the arguments' copies and the run: what an ordinary
        CasADi call's argument conversion and run are) is timed into ``timed.call_s``."""
        t0 = time.perf_counter()
        own = self._own()
        for a, v in zip(own.inputs, inputs, strict=False):
            if a.size:
                a[:] = v
        own.run()
        if timed is not None:
            timed.call_s = time.perf_counter() - t0
        return own.outputs

    def stats(self) -> dict[str, Any]:
        """The statistics of this thread's last call (an nlpsol's return status, iterations, timings)."""
        return self._own().buf.stats()


class _Buffer:
    """One thread's buffer of a function: its input and output arrays, bound once."""

    def __init__(self, fn: ca.Function) -> None:
        # a buffer reads and writes the nonzeros only: a sparse argument or result would be misaligned with
        # its dense array (build the function with dense() expressions)
        for i in range(fn.n_in()):
            if fn.nnz_in(i) != fn.numel_in(i):
                raise ValueError(f"input {fn.name_in(i)} of {fn.name()} is sparse: a buffer needs dense ones")
        for i in range(fn.n_out()):
            if fn.nnz_out(i) != fn.numel_out(i):
                raise ValueError(f"output {fn.name_out(i)} of {fn.name()} is sparse: a buffer needs dense ones")
        self.buf, self.run = fn.buffer()
        self.inputs = [np.zeros(fn.numel_in(i)) for i in range(fn.n_in())]
        self.outputs = [np.zeros(fn.numel_out(i)) for i in range(fn.n_out())]
        for i, a in enumerate(self.inputs):
            if a.size:  # an unset (empty) argument reads as zeros
                self.buf.set_arg(i, memoryview(a))
        for i, a in enumerate(self.outputs):
            if a.size:
                self.buf.set_res(i, memoryview(a))


class Instance:
    """The IPOPT problem of a solver for one pattern of fixed unknowns.

    Parameters
    ----------
    problem : dict
        ``{"x", "p", "f", "g"}``: the solver's SX problem (x scaled unknowns, p parameters).
    fixed : numpy.ndarray of bool
        Which unknowns the solves of this instance fix (equal scaled bounds).
    zero : numpy.ndarray of bool
        Which of them are fixed at exactly 0 (a hover time or battery share of 0, as in the report's
        problems): these are substituted as the constant 0, so that the terms they multiply (the hover fuel
        of a zero hover time) vanish from the derivatives IPOPT evaluates, as in a hand-written NLP.
    depends : numpy.ndarray of bool
        ``depends[row, j]``: constraint row ``row`` depends structurally on unknown ``j``.
    options : dict
        nlpsol options of the cold solve (the warm one adds :data:`WARM_OPTIONS` and ``warm_options``).
    name : str
        The solver's function name.
    gradient : callable
        ``() -> (lam, gx)``: the constraint multipliers' symbol and the Lagrangian's gradient d(f + lam' g)/dx
        (asked for only if this pattern eliminates unknowns: their multipliers).
    chain : tuple, optional
        ``(nlp_chain.Chain, objective factor)`` of a mission's NLP: IPOPT's Jacobian and Hessian are built by
        the chain rule through its hubs (:func:`hybridopt.optimizer.chain.derivatives`), not by CasADi's own.
    warm_options : dict, optional
        What the warm instance adds to :data:`WARM_OPTIONS` (a mission's :data:`MISSION_WARM_OPTIONS`).
    """

    def __init__(self, problem: Mapping[str, Any], fixed: np.ndarray, zero: np.ndarray, depends: np.ndarray,
                 options: Mapping[str, Any], name: str, gradient: Callable[[], tuple[Any, Any]],
                 chain: tuple[Any, float] | None = None, warm_options: Mapping[str, Any] | None = None) -> None:
        x, p, f, g = problem["x"], problem["p"], problem["f"], problem["g"]
        # every unknown fixed: IPOPT keeps them (an empty x is not an NLP) and finds no freedom itself
        eliminated = fixed & ~fixed.all()
        zero = zero & eliminated
        self.free = np.flatnonzero(~eliminated)
        self.fixed = np.flatnonzero(eliminated & ~zero)  # NLP parameters of this instance
        self.eliminated = np.flatnonzero(eliminated)  # not IPOPT's unknowns: their multipliers are the caller's
        zs = None
        if zero.any():
            zs = ca.vertcat(*[x[int(i)] for i in np.flatnonzero(zero)])
            f, g = ca.substitute([f, g], [zs], [ca.DM.zeros(zs.shape[0])])
            depends = np.zeros(depends.shape, dtype=bool)
            rows, cols = ca.jacobian_sparsity(g, x).get_triplet()
            depends[rows, cols] = True
        # rows that depend on fixed unknowns only: constants of this pattern, checked afterwards, not posed
        # (IPOPT would see a zero Jacobian row, a degree of freedom it does not have)
        if depends.size and eliminated.any():
            posed = (depends & ~eliminated).any(axis=1)
        else:
            posed = np.ones(g.shape[0], dtype=bool)
        self.rows = np.flatnonzero(posed)
        self.unposed = unposed = np.flatnonzero(~posed)
        # what IPOPT's answer lacks: the rows not posed (for the verdict, at once) and d(Lagrangian)/dx of the
        # eliminated unknowns (their multipliers, on demand), from the solver's own expressions (before any
        # zero substitution)
        self._unposed_g = Buffered(ca.Function("unposed_g", [x, p], [ca.densify(problem["g"][unposed.tolist()])])) \
            if unposed.size else None
        # built on the first read of the multipliers (the Lagrangian's gradient is most of a mission's); a sweep
        # whose warm starts keep the unknowns fixed never reads them
        self._elim_gx: Buffered | None = None
        self._gradient, self._xp = gradient, (x, p)
        self.n_x, self.n_g, self.n_p = x.shape[0], g.shape[0], p.shape[0]
        self._problem = {"x": ca.vertcat(*[x[int(i)] for i in self.free]),
                         "p": ca.vertcat(p, *[x[int(i)] for i in self.fixed]),
                         "f": f, "g": g if self.rows.size == self.n_g else
                         ca.vertcat(*[g[int(i)] for i in self.rows]) if self.rows.size else ca.SX(0, 1)}
        self._options, self._name = dict(options), name
        self._warm_options = {**WARM_OPTIONS, **(warm_options or {})}
        if chain is not None:
            self._options.update(nlp_chain.derivatives(
                chain[0], chain[1], self._problem["x"], self._problem["p"], zs,
                None if self.rows.size == self.n_g else self.rows.tolist(), self._problem["g"]))
        self._cold = Buffered(ca.nlpsol(name, "ipopt", self._problem, self._options))
        self._warm: Buffered | None = None  # built on the first warm start
        # (warm, max_iter) -> an instance whose IPOPT stops at another iteration limit (a role of the strategy
        # whose solves usually fail, :mod:`hybridopt.solvers.robust`), compiled on first use
        self._capped: dict[tuple[bool, int], Buffered] = {}
        self.last: Buffered = self._cold
        self.call_s = 0.0

    def _variant(self, suffix: str, options: Mapping[str, Any]) -> Buffered:
        """An instance of the same problem with other IPOPT ``options``: the cold instance's derivatives (their
        symbolic generation is most of an nlpsol's build), only IPOPT's options differ."""
        cold = self._cold.fn
        shared = {"grad_f": cold.get_function("nlp_grad_f"), "jac_g": cold.get_function("nlp_jac_g"),
                  "hess_lag": cold.get_function("nlp_hess_l")}
        return Buffered(ca.nlpsol(self._name + suffix, "ipopt", self._problem, {**self._options, **options, **shared}))

    def warm_instance(self) -> Buffered:
        """The instance with IPOPT's warm-start options, compiled on first use."""
        if self._warm is None:
            self._warm = self._variant("_warm", self._warm_options)
        return self._warm

    def instance(self, warm: bool, max_iter: int | None = None) -> Buffered:
        """The cold or warm instance, or (``max_iter`` below the solver's own limit) one that stops IPOPT at
        ``max_iter`` iterations: up to there its iterates are the uncapped instance's, so a solve that converges
        within the cap is the same solve (compiled on first use, keyed by the cap: no starting value)."""
        if max_iter is None or max_iter >= self._options.get("ipopt.max_iter", 3000):
            return self.warm_instance() if warm else self._cold
        key = (warm, int(max_iter))
        if key not in self._capped:
            extra = self._warm_options if warm else {}
            self._capped[key] = self._variant(f"_cap{key[1]}{'_warm' if warm else ''}",
                                              {**extra, "ipopt.max_iter": key[1]})
        return self._capped[key]

    def solve(self, x0: np.ndarray, p: np.ndarray, setup: Setup, lam_g0: np.ndarray | None = None,
              lam_x0: np.ndarray | None = None, max_iter: int | None = None
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, np.ndarray, dict[str, Any]]:
        """One IPOPT solve in the solver's full scaled coordinates (cold, or primal-dual warm where both
        multiplier vectors are given) with the bounds of ``setup`` (one of this instance's). Returns (x, lam_g,
        lam_x, f, g, stats), full length: ``f`` the scaled objective and ``g`` every constraint row at ``x``
        (IPOPT's values where posed); ``lam_g`` is 0 for the rows not posed and ``lam_x`` of the eliminated
        unknowns 0 (:meth:`eliminated_multipliers` works them out). :attr:`call_s` is IPOPT's call alone.
        ``max_iter``: IPOPT's iteration limit of this solve (:meth:`instance`; default the solver's)."""
        free, rows = self.free, self.rows
        warm = lam_g0 is not None and lam_x0 is not None
        fn = self.instance(warm, max_iter)
        pe = np.concatenate([p, setup.fixed_values]) if self.fixed.size else p
        if warm:
            x_f, f, g_r, lx_f, lg_r, _ = fn.call(x0[free], pe, setup.lbx_free, setup.ubx_free, setup.lbg_rows,
                                                 setup.ubg_rows, lam_x0[free], lam_g0[rows], timed=self)
        else:
            x_f, f, g_r, lx_f, lg_r, _ = fn.call(x0[free], pe, setup.lbx_free, setup.ubx_free, setup.lbg_rows,
                                                 setup.ubg_rows, 0.0, 0.0, timed=self)
        self.last = fn
        x = setup.lbx.copy()  # the fixed unknowns at their values
        x[free] = x_f
        lam_x = np.zeros(self.n_x)
        lam_x[free] = lx_f
        lam_g = np.zeros(self.n_g)
        lam_g[rows] = lg_r
        if self._unposed_g is None:
            g = g_r.copy()
        else:
            g = np.empty(self.n_g)
            g[rows] = g_r
            g[self.unposed] = self._unposed_g.call(x, p)[0]
        return x, lam_g, lam_x, float(f[0]), g, fn.stats()

    def eliminated_multipliers(self, x: np.ndarray, p: np.ndarray, lam_g: np.ndarray) -> np.ndarray:
        """``-d(f + lam_g' g)/dx`` of the eliminated unknowns at a solve's answer: what IPOPT returns as the
        multipliers of fixed unknowns (their sensitivities; a warm start of a solve that frees them)."""
        if not self.eliminated.size:
            return np.zeros(0)
        if self._elim_gx is None:
            lam, gx = self._gradient()
            self._elim_gx = Buffered(ca.Function("eliminated_gx", [*self._xp, lam],
                                                 [ca.densify(gx[self.eliminated.tolist()])]))
        return -self._elim_gx.call(x, p, lam_g)[0]


class Setup:
    """What the solves with one set of bounds (scaled) hand IPOPT besides their start, worked out once: a
    study or a speed sweep solves many times with the same bounds. Its arrays are read-only (shared)."""

    __slots__ = ("conflicts", "fixed", "fixed_values", "inst", "lbg_rows", "lbx", "lbx_free", "sens_index",
                 "ubg_rows", "ubx", "ubx_free")

    def __init__(self, lbx: np.ndarray, ubx: np.ndarray, conflicts: list[tuple[str, float]], inst: Instance,
                 lbg: np.ndarray, ubg: np.ndarray, sens_index: dict[str, int]) -> None:
        self.lbx, self.ubx, self.conflicts, self.inst, self.sens_index = lbx, ubx, conflicts, inst, sens_index
        self.fixed = lbx == ubx
        self.lbx_free, self.ubx_free = lbx[inst.free], ubx[inst.free]
        self.fixed_values = lbx[inst.fixed]
        self.lbg_rows, self.ubg_rows = lbg[inst.rows], ubg[inst.rows]
        for a in (lbx, ubx, self.fixed, self.lbx_free, self.ubx_free, self.fixed_values, self.lbg_rows,
                  self.ubg_rows):
            a.flags.writeable = False
