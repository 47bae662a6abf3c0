"""The derivatives of a mission's NLP by the chain rule through its segment start masses ("hubs").

Why: in a mission's default (running-sum) formulation every node of segment k is flown at the take-off mass
less every burn before it, so every row of segment k depends on the burns 1..k. CasADi's own Jacobian and
Hessian of such an NLP colour those dense columns one by one (one symbolic sweep of the whole graph each): most
of a 12-segment mission's build. Here the mission flies each point at a placeholder symbol mu_j (its hub)
whose definition h_j(x, p) is the running sum; the NLP IPOPT solves is the one with mu = h substituted
(:func:`resolve`: the very expressions of the direct build, ``tests/test_nlp_chain.py``). Its derivatives are
those of the staged functions G(x, mu), L(x, mu), whose rows depend on their own segment's unknowns and hub
only (sparse, few colours), composed with dmu/dx:

    dg/dx = G_x + G_mu h_x
    d2L/dx2 = L_xx + L_xmu h_x + h_x' L_mux + h_x' L_mumu h_x + sum_j (dL/dmu_j) d2h_j/dx2

(the last term vanishes where h is affine in x, as a running sum of burns is) and then mu = h(x, p)
substituted. They are handed to ``casadi.nlpsol`` as its ``jac_g`` and ``hess_lag`` functions (same inputs,
outputs and upper-triangular Hessian as CasADi's own; the values equal to rounding,
``tests/test_nlp_chain.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np


class Hubs:
    """The placeholder masses of a mission under construction: :meth:`at` stands a symbol in for a mass
    expression (``enabled`` False: the mass itself, e.g. the staged formulation, whose start masses are
    unknowns already)."""

    def __init__(self, enabled: bool = True) -> None:
        self.enabled = enabled
        self.symbols: list[ca.SX] = []
        self.values: list[ca.SX] = []

    def at(self, mass: Any) -> Any:
        """The symbol a point is flown at in place of ``mass`` [kg] (an expression of the unknowns)."""
        if not self.enabled or not isinstance(mass, ca.SX) or mass.is_constant():
            return mass
        mu = ca.SX.sym(f"mass_hub_{len(self.symbols)}")
        self.symbols.append(mu)
        self.values.append(mass)
        return mu


@dataclass(frozen=True)
class Chain:
    """The staged NLP of a resolved one: hubs ``mu`` with definitions ``h`` (x, p), the objective and the
    constraint groups as functions of (x, mu, p), in the NLP's group order."""

    mu: ca.SX
    h: ca.SX
    objective: Any
    g: list[ca.SX]


def resolve(nlp: Any, hubs: Hubs) -> None:
    """Substitute the hubs' definitions into the NLP's rows, objective and outputs (in place), keeping the
    staged rows and objective as ``nlp.chain`` for the derivatives. One ``casadi.substitute`` call."""
    if not hubs.symbols:
        return
    mu, h = ca.vertcat(*hubs.symbols), ca.vertcat(*hubs.values)
    names = [n for n, o in nlp.outputs.items() if isinstance(o[0], ca.SX)]
    objective = nlp.objective if isinstance(nlp.objective, ca.SX) else ca.SX(nlp.objective)
    staged = [*nlp._g, objective, *(nlp.outputs[n][0] for n in names)]
    done = ca.substitute(staged, [mu], [h])
    n_g = len(nlp._g)
    nlp.chain = Chain(mu, h, objective, list(nlp._g))
    nlp._g = done[:n_g]
    nlp.objective = done[n_g]
    for n, e in zip(names, done[n_g + 1:], strict=True):
        _, kind, doc = nlp.outputs[n]
        nlp.outputs[n] = (e, kind, doc)
        nlp._expr[n] = e


