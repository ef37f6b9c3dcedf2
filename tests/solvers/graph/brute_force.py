"""Ground truth on small graphs: every placement (3ⁿ) × every profile (2ⁿ), exact integers."""

from __future__ import annotations

import itertools
from fractions import Fraction

import numpy as np


def profiles(n: int) -> np.ndarray:
    """All 2ⁿ profiles as rows (1 = x)."""
    return ((np.arange(1 << n)[:, None] >> np.arange(n)) & 1).astype(np.int64)


def scaled_potentials(graph, alpha: Fraction, sx, sy, P=None):
    """q·s·φ(b;S) and q·s·(half-welfare) for every profile b (rows of P; s the weights' scale).
    ``sx``, ``sy``: one placement (n,), or k of them as rows (k, n): then φ is (2ⁿ, k)."""
    p, q, s = alpha.numerator, alpha.denominator, graph.weight_scale
    P = profiles(graph.n) if P is None else P
    sx, sy = np.asarray(sx), np.asarray(sy)
    r = graph.edge_weights
    bi, bj = P[:, graph.edges[:, 0]], P[:, graph.edges[:, 1]]
    welfare = (q + p) * ((bi & bj) @ r) + q * (((1 - bi) & (1 - bj)) @ r)
    bonus = s * ((q + p) * (P @ sx.T) + q * ((1 - P) @ sy.T))
    phi = (welfare[:, None] if bonus.ndim == 2 else welfare) + bonus
    return phi, welfare


def placement_values(graph, alpha: Fraction):
    """For every placement (x/y/none per agent, in ``itertools.product`` order): (size,
    least η over maximizers, unique?).  All placements at once, in blocks: φ is the welfare
    plus each placement's bonus, a matrix product."""
    P = profiles(graph.n)
    assign = np.array(list(itertools.product((0, 1, 2), repeat=graph.n)), dtype=np.int64).reshape(-1, graph.n)
    scale = (1 + alpha) * graph.total_weight * alpha.denominator * graph.weight_scale
    least_of: dict[int, Fraction] = {}
    out = []
    for lo in range(0, assign.shape[0], 2048):
        block = assign[lo : lo + 2048]
        phi, welfare = scaled_potentials(graph, alpha, (block == 1).astype(np.int64), (block == 2).astype(np.int64), P)
        top = phi == phi.max(axis=0)
        least = np.where(top, welfare[:, None], np.iinfo(np.int64).max).min(axis=0)
        for size, w, count in zip((block > 0).sum(axis=1), least, top.sum(axis=0)):
            if int(w) not in least_of:
                least_of[int(w)] = Fraction(int(w)) / scale
            out.append((int(size), least_of[int(w)], int(count) == 1))
    return out


def worst_cases(graph, alpha: Fraction) -> dict[str, list[Fraction]]:
    """Worst-case η for every budget 0..n, both conventions (strict: unique maximizer)."""
    vals = placement_values(graph, alpha)
    res = {"adversary": [], "strict": []}
    for b in range(graph.n + 1):
        res["adversary"].append(min(v for s, v, _ in vals if s <= b))
        res["strict"].append(min([Fraction(1)] + [v for s, v, u in vals if s <= b and u]))
    return res


def protection_values(graph, alpha: Fraction, budget: int, ties: str) -> list[Fraction]:
    """V(K) for K = 0..n: max over protected sets P (|P| ≤ K) of the least η over every
    placement within ``budget`` that avoids P (strict: a placement without a unique
    maximizer counts as η = 1)."""
    n = graph.n
    sites, etas = [], []
    for assign, (size, least, unique) in zip(itertools.product((0, 1, 2), repeat=n), placement_values(graph, alpha)):
        if size <= budget:
            sites.append(sum(1 << i for i, a in enumerate(assign) if a))
            etas.append(least if ties == "adversary" or unique else Fraction(1))
    masks = np.array(sites)
    values = sorted(set(etas))
    rank_of = {e: i for i, e in enumerate(values)}
    rank = np.array([rank_of[e] for e in etas])
    sets = np.arange(1 << n)
    avoid = (masks[None, :] & sets[:, None]) == 0  # the empty placement always avoids P
    least = np.where(avoid, rank[None, :], len(values)).min(axis=1)
    best = [Fraction(-1)] * (n + 1)
    for pm in range(1 << n):
        size = bin(pm).count("1")
        best[size] = max(best[size], values[int(least[pm])])
    for k in range(1, n + 1):  # |P| ≤ K
        best[k] = max(best[k], best[k - 1])
    return best


def protected_worst_cases(graph, alpha: Fraction, protected: set[int]) -> dict[str, list[Fraction]]:
    """:func:`worst_cases` over the placements that put no adversary on ``protected``."""
    res = {"adversary": [Fraction(1)] * (graph.n + 1), "strict": [Fraction(1)] * (graph.n + 1)}
    for assign, (size, least, unique) in zip(
        itertools.product((0, 1, 2), repeat=graph.n), placement_values(graph, alpha)
    ):
        if any(assign[i] for i in protected):
            continue
        for b in range(size, graph.n + 1):
            res["adversary"][b] = min(res["adversary"][b], least)
            if unique:
                res["strict"][b] = min(res["strict"][b], least)
    return res


def truth_and_mask(graph, alpha: Fraction, protected: set[int] | None):
    """(the brute-force worst cases, avoiding ``protected`` when given; its 0/1 mask or None)."""
    if protected is None:
        return worst_cases(graph, alpha), None
    mask = np.zeros(graph.n, dtype=np.int64)
    mask[list(protected)] = 1
    return protected_worst_cases(graph, alpha, protected), mask
