"""The bilevel MILP on the branches of the 2-core, with pendant trees and chains folded in.

:mod:`solvers.graph.exact.fold` turns each pendant forest into a menu of (action, k, margin
g, welfare) at its attachment agent; :mod:`solvers.graph.exact.chains` turns each chain of
degree-2 agents (their pendant forests included) into a menu of (a_u, a_v, k, welfare,
h(b_u, b_v)).  The model keeps the branches' bilevel MILP (:mod:`solvers.graph.exact.bilevel`)
and adds one binary y_o per option: Σ_o y_o = 1 per menu, Σ_{o: end at x} y_o = a_end,
the budget row counts k_o, the objective welfare_o.

**Unary menus** (pendant forests at branches, loops): ρ_v gets +g·(2a_o − 1) per option,
the optimality row +g·a_o (:mod:`~solvers.graph.exact.fold`).

**Chains** write h = H00 + β_u b_u + β_v b_v + λ b_u b_v (H00 = h(y,y), β_u = h(x,y) − H00,
β_v = h(y,x) − H00, λ ≥ 0).  In the follower's LP, λ b_u b_v is λ t with t ≤ b_u, t ≤ b_v;
its dual splits λ = μ_u + μ_v (μ ≥ 0).  So a chain adds one column μ ∈ [0, Σ_o λ_o y_o],
ρ_u += μ + Σ_o β_u,o y_o, ρ_v += Σ_o λ_o y_o − μ + Σ_o β_v,o y_o, and the dual objective
+Σ_o H00_o y_o; the target's own value h(a_u, a_v) = 0 adds nothing to φ(a).  Everything
is linear in (y, μ), and for binary y the duality is exact (the follower's LP stays a
minimum cut, λ_o ≥ 0).

**Flip rows.**  A branch v flipping alone, its folded parts re-optimized, changes their
value by −g (a unary option) or h(¬a_u, a_v) (a chain at its end u; h(a_u, ¬a_v) at v):
the flip rows of :mod:`~solvers.graph.exact.bilevel` with these terms on the options.
"""

from __future__ import annotations

import time
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from .bilevel import BilevelModel, build_model
from .chains import ChainMenu, chain_menu, split_chains
from .fold import PendantFold

__all__ = ["ChainFold", "FoldedModel", "MAX_CHAIN_OPTIONS"]

MAX_CHAIN_OPTIONS = 5000
"""A chain whose menu holds more options (long chains with large pendant menus) is not
folded: its agents stay in the MILP as branches, with their pendant menus."""


class ChainFold:
    """The pendant fold's 2-core split into branches and chains, each chain's menu, and the
    read-back of a choice of options to the whole graph's placement (``fold_chains=False``:
    every core agent a branch, the pendant trees folded alone; a chain whose DP outgrows its
    tables or whose menu exceeds :data:`MAX_CHAIN_OPTIONS` stays unfolded)."""

    def __init__(
        self, fold: PendantFold, alpha: Fraction, budget: int, ties: str, deadline=None, fold_chains: bool = True
    ):
        self.fold = fold
        core = fold.core_graph
        branch, chains = split_chains(core) if fold_chains else (np.ones(core.n, dtype=bool), [])
        self.menu_at = {m.agent: i for i, m in enumerate(fold.menus) if m.agent >= 0}
        p, q = alpha.numerator, alpha.denominator
        self.locals: list = []
        self.chain_menus: list[ChainMenu] = []
        self.complete = True
        for chain in chains:
            local = [self._local(c) for c in chain.interior]
            menu = chain_menu(chain, q + p, q, ties == "strict", local, budget, deadline)
            if deadline is not None and time.perf_counter() > deadline:
                self.complete = False
                return
            if menu is None or len(menu) > MAX_CHAIN_OPTIONS:  # its agents stay in the MILP
                branch[list(chain.interior)] = True
                continue
            self.locals.append(local)
            self.chain_menus.append(menu)
        self._branch_graph(core, branch)

    def _branch_graph(self, core: Graph, branch: np.ndarray) -> None:
        self.branch_agents = np.flatnonzero(branch)
        self.index = np.full(core.n, -1, dtype=np.int64)
        self.index[self.branch_agents] = np.arange(self.branch_agents.size)
        inner = branch[core.edges[:, 0]] & branch[core.edges[:, 1]]
        self.graph = Graph(
            tuple(core.labels[i] for i in self.branch_agents),
            self.index[core.edges[inner]],
            core.name,
            weights=None if core.weights is None else core.weights[inner],
            weight_scale=core.weight_scale,
        )
        self.folded_weight = int(self.fold.graph.edge_weights.sum()) - int(self.graph.edge_weights.sum())

    @property
    def options(self) -> int:
        return self.fold.options + sum(len(m) for m in self.chain_menus)

    def _local(self, c: int) -> list[list[tuple]]:
        """Interior agent c's options per action: (k, margin when off target, welfare, (own
        adversary, pendant option or −1)), undominated."""
        fold, out = self.fold, []
        allowed = bool(fold.game.allowed[fold.core_agents[c]])
        for a in (0, 1):
            base = [(0, 0, 0, -1)]
            if c in self.menu_at:
                m = fold.menus[self.menu_at[c]]
                base = [(int(m.k[o]), int(m.gain[o]), int(m.welfare[o]), int(o)) for o in np.flatnonzero(m.action == a)]
            opts = [(k, g, f, (0, o)) for k, g, f, o in base]
            if allowed:
                opts += [(k + 1, g + int(fold.game.U[a]), f, (1, o)) for k, g, f, o in base]
            out.append(_undominated_local(opts))
        return out

    def lift(self, branch_sx, branch_sy, pendant_choice: dict, chain_choice: list[int]):
        """The whole graph's placement from the branches' adversaries, the option chosen in each
        pendant menu at a branch or without core (``pendant_choice``: menu index → option) and in
        each chain menu."""
        core_n = self.fold.core_graph.n
        sx, sy = np.zeros(core_n, np.int64), np.zeros(core_n, np.int64)
        sx[self.branch_agents], sy[self.branch_agents] = branch_sx, branch_sy
        chosen = dict(pendant_choice)
        for menu, local, o in zip(self.chain_menus, self.locals, chain_choice):
            for c, (j, (a, oi)) in zip(menu.chain.interior, enumerate(menu.interior(o))):
                own, pend = local[j][a][oi][3]
                if own:
                    (sx if a == 1 else sy)[c] = 1
                if pend >= 0:
                    chosen[self.menu_at[c]] = pend
        return self.fold.lift([chosen[i] for i in range(len(self.fold.menus))], sx, sy)


