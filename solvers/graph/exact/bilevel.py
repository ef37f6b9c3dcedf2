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

**Strict.**  a is the unique maximizer of φ(·;S) iff it maximizes the perturbed potential
ψ(b;S) = φ(b;S) + ε·d(b, a), d the Hamming distance, ε = 1/(q(n+1)).  (Unique ⇒ φ(b) ≤
φ(a) − 1/q for b ≠ a, since φ takes values in (1/q)ℤ, and ε·d ≤ εn < 1/q; conversely ψ(b)
≤ ψ(a) = φ(a) with d(b, a) ≥ 1 gives φ(b) < φ(a).)  The perturbation is a unary term,
ε·(b_i(1 − a_i) + (1 − b_i)a_i), so ψ is still a min-cut and the same duality applies with
c_i + ε(1 − 2a_i) for c_i and ε·Σa_i added to the constant — linear in the leader's a.
One dual system serves both conventions; everything is scaled by q(n+1).

**Valid inequalities.**  No agent gains by flipping: for a_i = 1, (1+α)·#x-neighbours +
(1+α)s^x_i ≥ #y-neighbours; for a_i = 0, #y-neighbours + s^y_i ≥ (1+α)·#x-neighbours
(strict: with 1/q to spare).  Implied by the dual rows, they tighten the relaxation; so do
their roundings to integers and the same for connected groups of agents flipping together
(:mod:`solvers.graph.exact.set_rows`: on a ring, a y-run of length L needs ⌈α(L−1) + 2(1+α)⌉
y-adversaries).

**Symmetry.**  On a connected vertex-transitive graph a profile with both actions has a
y-agent next to an x-agent, and an automorphism moves it to agent 0: a_0 = 0 with an
x-neighbour is fixed, and the two uniform profiles are solved apart (all-x: η = 1; all-y:
the same MILP with every a_i = 0).

Everything is scaled by q (α = p/q) to integer coefficients; the objective is integral (the
X_e are declared integer so that HiGHS knows it and prunes at the rounded-up bound), so
HiGHS's absolute gap ½ proves the exact optimum, and the attack found is re-validated by a
minimum cut (:mod:`solvers.graph.validate.mincut`) before it is reported.

**Weights.**  A weighted edge multiplies its payoffs, its linearized welfare and its dual
pair's bounds by w_e = r_e/s; adversaries keep 1+α and 1.  Everything is scaled by q·s.
The rounded and group flip rows count neighbours and are left out on a weighted graph (the
single-agent flip rows stay, with weighted sums); so is symmetry.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from .set_rows import add_set_rows

__all__ = ["BilevelModel", "build_model"]


class _Builder:
    """Columns and rows of a MILP, gathered as arrays and handed to HiGHS at once."""

    def __init__(self) -> None:
        self.lb: list[np.ndarray] = []
        self.ub: list[np.ndarray] = []
        self.cost: list[np.ndarray] = []
        self.integer: list[np.ndarray] = []
        self.size = 0
        self.rows: list[tuple[np.ndarray, np.ndarray, float, float]] = []
        self.cost_vector = np.zeros(0)  # the objective, set once the columns are all added

    def add_vars(self, count: int, lb: float, ub: float, *, integer: bool = False) -> np.ndarray:
        idx = np.arange(self.size, self.size + count)
        self.size += count
        self.lb.append(np.full(count, lb, dtype=float))
        self.ub.append(np.full(count, ub, dtype=float))
        self.cost.append(np.zeros(count))
        self.integer.append(np.full(count, integer))
        return idx

    def add_row(self, idx, coef, lo: float, hi: float) -> None:
        """lo ≤ Σ coef·x[idx] ≤ hi; a variable named twice has its coefficients summed."""
        idx, coef = np.asarray(idx, dtype=np.int64), np.asarray(coef, dtype=float)
        if np.unique(idx).size != idx.size:
            idx, inverse = np.unique(idx, return_inverse=True)
            coef = np.bincount(inverse, weights=coef)
        self.rows.append((idx, coef, lo, hi))

    def arrays(self):
        return (
            np.concatenate(self.lb),
            np.concatenate(self.ub),
            np.concatenate(self.cost),
            np.concatenate(self.integer),
        )


