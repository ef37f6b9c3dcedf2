"""The path cuts of the DI master (solvers/graph/dynamic/paths.py): valid for every stable
state and its least tree, and found where a tree breaks them."""

from fractions import Fraction

import numpy as np
import pytest

from solvers.graph.dynamic.cuts import least_tree
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.paths import short_paths, violated_paths
from solvers.resistance_trees import potentials

from .graphs import random_graph
from .test_master import _policy

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _slack(res: np.ndarray, succ: np.ndarray, path: list[int]) -> int:
    """w(P) − Σ_{v ∈ P, v ≠ t} w_T(v) for the tree ``succ``."""
    moves = [(a, int(a ^ b).bit_length() - 1) for a, b in zip(path[:-1], path[1:])]
    tree = [int(res[v, int(succ[v] ^ v).bit_length() - 1]) for v in path[1:]]
    return sum(int(res[a, i]) for a, i in moves) - sum(tree)


@pytest.mark.parametrize("seed", range(40))
def test_every_short_path_out_of_a_stable_state_keeps_the_cut(seed):
    """For random policies (budget 1–2) on random graphs of 3–6 agents (a third weighted):
    at every stochastically stable state t, with a least tree into t, every simple path of
    up to three moves out of t has slack ≥ 0, and ≥ 1 when t is the only stable state and
    alone in its class; :func:`violated_paths` finds none there."""
    rng = np.random.default_rng(seed)
    g = random_graph(rng, seed, 3, 7)
    levels = move_levels(g, ALPHAS[seed % len(ALPHAS)])
    checked = 0
    for _ in range(5):
        res = _policy(rng, levels, 1 + seed % 2)
        sp = potentials(res)
        for k in sp.stable:
            for t in sp.classes[k][:2]:
                weight, succ = least_tree(res, k, list(sp.classes), root=int(t))
                assert weight == sp.potential[k]
                strict = len(sp.stable) == 1 and sp.classes[k].size == 1
                for path in short_paths(int(t), g.n, 3):
                    assert _slack(res, succ, path) >= (1 if strict else 0), (path, strict)
                assert violated_paths(res, succ, int(t), 1 if strict else 0, 50) == []
                checked += 1
    assert checked >= 5


def _reaches(succ: np.ndarray, root: int) -> bool:
    for s in range(succ.size):
        for _ in range(succ.size):
            if s == root:
                break
            s = int(succ[s])
        if s != root:
            return False
    return True


def test_rerooting_along_a_path_is_a_tree_into_its_end_of_the_weight_stated():
    """The module docstring's construction, checked: for trees into states that are not
    stable (random policies on 20 random graphs of 3–6 agents), each path that
    :func:`violated_paths` returns is simple, starts at t and breaks the cut (most violated
    first), and moving its states along it turns the tree into a tree into the path's end
    of weight C + slack."""
    found = 0
    for seed in range(20):
        rng = np.random.default_rng(100 + seed)
        g = random_graph(rng, seed, 3, 7)
        res = _policy(rng, move_levels(g, ALPHAS[seed % len(ALPHAS)]), 1)
        sp = potentials(res)
        for k in (k for k in range(len(sp.classes)) if k not in sp.stable):
            t = int(sp.classes[k][0])
            weight, succ = least_tree(res, k, list(sp.classes), root=t)
            paths = violated_paths(res, succ, t, 0, 1 << g.n)
            slacks = [_slack(res, succ, p) for p in paths]
            assert all(p[0] == t and len(set(p)) == len(p) for p in paths)
            assert all(x < 0 for x in slacks) and slacks == sorted(slacks)
            for path, slack in zip(paths, slacks):
                moved = succ.copy()
                moved[path[:-1]] = path[1:]
                moved[path[-1]] = -1
                assert _reaches(moved, path[-1])
                codes = np.flatnonzero(moved >= 0)
                agents = np.log2(moved[codes] ^ codes).round().astype(int)
                assert int(res[codes, agents].sum()) == weight + slack
                found += 1
    assert found >= 10


def test_short_paths_are_every_simple_path_of_one_and_two_moves():
    paths = short_paths(0, 3)
    assert len(paths) == 3 + 3 * 2
    assert [0, 1] in paths and [0, 1, 3] in paths and [0, 1, 0] not in paths
