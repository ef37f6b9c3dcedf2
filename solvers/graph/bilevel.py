"""The informed static adversary on any graph, as one MILP (a bilevel program made single-level).

**The game.**  Agents N, edges E, b_i = 1 for x.  A placement S = (S_x, S_y), disjoint,
|S_x| + |S_y| ≤ B, gives the potential φ(b;S) = Σ_E w(b_i, b_j) + Σ_{S_x}(1+α)b_i +
Σ_{S_y}(1 − b_i), w = 1+α (x–x), 1 (y–y), 0; the stochastically stable states are the
maximizers.  The adversary minimizes the half-welfare Σ_E w(a) of a maximizer a
(`ties="adversary"`: any maximizer, the least-welfare one counts) or of the unique
maximizer (`ties="strict"`).

**Single level.**  For fixed S, max_b φ(b;S) is a minimum cut (supermodular pairwise
terms), so its LP relaxation — max Σ_e (1+α)f_e + g_e + Σ_i c_i b_i + Σ_{S_y} 1 with
f_e ≤ b_i, b_j, g_e ≤ 1 − b_i, 1 − b_j, 0 ≤ b ≤ 1, c_i = (1+α)s^x_i − s^y_i — is integral.
Its dual, with u_{e,i} + u_{e,j} = 1+α and v_{e,i} + v_{e,j} = 1 for each edge (u, v ≥ 0;
equality loses nothing), is

    min |E| + Σ_i s^y_i + Σ_i r_i,   r_i ≥ max(0, ρ_i),  ρ_i = c_i + Σ_{e∋i}(u_{e,i} − v_{e,i}),

and S enters it only in ρ, linearly.  Hence "a maximizes φ(·;S)" ⇔ φ(a;S) ≥ that
objective for some dual-feasible (u, v, r) (weak duality gives ≤, integrality equality).
Without loss of generality S_x sits on x-agents and S_y on y-agents (an adversary on an
agent of the other action leaves φ(a) alone and only raises competitors), so s^x_i ≤ a_i,
s^y_i ≤ 1 − a_i and φ(a;S) = Σ_E w(a) + (1+α)Σs^x + Σs^y is linear once the products
X_e = a_i a_j are linearized (X_e ≤ a_i, a_j; X_e ≥ a_i + a_j − 1; exact for binaries):
Σ_E w(a) = Σ_e [(2+α)X_e + 1 − a_i − a_j].  No big-M is needed.

**Strict.**  a is the unique maximizer iff for every agent k the maximum of φ over b with
b_k = 1 − a_k is below φ(a), i.e. at most φ(a) − 1/q (values are multiples of 1/q).  Fixing
b_k changes the dual only in agent k's term: forced to 1, k contributes ρ_k (free sign);
forced to 0, it contributes 0.  With a_k a variable that is c_k ≥ ρ_k − M_k a_k,
c_k ≥ −M_k(1 − a_k) (M_k = (1+α)(deg_k + 1) + 1 bounds |ρ_k| at the leader's choice), one
dual system per agent.

**Valid inequalities.**  No agent gains by flipping: for a_i = 1, (1+α)·#x-neighbours +
(1+α)s^x_i ≥ #y-neighbours; for a_i = 0, #y-neighbours + s^y_i ≥ (1+α)·#x-neighbours
(strict: with 1/q to spare).  Implied by the dual rows, they tighten the relaxation.

**Symmetry.**  On a vertex-transitive graph any attack that leaves some agent at y can be
moved so that agent 0 plays y: a_0 = 0 is fixed and all-x (η = 1) is compared apart.

Everything is scaled by q (α = p/q) to integer coefficients; the objective is integral, so
HiGHS's absolute gap ½ proves the exact optimum, and the attack found is re-validated by a
minimum cut (:mod:`solvers.graph.mincut`) before it is reported.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from .graphs import Graph

__all__ = ["BilevelModel", "build_model"]


class _Builder:
    """Columns and rows of a MILP, gathered as arrays and handed to HiGHS at once."""

    def __init__(self):
        self.lb, self.ub, self.cost, self.integer = [], [], [], []
        self.size = 0
        self.rows: list[tuple[np.ndarray, np.ndarray, float, float]] = []

    def add_vars(self, count: int, lb: float, ub: float, *, integer: bool = False) -> np.ndarray:
        idx = np.arange(self.size, self.size + count)
        self.size += count
        self.lb.append(np.full(count, lb, dtype=float))
        self.ub.append(np.full(count, ub, dtype=float))
        self.cost.append(np.zeros(count))
        self.integer.append(np.full(count, integer))
        return idx

    def add_row(self, idx, coef, lo: float, hi: float) -> None:
        self.rows.append((np.asarray(idx, dtype=np.int64), np.asarray(coef, dtype=float), lo, hi))

    def arrays(self):
        return (np.concatenate(self.lb), np.concatenate(self.ub), np.concatenate(self.cost),
                np.concatenate(self.integer))


@dataclass
class BilevelModel:
    """The MILP and where its variables are."""

    builder: _Builder
    z: np.ndarray
    sx: np.ndarray
    sy: np.ndarray
    x_edge: np.ndarray
    fixed_y: int | None  # agent fixed at y by symmetry, if any


def _dual_system(b: _Builder, graph: Graph, q: int, p: int, sx, sy, skip: int | None):
    """Variables (u, v, r) of one dual system and the index lists of its ρ_i expressions:
    ρ_i = (q+p)s^x_i − q s^y_i + Σ_{e0=i}(u_e − v_e) + Σ_{e1=i}(p − u_e + v_e) (scaled)."""
    m, n = graph.m, graph.n
    u = b.add_vars(m, 0.0, float(q + p))
    v = b.add_vars(m, 0.0, float(q))
    e0, e1 = graph.edges[:, 0], graph.edges[:, 1]
    terms = [[[sx[i], sy[i]], [float(q + p), float(-q)], 0.0] for i in range(n)]
    for e in range(m):
        i, j = int(e0[e]), int(e1[e])
        terms[i][0] += [u[e], v[e]]
        terms[i][1] += [1.0, -1.0]
        terms[j][0] += [u[e], v[e]]
        terms[j][1] += [-1.0, 1.0]
        terms[j][2] += p
    return u, v, terms


def build_model(graph: Graph, alpha: Fraction, budget: int, ties: str, *, vertex_transitive: bool = False,
                flip_cuts: bool = True) -> BilevelModel:
    """The single-level MILP of the module docstring (scaled by q)."""
    p, q = alpha.numerator, alpha.denominator
    n, m = graph.n, graph.m
    strict = 1 if ties == "strict" else 0
    b = _Builder()
    z = b.add_vars(n, 0.0, 1.0, integer=True)
    sx = b.add_vars(n, 0.0, 1.0, integer=True)
    sy = b.add_vars(n, 0.0, 1.0, integer=True)
    X = b.add_vars(m, 0.0, 1.0)
    e0, e1 = graph.edges[:, 0], graph.edges[:, 1]
    cost = np.zeros(b.size)
    cost[X] = 2 * q + p
    np.add.at(cost, z[e0], -q)
    np.add.at(cost, z[e1], -q)
    for e in range(m):
        b.add_row([X[e], z[e0[e]]], [1, -1], -np.inf, 0)
        b.add_row([X[e], z[e1[e]]], [1, -1], -np.inf, 0)
        b.add_row([X[e], z[e0[e]], z[e1[e]]], [1, -1, -1], -1, np.inf)
    for i in range(n):
        b.add_row([sx[i], z[i]], [1, -1], -np.inf, 0)
        b.add_row([sy[i], z[i]], [1, 1], -np.inf, 1)
    b.add_row(np.concatenate([sx, sy]), np.ones(2 * n), -np.inf, budget)
    # q·(φ(a;S) − |E| − Σ s^y) = Σ_e [(2q+p)X_e − q a_i − q a_j] + (q+p)Σ s^x: the left side of
    # every optimality row
    phi_idx = np.concatenate([X, z, sx])
    phi_coef = np.concatenate([np.full(m, 2.0 * q + p), -q * graph.degrees.astype(float), np.full(n, float(q + p))])
    if strict:
        _strict_rows(b, graph, p, q, z, sx, sy, phi_idx, phi_coef)
    else:
        _max_rows(b, graph, p, q, sx, sy, phi_idx, phi_coef)
    if flip_cuts:
        _flip_rows(b, graph, p, q, z, sx, sy, strict)
    fixed = None
    if vertex_transitive:
        fixed = 0
        b.ub[0][0] = 0.0  # a_0 = 0 (z is the first block)
    b.cost_vector = np.concatenate([cost, np.zeros(b.size - cost.size)])
    return BilevelModel(b, z, sx, sy, X, fixed)


def _max_rows(b, graph, p, q, sx, sy, phi_idx, phi_coef):
    """One dual system: a maximizes φ."""
    u, v, terms = _dual_system(b, graph, q, p, sx, sy, None)
    r = b.add_vars(graph.n, 0.0, np.inf)
    for i, (idx, coef, const) in enumerate(terms):  # r_i − ρ_i ≥ 0
        b.add_row([r[i]] + idx, [1.0] + [-c for c in coef], const, np.inf)
    b.add_row(np.concatenate([phi_idx, r]), np.concatenate([phi_coef, -np.ones(graph.n)]), 0.0, np.inf)


def _strict_rows(b, graph, p, q, z, sx, sy, phi_idx, phi_coef):
    """One dual system per agent k with b_k forced to 1 − a_k: its maximum ≤ φ(a) − 1/q."""
    n = graph.n
    for k in range(n):
        u, v, terms = _dual_system(b, graph, q, p, sx, sy, k)
        r = b.add_vars(n, 0.0, np.inf)
        big = float((q + p) * (graph.degrees[k] + 1) + q + 1)
        c = b.add_vars(1, -big, np.inf)[0]
        for i, (idx, coef, const) in enumerate(terms):
            if i == k:  # c_k − ρ_k + M a_k ≥ 0 and c_k − M a_k ≥ −M
                b.add_row([c, z[k]] + idx, [1.0, big] + [-x for x in coef], const, np.inf)
                b.add_row([c, z[k]], [1.0, -big], -big, np.inf)
            else:
                b.add_row([r[i]] + idx, [1.0] + [-x for x in coef], const, np.inf)
        others = np.array([r[i] for i in range(n) if i != k], dtype=np.int64)
        b.add_row(np.concatenate([phi_idx, others, [c]]),
                  np.concatenate([phi_coef, -np.ones(others.size), [-1.0]]), 1.0, np.inf)


def _flip_rows(b, graph, p, q, z, sx, sy, strict):
    """No single agent gains by flipping (strict: by at least 1/q)."""
    indptr, nbrs = graph.csr
    for i in range(graph.n):
        nb = nbrs[indptr[i]:indptr[i + 1]]
        deg = nb.size
        # a_i = 1: Σ_j [q − (2q+p) a_j] − (q+p)s^x_i ≤ −strict, relaxed by M(1 − a_i)
        big = float(q * deg + 1)
        b.add_row(np.concatenate([z[nb], [sx[i], z[i]]]), np.concatenate([np.full(deg, -(2.0 * q + p)),
                  [-(q + p), big]]), -np.inf, big - q * deg - strict)
        # a_i = 0: Σ_j [(2q+p) a_j − q] − q s^y_i ≤ −strict, relaxed by M a_i
        big = float((q + p) * deg + 1)
        b.add_row(np.concatenate([z[nb], [sy[i], z[i]]]), np.concatenate([np.full(deg, 2.0 * q + p),
                  [-float(q), -big]]), -np.inf, q * deg - strict)
