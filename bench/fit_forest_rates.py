"""Fit the forest DP's rates (``solvers.graph.structure.FOREST_*``) on this machine.

Run: .venv/bin/python bench/fit_forest_rates.py [--quick]   (a Markdown table, then the rates).

Each row times one DP (``solve_forest_dp``, read-back included, ties = adversary) on a tree
of 2000–10⁴ agents and records its :class:`ForestCost`; the rates are the non-negative least
squares fit of seconds = pairs/r₁ + columns/r₂ + volume/r₃ + agents·c on the relative error
(each row divided by its time, so that small and large trees count alike).  The product uses
the fitted time plus ``MARGIN`` (a budget, not a forecast); the last column is each row's
time over the product's budget (above 1: the budget was short).
"""

from __future__ import annotations

import argparse
import platform
import time
from fractions import Fraction

import networkx as nx
import numpy as np
from scipy.optimize import nnls

from bench_forest import _caterpillar  # run from bench/ (python bench/fit_forest_rates.py)
from solvers.graph import structure
from solvers.graph.exact.forest import solve_forest_dp
from solvers.graph.exact.forest_work import forest_cost, forest_threads
from solvers.graph.read.graphs import parse_graph

MARGIN = 1.25


def _path_with_a_leaf(n: int) -> nx.Graph:
    g = nx.path_graph(n - 1)
    g.add_edge(n // 3, n - 1)
    return g


def trees(quick: bool) -> list[tuple[str, nx.Graph]]:
    out = [
        ("random tree 2000 (seed 5)", nx.random_labeled_tree(2000, seed=5)),
        ("random tree 10⁴ (seed 21)", nx.random_labeled_tree(10_000, seed=21)),
        ("balanced binary tree 4095", nx.balanced_tree(2, 11)),
        ("balanced 3-ary tree 9841", nx.balanced_tree(3, 8)),
        ("caterpillar 4000 (spine 800)", _caterpillar(4000, 800, 2)),
        ("Barabási–Albert tree 10⁴ (seed 3)", nx.barabasi_albert_graph(10_000, 1, seed=3)),
        ("Barabási–Albert tree 5000 (seed 8)", nx.barabasi_albert_graph(5000, 1, seed=8)),
        ("star 10⁴", nx.star_graph(9999)),
        ("path 3000 with a leaf", _path_with_a_leaf(3000)),
    ]
    if not quick:
        out += [
            ("random tree 6000 (seed 25)", nx.random_labeled_tree(6000, seed=25)),
            ("balanced 4-ary tree 5461", nx.balanced_tree(4, 6)),
            ("caterpillar 10⁴ (spine 2000)", _caterpillar(10_000, 2000, 4)),
        ]
    return out


def measure(graph, alpha: Fraction, budget: int) -> tuple[np.ndarray, float]:
    cost = forest_cost(graph, alpha, budget)
    start = time.perf_counter()
    assert solve_forest_dp(graph, alpha, budget, "adversary") is not None
    seconds = time.perf_counter() - start
    return np.array([cost.pairs, cost.columns, cost.volume, graph.n]), seconds


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    solve_forest_dp(parse_graph(nx.random_labeled_tree(300, seed=1)), Fraction(3, 10), 180, "adversary")
    print(f"# {platform.machine()}, Python {platform.python_version()}, forest DP threads = {forest_threads()}")
    rows, names = [], []
    for name, nxg in trees(args.quick):
        graph = parse_graph(nxg)
        for alpha, gamma in (
            (Fraction(3, 10), Fraction(3, 5)),
            (Fraction(1, 2), Fraction(3, 5)),
            (Fraction(2, 3), Fraction(1, 5)),
        ):
            budget = int(gamma * graph.n)
            features, seconds = measure(graph, alpha, budget)
            rows.append((features, seconds))
            names.append(f"{name} | {alpha} | {gamma}")
    A = np.array([f / s for f, s in rows])
    x, _ = nnls(A, np.ones(len(rows)))
    old = np.array(
        [
            1 / structure.FOREST_PAIR_RATE,
            1 / structure.FOREST_COLUMN_RATE,
            1 / structure.FOREST_VOLUME_RATE,
            structure.FOREST_AGENT_SECONDS,
        ]
    )
    print("| tree | α | γ | s | fit s | time / budget | time / old rates' budget |")
    print("|---|---|---|---:|---:|---:|---:|")
    for name, (f, s) in zip(names, rows):
        fit = float(f @ x)
        print(f"| {name} | {s:.2f} | {fit:.2f} | {s / (MARGIN * fit):.2f} | {s / float(f @ old):.2f} |")
    rates = [1 / x[i] / MARGIN if x[i] > 0 else float("inf") for i in range(3)]
    print(
        f"\nFOREST_PAIR_RATE = {rates[0]:.3g}\nFOREST_COLUMN_RATE = {rates[1]:.3g}\n"
        f"FOREST_VOLUME_RATE = {rates[2]:.3g}\nFOREST_AGENT_SECONDS = {x[3] * MARGIN:.3g}"
    )


if __name__ == "__main__":
    main()
