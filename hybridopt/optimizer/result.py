"""How a :class:`hybridopt.optimizer.nlp.Solver` turns IPOPT's answer into a :class:`Solution` (a mixin of the solver):
the verdict at once (rows, objective, violations, active limits: vectorised, one buffered evaluation), the
outputs and sensitivities on their first read (:class:`hybridopt.optimizer.solution.Named`).

Sensitivities: at a local optimum the derivative of the optimal objective with respect to a parameter is the
partial derivative of the Lagrangian f + lam_g' g (envelope theorem); for an unknown fixed by equal bounds it
is -lam_x; an active bound that is the model's own parameter expression adds -lam_x dB/dp.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from hybridopt.optimizer.ipopt import Setup
from hybridopt.optimizer.solution import Later, Named, Solution


class SolutionAssembly:
    """The Solution-building part of :class:`hybridopt.optimizer.nlp.Solver` (its attributes are the solver's)."""

    _on_read: Any
    _par_names: list[str]
    _var_names: list[str]
    _par_index: dict[str, int]
    _group_index: dict[str, int]
    _out_index: dict[str, int]
    _sens_names: dict[bytes, dict[str, int]]
    _group_names: list[str]
    _group_scale: np.ndarray
    _group_ineq: np.ndarray
    _group_start: np.ndarray
    _group_size: np.ndarray
    _groups_full: bool
    _group_lo: list[int]
    _group_n: list[int]
    _kinds: dict[str, str]
    _lbg: np.ndarray
    _ubg: np.ndarray
    _scales: np.ndarray
    _pb_rows: np.ndarray
    _pb_upper: np.ndarray
    _check_lim: list[tuple[str, float, float]]
    _bounds_exact: bool
    nlp: Any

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
