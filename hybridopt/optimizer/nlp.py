"""The NLP core: named scaled variables, named parameters, named constraint groups; build once, solve many.

An architecture declares its unknowns with :meth:`NLP.variable` (a scale, bounds and an initial guess in SI),
the quantities that change between solves with :meth:`NLP.parameter`, its equations with
:meth:`NLP.equal` / :meth:`NLP.bound`, and the derived quantities a user wants to see with :meth:`NLP.output`.
:meth:`NLP.build` turns this into one CasADi/IPOPT solver plus evaluation functions; :meth:`Solver.solve`
then takes new parameter values, bounds and warm starts without rebuilding anything.

Sensitivities: at a local optimum the derivative of the optimal objective with respect to a parameter is
the partial derivative of the Lagrangian f + lam_g' g (envelope theorem), evaluated by a CasADi function
built once. For a design variable fixed by equal bounds it is -lam_x; an active bound that is the model's own
parameter expression adds -lam_x dB/dp. The solver turns IPOPT's answer into a :class:`Solution` at once (rows,
objective, violations, active limits: vectorised, one buffered evaluation); the outputs and sensitivities are
evaluated on their first read (:class:`hybridopt.optimizer.solution.Named`).
"""

from __future__ import annotations

import math
import re
import threading
import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from typing import Any

import casadi as ca
import numpy as np

from hybridopt.optimizer.ipopt import Buffered, Instance, Setup
from hybridopt.optimizer.solution import Later, Named, Solution, best_of  # noqa: F401 (re-exported: the solve result types)
from hybridopt.optimizer.starts import DefinedStarts
from hybridopt.optimizer.symbols import ConstraintGroup, Parameter, Variable, scaled_bounds
from hybridopt.util import interrupts


