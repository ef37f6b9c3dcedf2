"""The exact DI worst case on three agents against an exhaustive search over every
deterministic policy of one adversary (issue 22, item 2: two independent exact methods).

The exhaustive side shares nothing with the search but the resistances of a placement: it
enumerates every policy (in each of the 8 states: no adversary, or an x- or a y-adversary
on one of the 3 agents; 7⁸ policies, fewer once placements that give a state the same
resistances are merged) and judges each by the Markov chain tree theorem on all 8 states
at once: ρ(r) is the least weight over the spanning trees of the cube oriented into r,
one matrix product for a block of policies.  The stable states are the minimizers of ρ.
"""

import itertools
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import worst_case
from solvers.graph.dynamic import DIPolicy, resistance_table, state_welfare
from solvers.graph.read.graphs import parse_graph

from .compact import worst_di

N = 3
STATES = 1 << N
PLACEMENTS = [()] + [((i, kind),) for i in range(N) for kind in (1, 2)]  # (agent, 1 = x / 2 = y)


def _rooted_trees() -> tuple[np.ndarray, np.ndarray]:
    """The root of each column, and a 0/1 matrix whose row s·N + i is the move of state s by
    agent i and whose column is one spanning tree of the cube oriented into its root r
    (every state but r takes one move, and every state reaches r)."""
    columns = []
    for r in range(STATES):
        others = [s for s in range(STATES) if s != r]
        for moves in itertools.product(range(N), repeat=len(others)):
            succ = {s: s ^ (1 << i) for s, i in zip(others, moves)}
            if all(_reaches(succ, s, r) for s in others):
                col = np.zeros(N * STATES, np.float32)
                col[[s * N + i for s, i in zip(others, moves)]] = 1
                columns.append((r, col))
    roots = np.array([r for r, _ in columns])
    return roots, np.array([c for _, c in columns]).T


def _reaches(succ: dict, s: int, r: int) -> bool:
    for _ in range(STATES):
        if s == r:
            return True
        s = succ[s]
    return s == r


ROOTS, TREES = _rooted_trees()  # the columns root by root, 384 each


def _state_rows(graph, alpha: Fraction) -> list[np.ndarray]:
    """For each state, the distinct resistance rows (one per agent's move) its placements give."""
    rows: list[set] = [set() for _ in range(STATES)]
    for pl in PLACEMENTS:
        adv = np.zeros((STATES, 1, N), np.uint8)
        for i, kind in pl:
            adv[:, 0, i] = kind
        table = resistance_table(graph, alpha, DIPolicy(adv, 1))
        for s in range(STATES):
            rows[s].add(tuple(table[s].tolist()))
    return [np.array(sorted(r), np.int64) for r in rows]


def _exhaustive(graph, alpha: Fraction) -> dict[str, Fraction]:
    """min η over every deterministic one-adversary policy, both conventions (strict: the
    target the only stable state; no such policy leaves η = 1)."""
    rows = _state_rows(graph, alpha)
    welfare = state_welfare(graph, alpha, np.arange(STATES))
    total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
    best = {"adversary": Fraction(1), "strict": Fraction(1)}
    counts = [len(r) for r in rows]
    for first in itertools.product(*(range(c) for c in counts[:2])):  # blocks of the other six states
        rest = np.array(list(itertools.product(*(range(c) for c in counts[2:]))), np.int64)
        choice = np.column_stack([np.full((len(rest), 2), first), rest])
        res = np.concatenate([rows[s][choice[:, s]] for s in range(STATES)], axis=1)  # (k, N·2ᴺ)
        weights = res.astype(np.float32) @ TREES  # integers below 2²⁴: exact in single precision
        rho = weights.reshape(len(res), STATES, -1).min(axis=2).astype(np.int64)
        stable = rho == rho.min(axis=1, keepdims=True)
        least = np.where(stable, welfare[None, :], np.iinfo(np.int64).max).min(axis=1)
        best["adversary"] = min(best["adversary"], Fraction(int(least.min()), total))
        alone = stable.sum(axis=1) == 1
        if alone.any():
            best["strict"] = min(best["strict"], Fraction(int(least[alone].min()), total))
    return best


def test_the_cube_has_its_384_spanning_trees_into_every_state():
    assert TREES.shape == (N * STATES, 384 * STATES) and (TREES.sum(axis=0) == STATES - 1).all()
    assert (ROOTS == np.repeat(np.arange(STATES), 384)).all()


@pytest.mark.parametrize("graph", [nx.path_graph(3), nx.cycle_graph(3)], ids=["path3", "triangle"])
@pytest.mark.parametrize("alpha", [Fraction(0), Fraction(3, 10), Fraction(1, 2), Fraction(9, 10)], ids=str)
def test_three_agents_equal_the_exhaustive_search_over_every_deterministic_policy(graph, alpha):
    truth = _exhaustive(parse_graph(graph), alpha)
    for ties in ("adversary", "strict"):
        for randomized in (False, True):
            wc = worst_case("DI", alpha=alpha, budget=1, graph=graph, ties=ties, randomized=randomized, time_limit=60)
            assert wc.proven and wc.efficiency == truth[ties], (ties, randomized)


@pytest.mark.parametrize(
    "graph, alpha",
    [(nx.path_graph(3), Fraction(1, 2)), (nx.cycle_graph(3), Fraction(3, 10))],
    ids=["path3", "triangle"],
)
def test_the_compact_milp_equals_the_exhaustive_search_on_three_agents(graph, alpha):
    g = parse_graph(graph)
    assert worst_di(g, alpha, 1, randomized=False) == _exhaustive(g, alpha)
