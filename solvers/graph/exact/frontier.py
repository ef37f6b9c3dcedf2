"""The informed static adversary on a graph of small vertex separation, exactly, by dynamic
programming along a linear order of the agents (ladders, cycles with nearby chords, strips).

**Game** as in :mod:`solvers.graph.exact.forest` (scaled by q·s: an x–x edge pays
X_e = r_e(q+p), a y–y edge Y_e = r_e·q, an adversary U_x = s(q+p) or U_y = s·q).

**Order.**  The agents are taken one at a time, greedily keeping the *frontier* small: the
agents taken that still have a neighbour not taken.  Its largest size is the order's
width (2 on a ladder, taken rung by rung); the program runs when it is at most
:data:`MAX_WIDTH`.

**State.**  After t agents, for the target a on the frontier F and the follower's profiles
b_F (a mask m of the agents of F off their target): R(m) = the follower's best potential
over the agents taken and not in F, minus its value at a, counting every edge and
adversary among the agents taken; R(0) = 0.  Taking agent v at action A (with its own
adversary or not) adds its edges to F; an agent of F whose neighbours are all taken is
maximized out, R'(m) = max(R(m), R(m + it)), and the target stays a maximizer only if
R(it alone) ≤ 0 — a best reply that beats a there would beat it in every completion.
Strict: that flip must lose by a lattice step.  Every profile other than the target is
checked so once, when the last agent where it leaves the target is maximized out (the
profiles that agree with the target on the frontier were all checked before), so a is the
unique maximizer iff every check holds.

**Pruning, exactly.**  With W(m) = (q+p)·Σ of the weights from m's agents to agents not
taken, the profiles of m can gain at most W(m) on the target in any completion: a state with
R(m) > W(m) (strict: ≥) has no completion, and R(m) ≤ −W(m) (strict: <) never beats (ties)
the target and is set to −∞.  Per state the least welfare for each number k of
adversaries is kept; the attack is read back along the stored choices.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from .chains import staircase

__all__ = ["FrontierAttack", "frontier_order", "solve_frontier_dp"]

MAX_WIDTH = 3
MAX_STATES = 300_000  # (state, k) entries after one agent: beyond, the program gives up
NEG = -(1 << 60)


@dataclass(frozen=True)
class FrontierAttack:
    """The program's optimum: adversaries (0/1 per agent), scaled welfare and efficiency."""

    sx: np.ndarray
    sy: np.ndarray
    welfare: int
    efficiency: Fraction


def frontier_order(graph: Graph, max_width: int | None = None) -> tuple[list[int], int]:
    """(order, width): greedily, the agent next to the frontier whose taking leaves the
    smallest frontier (then the fewest neighbours not taken); a new component starts at an
    agent of least degree.  The width counts the agent being taken; past ``max_width`` the
    search stops (the order is then partial)."""
    indptr, nbrs = graph.csr
    left = graph.degrees.copy()  # neighbours not taken yet
    taken = np.zeros(graph.n, dtype=bool)
    frontier: set[int] = set()
    order, width = [], 0
    for _ in range(graph.n):
        cands = {int(u) for v in frontier for u in nbrs[indptr[v] : indptr[v + 1]] if not taken[u]}
        if not cands:
            rest = np.flatnonzero(~taken)
            cands = {int(rest[np.argmin(graph.degrees[rest])])}
        v = min(cands, key=lambda c: (_after(c, frontier, left, nbrs[indptr[c] : indptr[c + 1]]), left[c], c))
        nb = nbrs[indptr[v] : indptr[v + 1]]
        width = max(width, len(frontier) + 1)
        if max_width is not None and width > max_width:
            break
        taken[v] = True
        left[nb] -= 1
        frontier = {u for u in frontier | {v} if left[u] > 0}
        order.append(v)
    return order, width


def _after(c: int, frontier: set[int], left: np.ndarray, nb: np.ndarray) -> int:
    """The frontier's size once c is taken."""
    gone = sum(1 for u in nb.tolist() if u in frontier and left[u] == 1)
    return len(frontier) + (1 if left[c] > 0 else 0) - gone


class _Game:
    def __init__(self, graph: Graph, alpha: Fraction, strict: bool, protected):
        p, q = alpha.numerator, alpha.denominator
        self.X, self.Y, self.s = q + p, q, graph.weight_scale
        self.U = (self.s * q, self.s * (q + p))
        self.st = 1 if strict else 0
        self.allowed = np.ones(graph.n, dtype=bool) if protected is None else ~np.asarray(protected, dtype=bool)

    def e(self, b: int, c: int, r: int) -> int:
        return (self.X if b else self.Y) * r if b == c else 0