class NLP:
    """A symbolic NLP under construction (CasADi SX)."""

    def __init__(self, name: str = "nlp") -> None:
        self.name = name
        self.variables: dict[str, Variable] = {}
        self.parameters: dict[str, Parameter] = {}
        self.groups: dict[str, ConstraintGroup] = {}
        self.outputs: dict[str, tuple[Any, str, str]] = {}
        self._x: list[ca.SX] = []
        self._p: list[ca.SX] = []
        self._g: list[ca.SX] = []
        self._glb: list[float] = []
        self._gub: list[float] = []
        self._expr: dict[str, Any] = {}
        self.checks: dict[str, tuple[Any, float, float]] = {}
        self.param_bounds: dict[tuple[str, str], Any] = {}  # (variable, 'lb'|'ub') -> parameter expression
        self.definitions: dict[str, Any] = {}  # variable -> the SI expression its start is worked out from
        self._category = "operating"
        self.objective: Any = None
        self.objective_name = ""
        self.objective_kind = "dimensionless"
        self.objective_scale = 1.0
        self.sense = "min"
        self.chain: Any = None  # a mission's staged rows (nlp_chain.resolve): derivatives by the chain rule
        self.warm_options: dict[str, Any] = {}  # IPOPT options a warm start adds (a mission's, nlp_ipopt)

    # declarations -----------------------------------------------------------------------------------
    def variable(self, name: str, init: float, scale: float | None = None, lb: Any = -math.inf,
                 ub: Any = math.inf, *, kind: str, doc: str = "") -> ca.SX:
        """Declare an unknown (SI ``init``, bounds) and return its symbolic SI value ``scale * x``.

        ``lb``/``ub`` are floats or expressions of NLP parameters only (e.g. ``P.stage_ratio_max``): such a
        bound is evaluated from the parameter values at every solve, so an override of the parameter takes
        effect on a solver built earlier (no parameter is read as a float at build time).
        """
        if name in self.variables or name in self.parameters:
            raise ValueError(f"duplicate NLP symbol {name!r}")
        scale = float(scale if scale is not None else max(abs(init), 1e-12))
        xs = ca.SX.sym(name)
        lb, ub = self._bound_value(name, "lb", lb), self._bound_value(name, "ub", ub)
        self.variables[name] = Variable(name, len(self._x), scale, lb, ub, init, kind, doc, self._category)
        self._x.append(xs)
        expr = scale * xs
        self._expr[name] = expr
        self.outputs.setdefault(name, (expr, kind, doc))
        return expr

    def define(self, name: str, expr: Any) -> None:
        """Start unknown ``name``, where a caller's start (a dict) leaves it out, at ``expr`` (SI) at that start
        (:class:`hybridopt.optimizer.starts.DefinedStarts`): an unknown a row ties to others keeps the row met."""
        if name not in self.variables:
            raise KeyError(f"unknown NLP variable {name!r}")
        self.definitions[name] = expr

    @contextmanager
    def category(self, name: str) -> Iterator[None]:
        """Every variable declared inside ``with nlp.category("design"):`` belongs to ``name`` (AeroSandbox's
        variable categories): an off-design solve freezes the ``design`` ones at a sized vehicle's values."""
        previous, self._category = self._category, name
        try:
            yield
        finally:
            self._category = previous

    def in_category(self, name: str) -> list[str]:
        """Names of the variables of category ``name``, in declaration order."""
        return [v.name for v in self.variables.values() if v.category == name]

    def _bound_value(self, name: str, side: str, bound: Any) -> float:
        """A float bound as is; a parameter expression recorded in ``param_bounds`` and returned at the
        parameters' default values (the bound the build's own defaults give)."""
        if not isinstance(bound, ca.SX):
            return float(bound)
        if ca.depends_on(bound, ca.vertcat(*self._x)) if self._x else False:
            raise ValueError(f"bound {side} of {name!r} depends on unknowns; pose it as a constraint")
        self.param_bounds[(name, side)] = bound
        fun = ca.Function("b", [ca.vertcat(*self._p)], [bound])
        return float(fun([q.value for q in self.parameters.values()]))

    def parameter(self, name: str, value: float, kind: str, doc: str = "") -> ca.SX:
        """Declare a parameter with its default SI value and its quantity kind (:mod:`hybridopt.util.quantities`)
        and return its symbol."""
        if name in self.variables or name in self.parameters:
            raise ValueError(f"duplicate NLP symbol {name!r}")
        ps = ca.SX.sym(name)
        self.parameters[name] = Parameter(name, len(self._p), float(value), kind, doc)
        self._p.append(ps)
        self._expr[name] = ps
        return ps

    def _constrain(self, name: str, expr: Any, lb: Any, ub: Any, scale: float, equality: bool, doc: str) -> None:
        if name in self.groups:
            raise ValueError(f"duplicate constraint group {name!r}")
        # a mission declares hundreds of rows: no conversion or CasADi shape query that is not needed
        e = expr if isinstance(expr, ca.SX) else ca.SX(expr)
        if e.size2() != 1:
            e = ca.vec(e)
        if scale != 1.0:
            e = e / scale
        n = e.size1()
        start = len(self._glb)
        self._g.append(e)
        lbv, ubv = scaled_bounds(lb, ub, n, scale, self._glb, self._gub)
        self.groups[name] = ConstraintGroup(name, start, start + n, lbv, ubv, scale, equality, doc)

    def equal(self, name: str, expr: Any, scale: float = 1.0, doc: str = "") -> None:
        """Add the equality group ``expr == 0`` (``scale``: typical magnitude of the terms of ``expr``)."""
        self._constrain(name, expr, 0.0, 0.0, scale, True, doc)

    def bound(self, name: str, expr: Any, lb: float = -math.inf, ub: float = math.inf, scale: float = 1.0,
              doc: str = "") -> None:
        """Add the inequality group ``lb <= expr <= ub`` (SI)."""
        self._constrain(name, expr, lb, ub, scale, False, doc)

    def check(self, name: str, expr: Any, lb: float = -math.inf, ub: float = math.inf) -> None:
        """A condition ``lb <= expr <= ub`` on parameters only (no unknowns): checked at every solve and
        reported as a violated constraint, not posed to IPOPT (whose Jacobian would have a zero row)."""
        self.checks[name] = (expr, lb, ub)

    def output(self, name: str, expr: Any, kind: str, doc: str = "") -> Any:
        """Register a derived quantity (SI) under ``name`` with its quantity kind (:mod:`hybridopt.util.quantities`:
        declared where the output is made, never defaulted); returns ``expr``."""
        self.outputs[name] = (expr, kind, doc)
        self._expr[name] = expr
        return expr

    def __getitem__(self, name: str) -> Any:
        return self._expr[name]

    def __contains__(self, name: str) -> bool:
        return name in self._expr

    def set_objective(self, expr: Any, sense: str = "max", scale: float = 1.0, name: str = "objective",
                      kind: str = "dimensionless") -> None:
        """Set the objective (``sense`` 'max' or 'min'; ``scale`` its typical magnitude in SI)."""
        if sense not in ("max", "min"):
            raise ValueError("sense must be 'max' or 'min'")
        self.objective, self.sense, self.objective_scale = expr, sense, float(scale)
        self.objective_name, self.objective_kind = name, kind

    def build(self, *, verbose: bool = False, ipopt_options: Mapping[str, Any] | None = None) -> Solver:
        """Compile the solver and evaluation functions once."""
        return Solver(self, verbose=verbose, ipopt_options=ipopt_options)


