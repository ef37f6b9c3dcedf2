"""Runs of identical leaves merged at once in the forest DP (issue 20), against merging them
one by one (``leaf_groups.MIN_GROUP`` set out of reach: the DP before 2026-12-17), in the
same run, through the same DP; then the product's ``worst_case`` on the same trees.

Run: .venv/bin/python bench/bench_leaf_groups.py [--cap S]   (a Markdown table).
A one-by-one run past ``--cap`` seconds (default 60) is stopped and shown as "> cap".
"""

from __future__ import annotations

import argparse
import platform
import random
import time
from fractions import Fraction

import networkx as nx

from solvers import worst_case
from solvers.graph.exact import leaf_groups
from solvers.graph.exact.forest import solve_forest_dp
from solvers.graph.read.graphs import parse_graph


def _hubs(n: int, core: int, hubs: int, seed: int) -> nx.Graph:
    """A random tree of ``core`` agents, the other agents leaves of ``hubs`` of them."""
    rng = random.Random(seed)
    g = nx.random_labeled_tree(core, seed=seed)
    chosen = rng.sample(range(core), hubs)
    for v in range(core, n):
        g.add_edge(v, rng.choice(chosen))
    return g


def _timed(graph, alpha, budget, grouped: bool, cap: float) -> tuple[float | None, int | None]:
    saved = leaf_groups.MIN_GROUP
    leaf_groups.MIN_GROUP = saved if grouped else 1 << 62
    try:
        start = time.perf_counter()
        found = solve_forest_dp(graph, alpha, budget, "adversary", deadline=start + cap)
        seconds = time.perf_counter() - start
        return (None, None) if found is None else (seconds, found.welfare)
    finally:
        leaf_groups.MIN_GROUP = saved


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cap", type=float, default=60.0)
    args = ap.parse_args()
    trees = [
        ("star 2000", nx.star_graph(1999)),
        ("star 10⁴", nx.star_graph(9999)),
        ("20 hubs on a tree of 200, 10⁴ agents", _hubs(10_000, 200, 20, 1)),
        ("Barabási–Albert tree (m = 1) 10⁴", nx.barabasi_albert_graph(10_000, 1, seed=3)),
        ("random tree 10⁴ (seed 21)", nx.random_labeled_tree(10_000, seed=21)),
    ]
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    print("\n| tree | agents | α | γ | one by one s | groups s | speed-up | same welfare | worst_case s | proven |")
    print("|---|---:|---|---|---:|---:|---:|---|---:|---|")
    warm = parse_graph(nx.star_graph(6))
    _timed(warm, Fraction(1, 2), 3, True, args.cap)
    _timed(warm, Fraction(1, 2), 3, False, args.cap)
    for name, tree in trees:
        g = parse_graph(tree)
        for a, gam in (("3/10", "3/5"), ("1/2", "1/5")):
            alpha, budget = Fraction(a), int(Fraction(gam) * g.n)
            plain, w_plain = _timed(g, alpha, budget, False, args.cap)
            ours, w_ours = _timed(g, alpha, budget, True, args.cap)
            start = time.perf_counter()
            wc = worst_case("SI", alpha=a, gamma=gam, graph=tree, time_limit=10)
            wall = time.perf_counter() - start
            shown = f"> {args.cap:.0f}" if plain is None else f"{plain:.2f}"
            mine = f"> {args.cap:.0f}" if ours is None else f"{ours:.2f}"
            speed = "-" if plain is None or ours is None else f"{plain / ours:.1f}×"
            same = "-" if w_plain is None else ("yes" if w_plain == w_ours else "NO")
            print(
                f"| {name} | {g.n} | {a} | {gam} | {shown} | {mine} | {speed} | {same} | {wall:.2f} | "
                f"{'yes' if wc.proven else 'NO'} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
