"""The forest DP's merge (issue 20): the product's kernel against the plain (min, +) product
over every pair of entries, row by row (the kernel before 2026-12-17, kept here as the
baseline), in the same run, through the same DP; and the product's kernel on int64 tables
against int32 tables (the product's choice wherever the welfare fits).

Run: .venv/bin/python bench/bench_forest.py [--quick]   (a Markdown table).
Each row solves one tree at ties = adversary three times: with ``tree_tables.merge``
replaced by the plain product (int64 tables), with the product's kernel on int64 tables,
then on int32 tables; all must give the same welfare.
"""

from __future__ import annotations

import argparse
import platform
import random
import time
from fractions import Fraction

import networkx as nx
import numba as nb
import numpy as np

from solvers.graph.exact import rooted, tree_tables
from solvers.graph.exact.forest import solve_forest_dp
from solvers.graph.exact.forest_kernel import INF
from solvers.graph.read.graphs import parse_graph


@nb.njit
def plain_merge(P, plo, G, glo, kcap, nlo, nhi, olo=0):
    """Every pair of entries, row by row; all rows (``olo`` is not used)."""
    k1n, w1 = P.shape
    k2n, w2 = G.shape
    kn = min(k1n + k2n - 1, kcap + 1)
    width = nhi - nlo + 1
    out = np.full((kn, width), INF, dtype=np.int64)
    for k1 in range(k1n):
        for i1 in range(w1):
            v1 = P[k1, i1]
            if v1 >= INF:
                continue
            for k2 in range(min(k2n, kn - k1)):
                for i2 in range(w2):
                    if G[k2, i2] >= INF or i1 + plo + i2 + glo < nlo:
                        continue
                    col = min(i1 + plo + i2 + glo, nhi) - nlo
                    s = v1 + G[k2, i2]
                    if s < out[k1 + k2, col]:
                        out[k1 + k2, col] = s
    for k in range(1, kn):
        for i in range(width):
            if out[k - 1, i] < out[k, i]:
                out[k, i] = out[k - 1, i]
    return out


def _caterpillar(n: int, spine: int, seed: int) -> nx.Graph:
    rng = random.Random(seed)
    g = nx.path_graph(spine)
    for v in range(spine, n):
        g.add_edge(v, rng.randrange(spine))
    return g


def _timed(graph, alpha, budget, merge, narrow: bool = False) -> tuple[float, int]:
    """Seconds and welfare of the DP with ``merge``, on int32 tables if ``narrow`` (where
    the welfare fits) and int64 otherwise."""
    real, limit = tree_tables.merge, rooted.NARROW_WELFARE
    tree_tables.merge = merge
    rooted.NARROW_WELFARE = limit if narrow else 0
    try:
        start = time.perf_counter()
        found = solve_forest_dp(graph, alpha, budget, "adversary")
        assert found is not None
        return time.perf_counter() - start, found.welfare
    finally:
        tree_tables.merge, rooted.NARROW_WELFARE = real, limit


HEADER = "\n| tree | agents | α | γ | plain product s | product, int64 s | product, int32 s | speed-up | same welfare |"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="the trees of at most 4095 agents")
    ap.add_argument("--large", action="store_true", help="only the trees of 10⁴ agents")
    ap.add_argument("--no-plain", action="store_true", help="skip the plain product (minutes on 10⁴ agents)")
    args = ap.parse_args()
    trees = [
        ("random tree 3000", nx.random_labeled_tree(3000, seed=42)),
        ("path 2000", nx.path_graph(2000)),
        ("caterpillar 2000 (spine 500)", _caterpillar(2000, 500, 3)),
        ("balanced binary tree 4095", nx.balanced_tree(2, 11)),
    ]
    if args.large:
        trees = []
    if not args.quick:
        trees += [
            ("random tree 10⁴ (seed 21)", nx.random_labeled_tree(10_000, seed=21)),
            ("random tree 10⁴ (seed 25)", nx.random_labeled_tree(10_000, seed=25)),
            ("balanced 3-ary tree 9841", nx.balanced_tree(3, 8)),
            ("Barabási–Albert tree 10⁴ (seed 3)", nx.barabasi_albert_graph(10_000, 1, seed=3)),
        ]
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, numba {nb.__version__}")
    print(HEADER)
    print("|---|---:|---|---|---:|---:|---:|---:|---|")
    warm = parse_graph(nx.random_labeled_tree(12, seed=1))
    _timed(warm, Fraction(1, 2), 3, plain_merge)
    _timed(warm, Fraction(1, 2), 3, tree_tables.merge)
    _timed(warm, Fraction(1, 2), 3, tree_tables.merge, narrow=True)
    for name, tree in trees:
        g = parse_graph(tree)
        for a, gam in (("3/10", "3/5"), ("1/2", "3/5"), ("3/10", "1/5")):
            alpha, budget = Fraction(a), int(Fraction(gam) * g.n)
            plain, w_plain = (float("nan"), None) if args.no_plain else _timed(g, alpha, budget, plain_merge)
            wide, w_wide = _timed(g, alpha, budget, tree_tables.merge)
            ours, w_ours = _timed(g, alpha, budget, tree_tables.merge, narrow=True)
            same = w_wide == w_ours and w_plain in (None, w_ours)
            gain = "-" if w_plain is None else f"{plain / ours:.1f}×"
            base = "-" if w_plain is None else f"{plain:.2f}"
            print(
                f"| {name} | {g.n} | {a} | {gam} | {base} | {wide:.2f} | {ours:.2f} | {gain} | "
                f"{'yes' if same else 'NO'} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