# IPOPT handles NaN trial points itself (it shortens the step); their CasADi warnings are noise unless verbose
_QUIET = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "show_eval_warnings": False}


class Solver:
    """A compiled NLP: solve with new parameters, bounds and warm starts, never rebuilding."""

    def __init__(self, nlp: NLP, *, verbose: bool = False, ipopt_options: Mapping[str, Any] | None = None):
        if nlp.objective is None:
            raise ValueError("the NLP has no objective")
        t0 = time.perf_counter()
        self.nlp = nlp
        x = ca.vertcat(*nlp._x)
        p = ca.vertcat(*nlp._p) if nlp._p else ca.SX(0, 1)
        g = ca.vertcat(*nlp._g) if nlp._g else ca.SX(0, 1)
        sign = -1.0 if nlp.sense == "max" else 1.0
        f = sign * nlp.objective / nlp.objective_scale
        opts: dict[str, Any] = {} if verbose else dict(_QUIET)
        # lam_p: the sensitivities are computed from the Lagrangian here (at_optimum); CasADi's own would cost
        # a solve of a linear system per call and warn after every failed solve
        opts["calc_lam_p"] = False
        opts["no_nlp_grad"] = True  # nor is CasADi's d(Lagrangian)/d(x, p) used: not generated (~20 ms an instance)
        opts.update({"ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7, "ipopt.max_iter": 500,
                     "ipopt.mu_strategy": "adaptive", "ipopt.bound_relax_factor": 0.0,
                     "ipopt.honor_original_bounds": "yes"})
        if ipopt_options:
            opts.update({k if "." in k else f"ipopt.{k}": v for k, v in ipopt_options.items()})
        fname = "nlp_" + "_".join(re.findall(r"[A-Za-z0-9]+", nlp.name))
        self._problem = {"x": x, "p": p, "f": f, "g": g}
        self._fname, self._opts = fname, opts
        self._chain = (nlp.chain, sign / nlp.objective_scale) if nlp.chain is not None else None
        # no relaxed bounds and the answer projected onto them: IPOPT's x is within its bounds (a fixed unknown is
        # its bound), so the verdict need not check them
        self._bounds_exact = opts.get("ipopt.bound_relax_factor") == 0.0 and \
            opts.get("ipopt.honor_original_bounds") == "yes"
        # one IPOPT instance per pattern of fixed unknowns (nlp_ipopt), compiled on first use or by prepare()
        self._instances: dict[bytes, Instance] = {}
        self.last_call_s = 0.0
        self._made_solves = threading.local()  # this thread's IPOPT solves (solves_made)
        names = list(nlp.outputs)
        self._out_names = names
        out = ca.vertcat(*[o if isinstance(o, ca.SX) else ca.SX(o) for o in (nlp.outputs[n][0] for n in names)])
        lam = ca.SX.sym("lam_g", g.shape[0])
        # the Lagrangian's derivatives and the evaluation functions built from them are made on first use (a
        # build that is solved once and read for its objective, the reference benchmark's, needs none of them)
        self._lag = (lam, f + ca.dot(lam, g), out, ca.SX(nlp.objective))
        self._lazy: dict[str, Any] = {}
        self._starts = DefinedStarts(nlp, x, p) if nlp.definitions else None
        self._kinds = {n: o[1] for n, o in nlp.outputs.items()}
        self._out_index = {n: i for i, n in enumerate(names)}
        self._sens_names: dict[bytes, dict[str, int]] = {}
        groups = list(nlp.groups.values())
        self._group_names = [grp.name for grp in groups]
        self._group_scale = np.array([grp.scale for grp in groups])
        self._group_start = np.array([grp.start for grp in groups], dtype=int)
        self._group_size = np.array([grp.stop - grp.start for grp in groups], dtype=int)
        self._group_ineq = np.array([not grp.equality for grp in groups], dtype=bool)
        self._group_lo, self._group_n = self._group_start.tolist(), self._group_size.tolist()
        self._groups_full = bool(groups) and bool((self._group_size > 0).all())  # reduceat needs no mask
        self._var_names = list(nlp.variables)
        self._par_names = list(nlp.parameters)
        self._par_index = {n: i for i, n in enumerate(self._par_names)}
        # per unknown: index, scale, whether its lower/upper bound is a model limit (a parameter expression)
        self._bound_info = {v.name: (v.index, v.scale, (v.name, "lb") in nlp.param_bounds,
                                     (v.name, "ub") in nlp.param_bounds) for v in nlp.variables.values()}
        self._group_index = {n: i for i, n in enumerate(self._group_names)}
        self._p_at: dict[tuple[str, ...], np.ndarray] = {}
        self._setups: dict[tuple[Any, ...], Setup] = {}
        self._x0 = np.array([v.init / v.scale for v in nlp.variables.values()])
        self._scales = np.array([v.scale for v in nlp.variables.values()])
        self._lbx = np.array([v.lb for v in nlp.variables.values()]) / self._scales
        self._ubx = np.array([v.ub for v in nlp.variables.values()]) / self._scales
        self._lbg = np.array(nlp._glb)
        self._ubg = np.array(nlp._gub)
        # which unknowns each constraint row depends on: a row whose unknowns are all fixed by the bounds of a
        # solve (a frozen design's closure) is a constant there; it is checked, not posed (IPOPT would count it
        # as a degree of freedom it does not have)
        sp = ca.jacobian_sparsity(g, x) if g.shape[0] else None  # structural: no symbolic Jacobian needed
        self._rows_of: np.ndarray = np.zeros((g.shape[0], len(nlp._x)), dtype=bool)
        if sp is not None:
            rows, cols = sp.get_triplet()
            self._rows_of[rows, cols] = True
        self._parameter_side(nlp, p)
        self.build_time = time.perf_counter() - t0

    def _made(self, name: str) -> Any:
        """The lazily made evaluation pieces: ``gx`` = d(f + lam' g)/dx; ``at_optimum`` (rows, objective SI,
        gx; for :meth:`evaluate` and :meth:`residuals`); ``on_read`` (outputs SI, d(Lagrangian)/dp: a
        Solution's values and sensitivities, on their first read). Buffered calls: a CasADi call from Python
        with array conversions costs ~60 us, a buffered one a few; dense, as a buffer reads the nonzeros only
        (an output that is structurally 0 would shift the values after it)."""
        made = self._lazy.get(name)
        if made is not None:
            return made
        x, p, g = self._problem["x"], self._problem["p"], self._problem["g"]
        lam, lag, out, obj = self._lag
        if name == "gx":
            made = ca.gradient(lag, x)
        elif name == "at_optimum":
            made = Buffered(ca.Function("at_optimum", [x, p, lam], [ca.densify(g), ca.densify(obj),
                                                                    ca.densify(self._made("gx"))]))
        else:
            made = Buffered(ca.Function("on_read", [x, p, lam], [ca.densify(out), ca.densify(ca.gradient(lag, p))]))
        self._lazy[name] = made
        return made

    @property
    def _at_optimum(self) -> Buffered:
        return self._made("at_optimum")

    @property
    def _on_read(self) -> Buffered:
        return self._made("on_read")

    def _parameter_side(self, nlp: NLP, p: Any) -> None:
        """What depends on the parameters only: defaults, bounds that are parameter expressions, checks."""
        self._p0 = np.array([q.value for q in nlp.parameters.values()])
        # bounds that are parameter expressions: one function p -> their scaled values, evaluated per solve
        self._pb_index = [(nlp.variables[v].index, side) for v, side in nlp.param_bounds]
        pb = ca.vertcat(*[ca.SX(e) for e in nlp.param_bounds.values()]) if nlp.param_bounds else None
        self._pb = ca.Function("param_bounds", [p], [pb]) if pb is not None else None
        # d(bound)/dp: an active parameter-expression bound adds -lam_x dB/dp to d(objective)/dp. The bounds,
        # their Jacobian and the parameter-only checks in one call per solve (each CasADi call costs tens of us)
        n_pb = len(self._pb_index)
        chk = [ca.SX(e) for e, _, _ in nlp.checks.values()]
        self._p_side = ca.Function("p_side", [p], [pb if pb is not None else ca.SX(0, 1),
                                                   ca.jacobian(pb, p) if pb is not None else ca.SX(0, p.shape[0]),
                                                   ca.vertcat(*chk) if chk else ca.SX(0, 1)])
        self._pb_rows = np.array([i for i, _ in self._pb_index], dtype=int).reshape(n_pb)
        self._pb_upper = np.array([side == "ub" for _, side in self._pb_index], dtype=bool).reshape(n_pb)
        self._check_lim = [(name, lo, hi) for name, (_, lo, hi) in nlp.checks.items()]
        self._p_last: tuple[bytes, tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None

    # helpers ----------------------------------------------------------------------------------------
    @property
    def parameter_names(self) -> list[str]:
        return list(self.nlp.parameters)

    def parameter_vector(self, params: Mapping[str, float] | None = None) -> np.ndarray:
        """Default parameter vector with ``params`` (SI, by name) substituted."""
        p = self._p0.copy()
        if params:
            # the positions of a set of names, cached: a study passes the same names at every point
            names = tuple(params)
            at = self._p_at.get(names)
            if at is None:
                idx = self._par_index
                try:
                    at = np.array([idx[k] for k in names], dtype=int)
                except KeyError as e:
                    raise KeyError(f"unknown NLP parameter {e.args[0]!r}; known: {self.parameter_names}") from None
                if len(self._p_at) < 64:
                    self._p_at[names] = at
            p[at] = np.fromiter(params.values(), float, at.size)
        return p

    def evaluate(self, x: Mapping[str, float] | np.ndarray, params: Mapping[str, float] | None = None
                 ) -> dict[str, float]:
        """All outputs (SI) at a point given as SI variable values (dict) or a scaled vector."""
        xs = self._scaled(x)
        vals = self._point_values(xs, self.parameter_vector(params))[0]
        return dict(zip(self._out_names, vals.tolist(), strict=True))

    def _point_values(self, xs: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(outputs SI, scaled constraint rows) at scaled point ``xs``."""
        return self._on_read.call(xs, p, 0.0)[0].copy(), self._at_optimum.call(xs, p, 0.0)[0].copy()

    def _scaled(self, x: Mapping[str, float] | np.ndarray) -> np.ndarray:
        if isinstance(x, Mapping):
            xs = self._x0.copy()
            for k, v in x.items():
                var = self.nlp.variables[k]
                xs[var.index] = v / var.scale
            return xs
        return np.asarray(x, float)

    def residuals(self, x: Mapping[str, float] | np.ndarray, params: Mapping[str, float] | None = None
                  ) -> dict[str, float]:
        """Largest violation of each constraint group (SI units of the group) at a point."""
        gv = self._point_values(self._scaled(x), self.parameter_vector(params))[1]
        return self._group_violation(gv)

    def _group_violation(self, gv: np.ndarray) -> dict[str, float]:
        viol = np.maximum(np.maximum(self._lbg - gv, gv - self._ubg), 0.0)
        vals = self._group_max(viol) * self._group_scale
        return dict(zip(self._group_names, vals.tolist(), strict=True))

    def parameter_bounds(self, p: np.ndarray, side: tuple[Any, ...] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Scaled variable bounds at parameter vector ``p`` (declared floats, parameter-expression bounds
        evaluated at ``p``; ``side``: the :meth:`_p_side` values at ``p`` if already computed)."""
        lbx, ubx = self._lbx.copy(), self._ubx.copy()
        if self._pb_rows.size:
            vals = (side[0] if side is not None else np.array(self._pb(p)).ravel()) / self._scales[self._pb_rows]
            up = self._pb_upper
            ubx[self._pb_rows[up]] = vals[up]
            lbx[self._pb_rows[~up]] = vals[~up]
        return lbx, ubx

    def _p_side_values(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(parameter-expression bounds SI, their Jacobian d/dp, parameter-only check values) at ``p``; the last
        parameter vector's are kept (a speed sweep or a multi-start solves many times at one ``p``)."""
        if not self._pb_rows.size and not self._check_lim:
            return np.zeros(0), np.zeros((0, p.size)), np.zeros(0)
        key = p.tobytes()
        if self._p_last is not None and self._p_last[0] == key:
            return self._p_last[1]
        pb, jac, chk = self._p_side(p)
        vals = (np.array(pb).ravel(), np.array(jac).reshape(self._pb_rows.size, p.size), np.array(chk).ravel())
        self._p_last = (key, vals)
        return vals

    def prepare(self, bounds: Mapping[str, tuple[float, float]] | None = None,
                params: Mapping[str, float] | None = None, *, warm: bool = True) -> None:
        """Compile the IPOPT instances (cold and, with ``warm``, warm-start) that the solves with ``bounds``
        (SI) will use, which are otherwise compiled on the first such solve: a build that is timed, or
        finished before its solves."""
        p = self.parameter_vector(params)
        inst = self._setup(p, self._p_side_values(p), bounds or {}).inst
        if warm:
            inst.warm_instance()

    def _instance(self, lbx: np.ndarray, ubx: np.ndarray) -> Instance:
        """The IPOPT instance of this pattern of fixed unknowns (and of those fixed at 0), compiled on its first
        solve."""
        fixed = lbx == ubx
        zero = fixed & (lbx == 0.0)
        key = fixed.tobytes() + zero.tobytes()
        inst = self._instances.get(key)
        if inst is None:
            inst = self._instances[key] = Instance(self._problem, fixed, zero, self._rows_of, self._opts,
                                                   self._fname, lambda: (self._lag[0], self._made("gx")),
                                                   chain=self._chain, warm_options=self.nlp.warm_options)
        return inst

    # solve ------------------------------------------------------------------------------------------
    def solve(self, params: Mapping[str, float] | None = None, *,
              bounds: Mapping[str, tuple[float, float]] | None = None,
              x0: Mapping[str, float] | Solution | None = None, warm: Solution | None = None,
              feas_tol: float = 1e-6, diagnose: bool = True, max_iter: int | None = None) -> Solution:
        """Solve with parameter values (SI), variable bounds (SI, ``(v, v)`` fixes a variable) and a start.

        ``x0`` may be a previous :class:`Solution` (warm start of the primal point) or a dict of SI values
        overriding the declared initial guesses; ``warm`` also passes its multipliers. ``diagnose`` False: an
        architecture's solver that explains a failure by a numeric check of the design (the series hybrid)
        skips it, for a caller that only needs the verdict (a speed sweep's feasibility edge). ``max_iter``:
        IPOPT's iteration limit of this solve where lower than the solver's own (a strategy role whose solves
        usually fail, :data:`hybridopt.solvers.robust.ROLE_MAX_ITER`); up to it, the same iterates.
        """
        self._made_solves.n = self.solves_made() + 1
        p = self.parameter_vector(params)
        side = self._p_side_values(p)
        st = self._setup(p, side, bounds or {})
        inst = st.inst
        xs = x0.x_scaled if isinstance(x0, Solution) else self._scaled(x0 or {})
        xs = np.minimum(np.maximum(xs, st.lbx), st.ubx)  # np.clip's wrapper costs several microseconds
        if self._starts is not None and not isinstance(x0, Solution):  # from the start as IPOPT gets it (clipped)
            xs = np.minimum(np.maximum(self._starts.completed(xs, p, x0 or {}), st.lbx), st.ubx)
        # a warm start reads no multiplier of an unknown this solve eliminates (not worked out if deferred)
        lam = (warm.lam_g, warm.lam_x_except(inst.eliminated)) if warm is not None else (None, None)
        t0 = time.perf_counter()
        # a Ctrl-C inside IPOPT: CasADi either turns it into a failed solve (hit) or, in a buffered call,
        # surfaces it as SystemError (translated)
        with interrupts.solving() as hit:
            xopt, lam_g, lam_x, f, gv, stats = inst.solve(xs, p, st, *lam, max_iter=max_iter)
        if hit:  # CasADi turned a Ctrl-C into a failed solve: stop the caller (a study) too
            raise KeyboardInterrupt
        wall = time.perf_counter() - t0
        self.last_call_s = inst.call_s  # IPOPT's call alone (what a benchmark of the Python overhead subtracts)
        with interrupts.translated():  # a Ctrl-C inside a CasADi call from C surfaces as SystemError
            sol = self._solution(xopt, p, lam_g, lam_x, f, gv, stats, wall, st, feas_tol, side)
        if st.conflicts:  # a value fixed or bounded outside the model's own limits: the answer is "infeasible"
            sol.violated = st.conflicts + sol.violated
            sol.status, sol.success = "infeasible", False
        return sol

    def solves_made(self) -> int:
        """The IPOPT solves this solver has run on the calling thread: a caller's count of its own solves is
        the difference over them (every one, whichever helper ran it: a failed walk's steps too)."""
        return getattr(self._made_solves, "n", 0)

    def explain(self, sol: Solution, bounds: Mapping[str, tuple[float, float]] | None = None) -> Solution:
        """A failed or infeasible solve with what this solver can say about it beyond IPOPT's residuals (an
        architecture's numeric check of the design, as in :meth:`solve` with ``diagnose``); here nothing."""
        return sol

    def _setup(self, p: np.ndarray, side: tuple[Any, ...], bounds: Mapping[str, tuple[float, float]]) -> Setup:
        """The bounds of a solve and what its IPOPT instance takes from them (:class:`Setup`), kept for the
        next solves with the same bounds and parameter-expression bound values (a study's points)."""
        try:
            key: tuple[Any, ...] | None = (side[0].tobytes(), *bounds.items())
            hash(key)
        except TypeError:  # a bound given as a list: not a key, worked out afresh
            key = None
        st = self._setups.get(key) if key is not None else None
        if st is None:
            lbx, ubx, conflicts = self._narrowed_bounds(p, bounds, side)
            inst = self._instance(lbx, ubx)
            st = Setup(lbx, ubx, conflicts, inst, self._lbg, self._ubg, self._sens_index(lbx == ubx))
            if key is not None:
                if len(self._setups) >= 64:  # a speed sweep's moving bounds: start afresh (one C call: safe
                    self._setups.clear()   # with a Dask worker's threads sharing this solver)
                self._setups[key] = st
        return st

    def _narrowed_bounds(self, p: np.ndarray, bounds: Mapping[str, tuple[float, float]],
                         side: tuple[Any, ...] | None = None
                         ) -> tuple[np.ndarray, np.ndarray, list[tuple[str, float]]]:
        """Scaled bounds with the caller's ``bounds`` (SI). A float bound declared in the NLP is a default that
        the caller's replaces (a problem may widen a design range); a bound that is a parameter expression is a
        model limit (Eq 81's stage ratios) that the caller's only narrows: a value fixed outside it is solved at
        the fixed value and reported as a violated bound (name, amount SI)."""
        lbx, ubx = self.parameter_bounds(p, side)
        conflicts = []
        # a Python loop: a problem passes a handful of bounds, for which numpy's per-call cost is the larger
        for k, (lo, hi) in bounds.items():
            i, sc, model_lb, model_ub = self._bound_info[k]
            lo_m = lbx[i] * sc if model_lb else -math.inf
            hi_m = ubx[i] * sc if model_ub else math.inf
            lo_n, hi_n = max(lo, lo_m), min(hi, hi_m)
            if lo_n > hi_n:
                amount = max(lo - hi_m, lo_m - hi)
                conflicts.append((f"bounds of {k} (model limits {lo_m:.6g} .. {hi_m:.6g} SI)", float(amount)))
                lo_n, hi_n = lo, hi
            lbx[i], ubx[i] = lo_n / sc, hi_n / sc
        return lbx, ubx, conflicts

    # Solution assembly: IPOPT's answer as a Solution ---------------------------------------------------------
    def _group_max(self, values: np.ndarray) -> np.ndarray:
        """Largest entry of ``values`` (>= 0, one per constraint row) per group; 0 for an empty group."""
        if self._groups_full and values.size:
            return np.maximum.reduceat(values, self._group_start)
        out = np.zeros(len(self._group_names))
        nonempty = self._group_size > 0
        if values.size and nonempty.any():
            out[nonempty] = np.maximum.reduceat(values, self._group_start[nonempty])
        return out

    def _solution(self, xopt: np.ndarray, p: np.ndarray, lam_g: np.ndarray, lam_x: np.ndarray, f: float,
                  gv: np.ndarray, stats: dict[str, Any], wall: float, st: Setup, feas_tol: float,
                  side: tuple[Any, ...]) -> Solution:
        """The Solution at IPOPT's answer (``f`` the scaled objective, ``gv`` every row, from the instance):
        vectorised checks and name -> value views of vectors; the active limits, outputs and sensitivities
        are worked out on their first read (a sweep that reads none of them pays for none)."""
        nlp = self.nlp
        lbx, ubx, fixed = st.lbx, st.ubx, st.fixed
        # the rows are scaled by their group's scale: the feasibility verdict is unit-free
        viol = np.maximum(self._lbg - gv, gv - self._ubg)

        def residuals() -> np.ndarray:  # each group's largest violation, SI (0 where met)
            return self._group_max(np.maximum(viol, 0.0)) * self._group_scale

        violated: list[tuple[str, float]] = []
        resid: np.ndarray | None = None
        if viol.size and viol.max() > feas_tol:
            rel = self._group_max(np.maximum(viol, 0.0))
            resid = rel * self._group_scale
            bad = np.flatnonzero(rel > feas_tol)
            violated = [(self._group_names[i], float(resid[i]))
                        for i in bad[np.argsort(-rel[bad], kind="stable")].tolist()]
        if not self._bounds_exact:  # IPOPT options that let it end outside the bounds (a caller's)
            xb_viol = np.maximum(lbx - xopt, xopt - ubx)
            if xb_viol.size and xb_viol.max() > feas_tol:
                violated += [(f"bounds of {self._var_names[i]}", float(xb_viol[i] * self._scales[i]))
                             for i in np.flatnonzero(xb_viol > feas_tol).tolist()]
        pb, jac, chk = side
        if chk.size:
            for (name, lo, hi), v in zip(self._check_lim, chk.tolist(), strict=True):
                if v < lo - feas_tol or v > hi + feas_tol:
                    violated.append((name, max(lo - v, v - hi)))
        ipopt_status = str(stats.get("return_status", "unknown"))
        ok = bool(stats.get("success", False)) and not violated
        if ok:
            status = "optimal" if ipopt_status == "Solve_Succeeded" else "acceptable"
        elif "Infeasible" in ipopt_status or violated:
            status = "infeasible"
        else:
            status = "failed"
        unit = (-1.0 if nlp.sense == "max" else 1.0) * nlp.objective_scale
        read: list[np.ndarray] = []  # (outputs, d(Lagrangian)/dp), evaluated once, on the first read of either

        def on_read() -> list[np.ndarray]:
            if not read:
                read.extend(a.copy() for a in self._on_read.call(xopt, p, lam_g))
            return read

        def sensitivities() -> np.ndarray:
            lx = sol.lam_x  # with the eliminated unknowns' multipliers worked out
            dl = self._sensitivities(on_read()[1], lx, lbx, ubx, fixed, pb, jac) * unit
            return np.concatenate([dl, -lx[fixed] * unit / self._scales[fixed]])

        sol = Solution(
            status=status, success=ok, objective=f * unit, objective_name=nlp.objective_name,
            objective_kind=nlp.objective_kind, sense=nlp.sense, iterations=int(stats.get("iter_count", -1)),
            wall_time=wall, values=Named(self._out_index, compute=lambda: on_read()[0]), kinds=self._kinds,
            parameters=Named(self._par_index, p), residuals=Named(self._group_index, resid, compute=residuals),
            violated=violated, active=Later(lambda: self._active(lam_g, lam_x, fixed, unit)),
            sensitivities=Named(st.sens_index, compute=sensitivities),
            x_scaled=xopt, lam_g=lam_g, lam_x=lam_x, branch=nlp.name, extra={"ipopt_status": ipopt_status})
        inst = st.inst
        if inst.eliminated.size:  # their multipliers: -d(Lagrangian)/dx, on the first read of lam_x
            sol.defer_lam_x(inst.eliminated, lambda: inst.eliminated_multipliers(xopt, p, lam_g))
        return sol

    def _active(self, lam_g: np.ndarray, lam_x: np.ndarray, fixed: np.ndarray, unit: float
                ) -> list[tuple[str, float]]:
        """The active limits (name, d(objective SI)/d(limit) in the limit's SI unit): per inequality group
        with a nonzero multiplier the row with the largest one, then each active bound of a free unknown."""
        active: list[tuple[str, float]] = []
        lam_abs = np.abs(lam_g)
        act = np.flatnonzero(self._group_ineq & (self._group_max(lam_abs) > 1e-8)).tolist()
        if act:
            mags = lam_abs.tolist()
            for gi in act:  # the row of the group with the largest multiplier
                lo = self._group_lo[gi]
                k = max(range(lo, lo + self._group_n[gi]), key=mags.__getitem__)
                active.append((self._group_names[gi], float(-lam_g[k] * unit / self._group_scale[gi])))
        dobj = -lam_x * unit / self._scales
        active += [(f"{'upper' if lam_x[i] > 0 else 'lower'} bound of {self._var_names[i]}", float(dobj[i]))
                   for i in np.flatnonzero(~fixed & (np.abs(lam_x) > 1e-8)).tolist()]
        return active

    def _sensitivities(self, dl: np.ndarray, lam_x: np.ndarray, lbx: np.ndarray, ubx: np.ndarray,
                       fixed: np.ndarray, pb: np.ndarray, jac: np.ndarray) -> np.ndarray:
        """d(scaled signed objective)/d(parameter): the envelope theorem (``dl``, the Lagrangian's gradient),
        plus ``-lam_x dB/dp`` for each active bound that is the model's own parameter expression (not a
        caller's narrower or fixing bound)."""
        rows = self._pb_rows
        lx = lam_x[rows]
        if not lx.any():
            return dl
        model = pb / self._scales[rows]
        up = self._pb_upper
        eff = np.where(up, ubx[rows], lbx[rows])
        own = ~fixed[rows] & (np.abs(eff - model) <= 1e-12 * np.maximum(1.0, np.abs(model)))
        use = own & np.where(up, lx > 0, lx < 0)
        if use.any():
            dl = dl - (lx[use] / self._scales[rows[use]]) @ jac[use]
        return dl

    def _sens_index(self, fixed: np.ndarray) -> dict[str, int]:
        """Names of the sensitivity vector: the parameters, then the fixed unknowns (``-lam_x``)."""
        key = fixed.tobytes()
        idx = self._sens_names.get(key)
        if idx is None:
            n = len(self._par_names)
            idx = {**self._par_index,
                   **{self._var_names[i]: n + k for k, i in enumerate(np.flatnonzero(fixed).tolist())}}
            self._sens_names[key] = idx
        return idx
