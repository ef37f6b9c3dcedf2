"""The exact DI search against a second exact method on four agents (issue 22, item 2).

Run: .venv/bin/python bench/bench_di_crosscheck.py [--alphas 1/2,9/10] [--budgets 1] [--random K]

The second method is the compact MILP of ``tests/solvers/graph/dynamic/compact.py``: one
multicommodity-flow dual per rival, rivals added when a found policy loses to them. It
shares only the resistances of a placement with the product's search. Each row gives
both methods' η under both conventions, whether they agree, and each method's time. The
tests run the cases that fit in the suite; this script runs the rest of the grid.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from fractions import Fraction
from pathlib import Path

import networkx as nx
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from solvers import worst_case  # noqa: E402
from solvers.graph.read.graphs import Graph, parse_graph  # noqa: E402
from tests.solvers.graph.dynamic.compact import worst_di  # noqa: E402
from tests.solvers.graph.dynamic.graphs import random_graph  # noqa: E402


def _weighted_path() -> nx.Graph:
    G = nx.path_graph(4)
    for (u, v), w in zip(G.edges, ["2", "1/2", "1"]):
        G[u][v]["w"] = w
    return G


GRAPHS = [
    ("path 4", nx.path_graph(4), None),
    ("star 4", nx.star_graph(3), None),
    ("cycle 4", nx.cycle_graph(4), None),
    ("paw", nx.Graph([(0, 1), (1, 2), (2, 0), (2, 3)]), None),
    ("diamond", nx.Graph([(0, 1), (1, 2), (2, 0), (2, 3), (3, 0)]), None),
    ("K4", nx.complete_graph(4), None),
    ("path 4, weights 2, 1/2, 1", _weighted_path(), "w"),
]


def _random_graphs(count: int) -> list[tuple[str, Graph, None]]:
    """``count`` random graphs of four agents, as the DI tests draw them (a third weighted)."""
    out = []
    for seed in range(count):
        g = random_graph(np.random.default_rng(2000 + seed), seed, 4, 5)
        out.append((f"random seed {seed}{', weighted' if g.weighted else ''} ({g.m} edges)", g, None))
    return out


def _row(name, G, weight, alpha, budget, randomized) -> tuple[str, bool]:
    graph = parse_graph(G, weight=weight)
    t0 = time.perf_counter()
    truth = worst_di(graph, alpha, budget, randomized)
    t_compact = time.perf_counter() - t0
    t0 = time.perf_counter()
    options = dict(alpha=alpha, budget=budget, graph=G, weight=weight, randomized=randomized, time_limit=60)
    found = {ties: worst_case("DI", ties=ties, **options) for ties in ("adversary", "strict")}
    t_search = time.perf_counter() - t0
    agree = all(found[k].proven and found[k].efficiency == truth[k] for k in truth)
    cells = [name, str(alpha), str(budget), "yes" if randomized else "no"]
    cells += [f"{truth['adversary']} / {truth['strict']}"]
    cells += [f"{found['adversary'].efficiency} / {found['strict'].efficiency}"]
    cells += ["yes" if agree else "**NO**", f"{t_compact:.1f}", f"{t_search:.2f}"]
    return "| " + " | ".join(cells) + " |", agree


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--alphas", default="1/2,9/10")
    ap.add_argument("--budgets", default="1")
    ap.add_argument("--graphs", default="", help="comma-separated names; all when empty")
    ap.add_argument("--random", type=int, default=0, help="instead: this many random graphs of four agents")
    args = ap.parse_args()
    alphas = [Fraction(a) for a in args.alphas.split(",")]
    budgets = [int(b) for b in args.budgets.split(",")]
    names = set(args.graphs.split(",")) if args.graphs else None
    print(f"machine: {platform.machine()}, {platform.python_implementation()} {platform.python_version()}")
    print("| graph | α | B | randomized | compact MILP η (adversary / strict) | search η | agree |", end="")
    print(" compact s | search s |")
    print("|---|---|---|---|---|---|---|---|---|")
    bad = 0
    for name, G, weight in _random_graphs(args.random) if args.random else GRAPHS:
        if names and name not in names:
            continue
        for alpha in alphas:
            for budget in budgets:
                for randomized in (False, True):
                    line, agree = _row(name, G, weight, alpha, budget, randomized)
                    bad += not agree
                    print(line, flush=True)
    print(f"disagreements: {bad}")


if __name__ == "__main__":
    main()