def derivatives(chain: Chain, f_scale: float, x: ca.SX, p: ca.SX, zero: ca.SX | None, rows: list[int] | None,
                g: ca.SX) -> dict[str, ca.Function]:
    """nlpsol's ``jac_g`` and ``hess_lag`` of one IPOPT instance by the chain rule through the hubs.

    Parameters
    ----------
    chain : Chain
        The staged NLP (:func:`resolve`).
    f_scale : float
        The posed objective is ``f_scale`` times the chain's (sign and scale of the solver's objective).
    x, p : casadi.SX
        The instance's unknowns (symbols of the solver's scaled unknowns) and parameters.
    zero : casadi.SX or None
        Unknowns this instance fixes at exactly 0 (substituted as the constant 0).
    rows : list of int or None
        The posed rows (None: all).
    g : casadi.SX
        The instance's posed rows (the resolved expressions): ``jac_g``'s first output.

    Returns
    -------
    dict
        ``{"jac_g": (x, p) -> (g, dg/dx), "hess_lag": (x, p, lam_f, lam_g) -> triu(d2(lam_f f + lam_g' g)/dx2)}``,
        the signatures and sparsity of CasADi's own ``nlp_jac_g`` / ``nlp_hess_l``. Each evaluates the hubs
        h(x, p) once and calls an SX function of (x, mu, p): substituting h into the derivatives' graphs
        would cost as much as the derivatives.
    """
    g_s = ca.vertcat(*chain.g) if chain.g else ca.SX(0, 1)
    f_s, h = f_scale * chain.objective, chain.h
    if zero is not None:
        f_s, g_s, h = ca.substitute([f_s, g_s, h], [zero], [ca.DM.zeros(zero.shape[0])])
    if rows is not None:
        g_s = g_s[rows] if rows else ca.SX(0, 1)
    mu, nx = chain.mu, x.shape[0]
    z = ca.vertcat(x, mu)
    hx = ca.jacobian(h, x)  # dmu/dx: the running sums' coefficients
    jac = _jacobian(g_s, z)
    jac = jac[:, :nx] + ca.mtimes(jac[:, nx:], hx)
    lam_f, lam_g = ca.SX.sym("lam_f"), ca.SX.sym("lam_g", g_s.shape[0])
    hz, lz = ca.hessian(lam_f * f_s + ca.dot(lam_g, g_s), z)
    hxm = ca.mtimes(hz[:nx, nx:], hx)
    hess = hz[:nx, :nx] + hxm + hxm.T + ca.mtimes(ca.mtimes(hx.T, hz[nx:, nx:]), hx)
    w = ca.SX.sym("w", mu.shape[0])
    curv = ca.hessian(ca.dot(w, h), x)[0]  # zero where every hub is affine in x
    if curv.nnz():
        hess = hess + ca.substitute(curv, w, lz[nx:])
    hubs = ca.Function("hubs", [x, p], [h])
    staged_jac = ca.Function("staged_jac_g", [x, mu, p], [jac])
    staged_hess = ca.Function("staged_hess_l", [x, mu, p, lam_f, lam_g], [ca.triu(hess)])
    X, P = ca.MX.sym("x", x.shape[0]), ca.MX.sym("p", p.shape[0])
    LF, LG = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", g_s.shape[0])
    MU = hubs(X, P)
    return {"jac_g": ca.Function("nlp_jac_g", [X, P], [ca.Function("g", [x, p], [g])(X, P), staged_jac(X, MU, P)],
                                 ["x", "p"], ["g", "jac_g_x"]),
            "hess_lag": ca.Function("nlp_hess_l", [X, P, LF, LG], [staged_hess(X, MU, P, LF, LG)],
                                    ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])}


def _jacobian(g: ca.SX, z: ca.SX) -> ca.SX:
    """dg/dz with the rows that depend on many unknowns (a mission's charge or fuel sum over every node)
    taken by reverse mode on their own: CasADi colours one Jacobian either by columns (forward: at least as
    many sweeps as the densest row has unknowns) or by rows, and one such row would set the forward colours
    of all (51 instead of 12 sweeps of the graph, 12-segment hybrid)."""
    sp = ca.jacobian_sparsity(g, z)
    degree = np.diff(np.array(sp.T.colind()))
    if degree.size < 2:
        return ca.jacobian(g, z)
    cut = max(int(1.5 * np.percentile(degree, 90)), 8)  # 12-segment hybrid: 2 rows (charge, fuel), 11 colours
    dense = np.flatnonzero(degree > cut)
    if not dense.size:
        return ca.jacobian(g, z)
    sparse = np.flatnonzero(degree <= cut)
    order = np.argsort(np.concatenate([sparse, dense]))  # back to the rows' own order
    stacked = ca.vertcat(ca.jacobian(g[sparse.tolist()], z), ca.jacobian(g[dense.tolist()], z))
    return stacked[order.tolist(), :]
