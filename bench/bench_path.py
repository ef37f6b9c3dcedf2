"""Paths by their segments, and the forest DP's order of children (issue 20).

First table: the path's segment DP (``solvers.graph.exact.path``) against the forest DP on
the same path, in the same run (the forest DP stopped past ``--cap`` seconds, or not run
where its tables exceed 1 GiB), same welfare checked; then ``worst_case(..., time_limit=10)``.
Second table: the forest DP with each agent's subtrees merged in the order before this
change (leaves first, then the subtrees as they come) and from the smallest (the product),
same welfare checked, with the budgeted pairs of each.

Run: .venv/bin/python bench/bench_path.py [--cap S] [--only path|order]   (Markdown tables).
"""

from __future__ import annotations

import argparse
import platform
import time
from fractions import Fraction

import networkx as nx

from solvers import worst_case
from solvers.graph.exact import rooted
from solvers.graph.exact.forest import MAX_TABLE_BYTES, forest_cost, solve_forest_dp
from solvers.graph.exact.path import solve_path
from solvers.graph.read.graphs import parse_graph

CASES = [(Fraction(3, 10), Fraction(3, 5)), (Fraction(3, 10), Fraction(1, 5)), (Fraction(1, 2), Fraction(3, 5))]


def _forest(graph, alpha, budget, cap):
    if forest_cost(graph, alpha, budget).table_bytes > MAX_TABLE_BYTES:
        return "tables > 1 GiB", None
    start = time.perf_counter()
    found = solve_forest_dp(graph, alpha, budget, "adversary", deadline=start + cap)
    if found is None:
        return f"> {cap:g}", None
    return f"{time.perf_counter() - start:.2f}", found.efficiency


def paths(cap: float) -> None:
    print("\n| path | α | γ | segment DP s | forest DP s | same η | η | worst_case s | proven |")
    print("|---:|---|---|---:|---:|---|---|---:|---|")
    for n in (1000, 3000, 10_000, 30_000):
        graph = parse_graph(nx.path_graph(n))
        for alpha, gamma in CASES:
            budget = int(gamma * n)
            start = time.perf_counter()
            att = solve_path(n, alpha, budget, "adversary")
            seg = time.perf_counter() - start
            forest_s, forest_eta = _forest(graph, alpha, budget, cap)
            same = "-" if forest_eta is None else ("yes" if forest_eta == att.efficiency else "NO")
            start = time.perf_counter()
            wc = worst_case("SI", alpha=alpha, gamma=gamma, graph=nx.path_graph(n), time_limit=10)
            wall = time.perf_counter() - start
            proven = "yes" if wc.proven else "NO"
            eta = f"{att.efficiency} ≈ {float(att.efficiency):.4f}"
            print(f"| {n} | {alpha} | {gamma} | {seg:.2f} | {forest_s} | {same} | {eta} | {wall:.2f} | {proven} |")


def _as_before(self, graph, *args, **kwargs):
    _init(self, graph, *args, **kwargs)
    weights = graph.edge_weights
    for v, children in enumerate(self.children):
        children.sort(key=lambda c: (int(self.size[c]) > 1, int(weights[self.parent_edge[c]]), c))


_init = rooted.RootedForest.__init__


def _timed_order(graph, alpha, budget, before: bool, cap: float):
    if before:
        rooted.RootedForest.__init__ = _as_before
    try:
        pairs = forest_cost(graph, alpha, budget).pairs
        start = time.perf_counter()
        found = solve_forest_dp(graph, alpha, budget, "adversary", deadline=start + cap)
        seconds = None if found is None else time.perf_counter() - start
        return pairs, seconds, None if found is None else found.welfare
    finally:
        rooted.RootedForest.__init__ = _init


def orders(cap: float) -> None:
    trees = [(f"Barabási–Albert tree 10⁴, seed {s}", nx.barabasi_albert_graph(10_000, 1, seed=s)) for s in (3, 7)]
    trees += [
        ("Barabási–Albert tree 5000, seed 5", nx.barabasi_albert_graph(5000, 1, seed=5)),
        ("random tree 10⁴ (seed 21)", nx.random_labeled_tree(10_000, seed=21)),
        ("balanced 3-ary tree 9841", nx.balanced_tree(3, 8)),
    ]
    print("\n| tree | α | γ | pairs before | pairs now | before s | now s | speed-up | same welfare |")
    print("|---|---|---|---:|---:|---:|---:|---:|---|")
    for name, g in trees:
        graph = parse_graph(g)
        for alpha, gamma in CASES:
            budget = int(gamma * graph.n)
            p0, s0, w0 = _timed_order(graph, alpha, budget, True, cap)
            p1, s1, w1 = _timed_order(graph, alpha, budget, False, cap)
            before = f"> {cap:g}" if s0 is None else f"{s0:.2f}"
            now = f"> {cap:g}" if s1 is None else f"{s1:.2f}"
            speed = f"{s0 / s1:.1f}×" if s0 and s1 else "-"
            same = "-" if w0 is None or w1 is None else ("yes" if w0 == w1 else "NO")
            print(f"| {name} | {alpha} | {gamma} | {p0:.3g} | {p1:.3g} | {before} | {now} | {speed} | {same} |")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cap", type=float, default=60.0)
    ap.add_argument("--only", choices=["path", "order"])
    args = ap.parse_args()
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    solve_path(50, Fraction(3, 10), 10, "adversary")  # compile the kernels outside the timings
    solve_forest_dp(parse_graph(nx.path_graph(50)), Fraction(3, 10), 10, "adversary")
    if args.only != "order":
        paths(args.cap)
    if args.only != "path":
        orders(args.cap)


if __name__ == "__main__":
    main()