@dataclass
class BilevelModel:
    """The MILP and where its variables are."""

    builder: _Builder
    z: np.ndarray
    sx: np.ndarray
    sy: np.ndarray
    x_edge: np.ndarray
    fixed_y: int | None  # agent fixed at y by symmetry, if any
    dual_rows: np.ndarray  # the row r_i − ρ_i ≥ ε of each agent (in ``builder.rows``)
    phi_row: int  # the optimality row ψ(a;S) ≥ the dual objective
    budget_row: int
    dual_scale: int  # f: the dual system is scaled by f·q·s (f = n + 1 for strict, else 1)
    offset: float = 0.0  # a constant added to the objective

    def placement(self, col: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(s^x, s^y) of a solution vector."""
        return col[self.sx], col[self.sy]


def build_model(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    ties: str,
    *,
    vertex_transitive: bool = False,
    flip_cuts: bool = True,
    rounded_cuts: bool = True,
    set_rows: bool = True,
    profile: str = "mixed",
    protected: np.ndarray | None = None,
    deadline: float | None = None,
    open_agents: np.ndarray | None = None,
    integer_products: bool = True,
) -> BilevelModel:
    """The single-level MILP of the module docstring; ``profile="all-y"`` fixes every a_i = 0;
    ``protected`` (a 0/1 vector) forbids adversaries there (s^x_i = s^y_i = 0); past
    ``deadline`` (``time.perf_counter()``) the optional group flip rows stop being added.
    ``open_agents`` (a 0/1 vector) marks agents whose potential gets terms from outside this
    graph (:mod:`solvers.graph.exact.fold`): they get no flip rows, which count only the
    edges here.  ``integer_products`` declares the X_e integer (binary products, so nothing
    is lost): every column with a cost is then integer, and HiGHS, seeing the objective
    integral, prunes at the rounded-up bound (the plain baseline leaves them continuous)."""
    p, q = alpha.numerator, alpha.denominator
    n, m = graph.n, graph.m
    r, s = graph.edge_weights.astype(float), graph.weight_scale
    strict = 1 if ties == "strict" else 0
    b = _Builder()
    z = b.add_vars(n, 0.0, 1.0, integer=True)
    sx = b.add_vars(n, 0.0, 1.0, integer=True)
    sy = b.add_vars(n, 0.0, 1.0, integer=True)
    X = b.add_vars(m, 0.0, 1.0, integer=integer_products)
    e0, e1 = graph.edges[:, 0], graph.edges[:, 1]
    cost = np.zeros(b.size)
    cost[X] = (2 * q + p) * r
    np.add.at(cost, z[e0], -q * r)
    np.add.at(cost, z[e1], -q * r)
    for e in range(m):
        b.add_row([X[e], z[e0[e]]], [1, -1], -np.inf, 0)
        b.add_row([X[e], z[e1[e]]], [1, -1], -np.inf, 0)
        b.add_row([X[e], z[e0[e]], z[e1[e]]], [1, -1, -1], -1, np.inf)
    for i in range(n):
        b.add_row([sx[i], z[i]], [1, -1], -np.inf, 0)
        b.add_row([sy[i], z[i]], [1, 1], -np.inf, 1)
    budget_row = len(b.rows)
    b.add_row(np.concatenate([sx, sy]), np.ones(2 * n), -np.inf, budget)
    # q·s·(φ(a;S) − Σ_E w_e − Σ s^y) = Σ_e r_e[(2q+p)X_e − q a_i − q a_j] + (q+p)s·Σ s^x
    phi_idx = np.concatenate([X, z, sx])
    phi_coef = np.concatenate(
        [(2.0 * q + p) * r, -q * graph.weighted_degrees.astype(float), np.full(n, float((q + p) * s))]
    )
    scale = q * (n + 1) if strict else q
    dual_rows, phi_row = _dual_rows(b, graph, scale, p, q, z, sx, sy, phi_idx, phi_coef, 1 if strict else 0)
    closed = np.ones(n, dtype=bool) if open_agents is None else ~np.asarray(open_agents, dtype=bool)
    if flip_cuts:
        _flip_rows(b, graph, p, q, z, sx, sy, strict, closed)
        if rounded_cuts and not graph.weighted:
            _rounded_flip_rows(b, graph, alpha, z, sx, sy, strict, closed)
            if set_rows:
                add_set_rows(b, graph, alpha, z, sx, sy, bool(strict), max_sets=max_set_rows(graph), deadline=deadline)
    fixed = None
    if profile == "all-y":
        b.ub[0][:] = 0.0
    elif vertex_transitive:  # a mixed profile moved so that agent 0 is a y next to an x
        fixed = 0
        b.ub[0][0] = 0.0  # a_0 = 0 (z is the first block)
        indptr, nbrs = graph.csr
        nb = nbrs[indptr[0] : indptr[1]]
        if nb.size == 2 and graph.m == graph.n:  # a cycle: a reflection through 0 swaps its neighbours
            b.lb[0][nb[0]] = 1.0
        else:
            b.add_row(z[nb], np.ones(nb.size), 1.0, np.inf)
    if protected is not None:
        for block in (1, 2):  # the s^x and s^y blocks
            b.ub[block][np.asarray(protected, dtype=bool)] = 0.0
    b.cost_vector = np.concatenate([cost, np.zeros(b.size - cost.size)])
    return BilevelModel(b, z, sx, sy, X, fixed, dual_rows, phi_row, budget_row, scale // q)


def max_set_rows(graph: Graph) -> int:
    """How many connected sets get group flip rows (:mod:`solvers.graph.exact.set_rows`)."""
    return min(30 * graph.n, 20_000)


def _dual_rows(b: _Builder, graph: Graph, scale: int, p: int, q: int, z, sx, sy, phi_idx, phi_coef, eps: int):
    """The dual system of max_b ψ(b;S) and the optimality row ψ(a;S) ≥ its objective.

    Scaled by ``scale``·s (q, or q(n+1) for strict where ``eps`` = 1 is ε·q(n+1)·s; s the
    weights' scale): u_e = u_{e,i} ∈ [0, (1+α)w_e], v_e = v_{e,i} ∈ [0, w_e] (the j-ends take
    the rest), r_i ≥ 0, r_i ≥ ρ_i = (1+α)s^x_i − s^y_i + ε(1 − 2a_i) + Σ_{e0=i}(u_e − v_e)
    + Σ_{e1=i}(α·w_e − u_e + v_e)."""
    m, n = graph.m, graph.n
    f = scale // q
    r, s = graph.edge_weights, graph.weight_scale
    u = b.add_vars(m, 0.0, 1.0)
    v = b.add_vars(m, 0.0, 1.0)
    b.ub[-2][:] = f * (q + p) * r
    b.ub[-1][:] = f * q * r
    rr = b.add_vars(n, 0.0, np.inf)
    e0, e1 = graph.edges[:, 0], graph.edges[:, 1]
    rows: list[list] = [
        [
            [rr[i], sx[i], sy[i]] + ([z[i]] if eps else []),
            [1.0, -float(f * (q + p) * s), float(f * q * s)] + ([2.0 * eps] if eps else []),
            float(eps),
        ]
        for i in range(n)
    ]
    for e in range(m):
        i, j = int(e0[e]), int(e1[e])
        rows[i][0] += [u[e], v[e]]
        rows[i][1] += [-1.0, 1.0]
        rows[j][0] += [u[e], v[e]]
        rows[j][1] += [1.0, -1.0]
        rows[j][2] += f * p * int(r[e])
    first = len(b.rows)
    for idx, coef, const in rows:  # r_i − ρ_i ≥ 0, constants moved right
        b.add_row(idx, coef, const, np.inf)
    # ψ(a) − Σ_E w_e − Σ s^y ≥ Σ r_i + ε Σ a_i
    idx = np.concatenate([phi_idx, rr, z]) if eps else np.concatenate([phi_idx, rr])
    coef = np.concatenate([f * phi_coef, -np.ones(n)] + ([np.full(n, -float(eps))] if eps else []))
    b.add_row(idx, coef, 0.0, np.inf)
    return np.arange(first, first + n), len(b.rows) - 1


def _flip_rows(b, graph, p, q, z, sx, sy, strict, closed):
    """No single agent gains by flipping (strict: by at least one lattice step); for the
    ``closed`` agents only."""
    indptr, nbrs = graph.csr
    w = graph.csr_weights
    s = graph.weight_scale
    for i in np.flatnonzero(closed).tolist():
        nb = nbrs[indptr[i] : indptr[i + 1]]
        r = w[indptr[i] : indptr[i + 1]].astype(float)
        total = float(r.sum())
        # a_i = 1: Σ_j r_ij[q − (2q+p) a_j] − (q+p)s·s^x_i ≤ −strict, relaxed by M(1 − a_i)
        big = q * total + 1
        b.add_row(
            np.concatenate([z[nb], [sx[i], z[i]]]),
            np.concatenate([-(2.0 * q + p) * r, [-float((q + p) * s), big]]),
            -np.inf,
            big - q * total - strict,
        )
        # a_i = 0: Σ_j r_ij[(2q+p) a_j − q] − q s·s^y_i ≤ −strict, relaxed by M a_i
        big = (q + p) * total + 1
        b.add_row(
            np.concatenate([z[nb], [sy[i], z[i]]]),
            np.concatenate([(2.0 * q + p) * r, [-float(q * s), -big]]),
            -np.inf,
            q * total - strict,
        )


def _largest(ok, d: int) -> int:
    """The largest k in 0..d with ok(k), or −1."""
    return max((k for k in range(d + 1) if ok(k)), default=-1)


def _rounded_flip_rows(b, graph, alpha, z, sx, sy, strict, closed):
    """The flip conditions rounded to integers (k_x = x-neighbours of agent i, degree d).

    A y-agent is stable iff (2+α)k_x − d − s^y_i ≤ 0 (strict: < 0): with T_y (T_y1) the most
    x-neighbours it tolerates without (with) its y-adversary, k_x > T_y forces s^y_i = 1 and
    k_x ≤ T_y1.  An x-agent is stable iff d − (2+α)k_x − (1+α)s^x_i ≤ 0 (strict: < 0): with
    U_x (U_x1) the fewest x-neighbours it needs, k_x < U_x forces s^x_i = 1 and k_x ≥ U_x1.
    Each implication is one linear row, relaxed when a_i says the other action."""
    indptr, nbrs = graph.csr
    for i in np.flatnonzero(closed).tolist():
        nb = nbrs[indptr[i] : indptr[i + 1]]
        d = int(nb.size)
        if d == 0:
            continue
        fine = (lambda v: v < 0) if strict else (lambda v: v <= 0)
        t_y = _largest(lambda k: fine((2 + alpha) * k - d), d)
        t_y1 = _largest(lambda k: fine((2 + alpha) * k - d - 1), d)
        u_x = d - _largest(lambda k: fine(d - (2 + alpha) * (d - k)), d)  # least k with the condition
        u_x1 = d - _largest(lambda k: fine(d - (2 + alpha) * (d - k) - (1 + alpha)), d)
        ones = np.ones(d)
        if 0 <= t_y < d:  # (d − T_y)s^y_i ≥ k_x − T_y − d·a_i
            b.add_row(np.concatenate([z[nb], [sy[i], z[i]]]), np.concatenate([ones, [-(d - t_y), -d]]), -np.inf, t_y)
        if t_y1 < d:  # k_x ≤ T_y1 + d·a_i (T_y1 = −1: no y-agent can stay here)
            b.add_row(np.concatenate([z[nb], [z[i]]]), np.concatenate([ones, [-d]]), -np.inf, t_y1)
        if 0 < u_x <= d:  # U_x s^x_i ≥ U_x − k_x − U_x(1 − a_i)
            b.add_row(np.concatenate([z[nb], [sx[i], z[i]]]), np.concatenate([ones, [u_x, -u_x]]), 0.0, np.inf)
        if u_x1 > 0:  # k_x ≥ U_x1 − d(1 − a_i)
            b.add_row(np.concatenate([z[nb], [z[i]]]), np.concatenate([ones, [-d]]), u_x1 - d, np.inf)