def _undominated_local(opts: list[tuple]) -> list[tuple]:
    """Options no other beats in (fewer adversaries, larger margin, less welfare); of equal
    ones the first, in their given order.

    Swept in (k, −margin, welfare, index) order, every option's dominators come before it, so
    it is dominated iff an option already swept has a margin at least its own and a welfare
    at most its own: a suffix minimum of welfare over the margins (a Fenwick tree over the
    margins' ranks), O(m log m)."""
    if len(opts) < 2:
        return list(opts)
    margins = sorted({g for _, g, _, _ in opts}, reverse=True)
    rank = {g: i + 1 for i, g in enumerate(margins)}  # 1: the largest margin
    tree = [None] * (len(margins) + 1)  # prefix minima of welfare over ranks ≤ r
    kept = []
    for i in sorted(range(len(opts)), key=lambda i: (opts[i][0], -opts[i][1], opts[i][2], i)):
        _, g, f, _ = opts[i]
        r, best = rank[g], None
        while r > 0:
            if tree[r] is not None and (best is None or tree[r] < best):
                best = tree[r]
            r -= r & -r
        if best is not None and best <= f:
            continue
        kept.append(i)
        r = rank[g]
        while r < len(tree):
            if tree[r] is None or f < tree[r]:
                tree[r] = f
            r += r & -r
    return [opts[i] for i in sorted(kept)]