def solve_frontier_dp(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    ties: str,
    *,
    protected=None,
    deadline: float | None = None,
    order: list[int] | None = None,
) -> FrontierAttack | None:
    """The exact worst case (module docstring); None when the order (``frontier_order``'s
    unless given) is wider than :data:`MAX_WIDTH`, the states grow past :data:`MAX_STATES`
    or ``deadline`` passes."""
    if order is None:
        order, width = frontier_order(graph, MAX_WIDTH)
        if width > MAX_WIDTH:
            return None
    game = _Game(graph, alpha, ties == "strict", protected)
    history = _run(graph, game, order, budget, deadline)
    total = (1 + alpha) * graph.total_weight * alpha.denominator * graph.weight_scale
    sx, sy = np.zeros(graph.n, np.int64), np.zeros(graph.n, np.int64)
    if history is None:
        return None
    if not history:
        return FrontierAttack(sx, sy, int(total), Fraction(1))
    ((key, kmap),) = history[-1].items()
    k = min(kmap, key=lambda k: (kmap[k][0], k))
    welfare = kmap[k][0]
    for step, v in zip(reversed(history), reversed(order)):
        _, (key, k, a, own) = step[key][k]
        if own:
            (sx if a == 1 else sy)[v] = 1
    return FrontierAttack(sx, sy, welfare, Fraction(welfare) / total)


def _run(graph: Graph, game: _Game, order: list[int], budget: int, deadline):
    indptr, nbrs = graph.csr
    w = graph.csr_weights
    left = graph.degrees.copy()
    untaken_weight = graph.weighted_degrees.copy()  # Σ r to the agents not taken yet
    frontier: list[int] = []
    states: dict = {((), (0,)): {0: (0, None)}}
    history = []
    for t, v in enumerate(order):
        nb, r = nbrs[indptr[v] : indptr[v + 1]], w[indptr[v] : indptr[v + 1]]
        links = [(frontier.index(int(u)), int(x)) for u, x in zip(nb.tolist(), r.tolist()) if int(u) in frontier]
        left[nb] -= 1
        untaken_weight[nb] -= r
        grown = [*frontier, v]
        keep = [i for i, u in enumerate(grown) if left[u] > 0]
        future = [int(untaken_weight[u]) for u in grown]
        new: dict = {}
        for key, kmap in states.items():
            for A in (0, 1):
                for own in (0, 1) if game.allowed[v] else (0,):
                    nxt = _take(game, key, A, own, links, keep, [future[i] for i in keep])
                    if nxt is None:
                        continue
                    key2, edge = nxt
                    slot = new.setdefault(key2, {})
                    for k, (f, _) in kmap.items():
                        k2, f2 = k + own, f + edge
                        if k2 <= budget and (k2 not in slot or f2 < slot[k2][0]):
                            slot[k2] = (f2, (key, k, A, own))
        states = {key: st for key, kmap in new.items() if (st := staircase(kmap))}
        if not states:  # strict, and no placement within the budget gives a unique maximizer
            return []
        if sum(len(m) for m in states.values()) > MAX_STATES:
            return None
        if deadline is not None and time.perf_counter() > deadline:
            return None
        history.append(states)
        frontier = [grown[i] for i in keep]
    return history


def _take(game: _Game, key, A: int, own: int, links, keep, future):
    """(next key, welfare of v's edges) after taking v at action A, or None."""
    actions, R = key
    f = len(actions)
    G = own * game.U[A]
    base = sum(game.e(actions[i], A, r) for i, r in links)
    grown = [NEG] * (2 << f)
    for m, value in enumerate(R):
        if value <= NEG:
            continue
        for off in (0, 1):
            b = A ^ off
            gain = sum(game.e(actions[i] ^ ((m >> i) & 1), b, r) for i, r in links) - base
            grown[m | (off << f)] = value + gain - off * G
    if grown[0] != 0:
        raise AssertionError("frontier DP: the target's own value moved")
    full = list(range(f + 1))
    for j in reversed([i for i in full if i not in keep]):  # maximize out the agents done
        if grown[1 << j] > -game.st:  # a reply that leaves the target only there ties or wins
            return None
        grown = _drop_bit(grown, j)
    out = []
    for m, value in enumerate(grown):
        reach = game.X * sum(future[i] for i in range(len(keep)) if (m >> i) & 1)
        if m and value > reach - game.st:
            return None
        out.append(NEG if m and value < -reach + 1 - game.st else value)
    return (tuple(actions[i] if i < f else A for i in keep), tuple(out)), base


def _drop_bit(values: list[int], j: int) -> list[int]:
    """max over bit j: values indexed by masks without it."""
    out = []
    for m in range(len(values) // 2):
        low = m & ((1 << j) - 1)
        full = low | ((m >> j) << (j + 1))
        out.append(max(values[full], values[full | (1 << j)]))
    return out