class FoldedModel:
    """The branches' bilevel model with the menus' binaries (module docstring); the same
    interface as :class:`~solvers.graph.exact.bilevel.BilevelModel` for the solver."""

    def __init__(self, chains: ChainFold, alpha: Fraction, budget: int, ties: str, deadline=None):
        self.chains, fold = chains, chains.fold
        prot = None
        if fold.protected is not None:
            prot = np.asarray(fold.protected)[fold.core_agents][chains.branch_agents]
        self.flips: dict[int, list] = {}
        for m in fold.menus:
            if m.agent >= 0 and chains.index[m.agent] >= 0:
                self.flips[int(chains.index[m.agent])] = []
        for menu in chains.chain_menus:
            self.flips[int(chains.index[menu.chain.u])] = []
            self.flips[int(chains.index[menu.chain.v])] = []
        open_agents = np.zeros(chains.graph.n, dtype=bool)
        open_agents[list(self.flips)] = True
        core: BilevelModel = build_model(
            chains.graph,
            alpha,
            budget,
            ties,
            rounded_cuts=True,
            set_rows=False,
            protected=prot,
            deadline=deadline,
            open_agents=open_agents,
        )
        self.core, self.builder = core, core.builder
        self.alpha, self.strict = alpha, 1 if ties == "strict" else 0
        self.offset = -float(alpha.denominator * chains.folded_weight)
        self.pendant_choices = {}
        for i, m in enumerate(fold.menus):
            if m.agent < 0 or chains.index[m.agent] >= 0:
                agent = -1 if m.agent < 0 else int(chains.index[m.agent])
                self.pendant_choices[i] = self._unary(agent, m.action, m.k, m.gain, m.welfare)
        self.chain_choices = [self._chain(menu) for menu in chains.chain_menus]
        for v, terms in self.flips.items():
            self._flip_rows(v, terms)

    def _options(self, k, welfare) -> np.ndarray:
        b, core = self.builder, self.core
        y = b.add_vars(k.size, 0.0, 1.0, integer=True)
        b.cost_vector = np.concatenate([b.cost_vector, welfare.astype(float)])
        b.add_row(y, np.ones(y.size), 1.0, 1.0)
        _extend_row(b, core.budget_row, y, k.astype(float))
        return y

    def _link(self, y, action, agent: int) -> None:
        """Σ_{options at x} y = a_agent."""
        x = action == 1
        self.builder.add_row(
            np.concatenate([y[x], [self.core.z[agent]]]), np.concatenate([np.ones(int(x.sum())), [-1.0]]), 0, 0
        )

    def _unary(self, agent: int, action, k, gain, welfare) -> np.ndarray:
        b, core, f = self.builder, self.core, self.core.dual_scale
        y = self._options(k, welfare)
        if agent >= 0:
            self._link(y, action, agent)
            x = action == 1
            _extend_row(b, int(core.dual_rows[agent]), y, -f * gain * (2.0 * action - 1.0))
            _extend_row(b, core.phi_row, y[x], f * gain[x].astype(float))
            self.flips[agent].append((y, action, -gain.astype(float)))
        return y

    def _chain(self, menu: ChainMenu) -> np.ndarray:
        chains = self.chains
        u, v = int(chains.index[menu.chain.u]), int(chains.index[menu.chain.v])
        h = menu.h.astype(float)
        if menu.chain.loop:
            gain = -h[np.arange(len(menu)), 1 - menu.au, 1 - menu.au]
            return self._unary(u, menu.au, menu.k, gain, menu.welfare)
        b, core, f = self.builder, self.core, float(self.core.dual_scale)
        y = self._options(menu.k, menu.welfare)
        self._link(y, menu.au, u)
        self._link(y, menu.av, v)
        h00, beta_u, beta_v = h[:, 0, 0], h[:, 1, 0] - h[:, 0, 0], h[:, 0, 1] - h[:, 0, 0]
        lam = h[:, 1, 1] - h[:, 1, 0] - h[:, 0, 1] + h[:, 0, 0]
        if np.any(lam < 0):
            raise AssertionError("a chain's margins are not supermodular")
        mu = b.add_vars(1, 0.0, np.inf)
        b.cost_vector = np.concatenate([b.cost_vector, [0.0]])
        b.add_row(np.concatenate([mu, y]), np.concatenate([[1.0], -f * lam]), -np.inf, 0.0)
        _extend_row(b, int(core.dual_rows[u]), np.concatenate([mu, y]), np.concatenate([[-1.0], -f * beta_u]))
        _extend_row(b, int(core.dual_rows[v]), np.concatenate([mu, y]), np.concatenate([[1.0], -f * (lam + beta_v)]))
        _extend_row(b, core.phi_row, y, -f * h00)
        rows = np.arange(len(menu))
        self.flips[u].append((y, menu.au, h[rows, 1 - menu.au, menu.av]))
        self.flips[v].append((y, menu.av, h[rows, menu.au, 1 - menu.av]))
        return y

    def _flip_rows(self, v: int, terms: list) -> None:
        """No single flip of branch v gains, its folded parts re-optimized: leaving x gains
        Σ_j r_vj[q − (2q+p)a_j] − (q+p)s·s^x_v + Σ_o c_o y_o ≤ −strict when a_v = x, leaving y
        Σ_j r_vj[(2q+p)a_j − q] − q·s·s^y_v + Σ_o c_o y_o ≤ −strict when a_v = y (c_o the change
        of option o's value, over the options with v at that action)."""
        graph, core, b = self.chains.graph, self.core, self.builder
        p, q, s = self.alpha.numerator, self.alpha.denominator, graph.weight_scale
        indptr, nbrs = graph.csr
        nb = nbrs[indptr[v] : indptr[v + 1]]
        r = graph.csr_weights[indptr[v] : indptr[v + 1]].astype(float)
        total = float(r.sum())
        for a in (1, 0):  # the options at the other action are all 0 when the row is relaxed
            ys = [y[action == a] for y, action, _ in terms]
            cs = [c[action == a] for _, action, c in terms]
            if a == 1:
                big = q * total + 1
                idx = np.concatenate([core.z[nb], [core.sx[v], core.z[v]], *ys])
                coef = np.concatenate([-(2.0 * q + p) * r, [-float((q + p) * s), big], *cs])
                b.add_row(idx, coef, -np.inf, big - q * total - self.strict)
            else:
                big = (q + p) * total + 1
                idx = np.concatenate([core.z[nb], [core.sy[v], core.z[v]], *ys])
                coef = np.concatenate([(2.0 * q + p) * r, [-float(q * s), -big], *cs])
                b.add_row(idx, coef, -np.inf, q * total - self.strict)

    def placement(self, col: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        pendant = {i: int(np.argmax(col[y])) for i, y in self.pendant_choices.items()}
        chain = [int(np.argmax(col[y])) for y in self.chain_choices]
        return self.chains.lift(col[self.core.sx], col[self.core.sy], pendant, chain)


def _extend_row(b, row: int, idx: np.ndarray, coef: np.ndarray) -> None:
    r_idx, r_coef, lo, hi = b.rows[row]
    b.rows[row] = (np.concatenate([r_idx, idx]), np.concatenate([r_coef, coef]), lo, hi)
