"""The dynamic informed adversary on graphs: exact policy evaluation and the exact search.

Run: .venv/bin/python bench/bench_dynamic.py [--limit S] [--search-only] [--graphs NAME ...]
     .venv/bin/python bench/bench_dynamic.py --random K [--agents N] [--settings 0,1] [--limit S]

1. Evaluation (``validate`` with a DI table) of a static placement on 16-agent graphs (a
   path, a 4×4 grid, a random tree, a 2×8 ladder, a cycle): all 2¹⁶ states, beside the
   minimum cut of the same placement (the static baseline) in the same run.
2. The exact DI worst case (randomized policies) on small graphs at two (α, B, ties)
   settings, beside the static worst case (SI) of the same instance in the same run.
3. ``--random K``: the same on K connected random graphs G(N, m), m drawn from N − 1 to
   2N (seeds 0 … K − 1), with the median time and the count proven.
"""

from __future__ import annotations

import argparse
import platform
import time
from fractions import Fraction

import networkx as nx
import numpy as np

from solvers import worst_case
from solvers.graph.api import validate_on_graph
from solvers.graph.dynamic import DIPolicy, evaluate_policy, policy_potentials
from solvers.graph.read.graphs import parse_graph

EVAL_GRAPHS = [
    ("path 16", nx.path_graph(16)),
    ("grid 4×4", nx.grid_2d_graph(4, 4)),
    ("random tree 16", nx.random_labeled_tree(16, seed=3)),
    ("ladder 2×8", nx.ladder_graph(8)),
    ("cycle 16", nx.cycle_graph(16)),
]
SEARCH_GRAPHS = [
    ("edge", nx.path_graph(2)),
    ("path 3", nx.path_graph(3)),
    ("triangle", nx.complete_graph(3)),
    ("cycle 4", nx.cycle_graph(4)),
    ("path 4", nx.path_graph(4)),
    ("star 4", nx.star_graph(3)),
    ("cycle 5", nx.cycle_graph(5)),
    ("path 5", nx.path_graph(5)),
    ("cycle 6", nx.cycle_graph(6)),
    ("path 6", nx.path_graph(6)),
    ("cycle 7", nx.cycle_graph(7)),
    ("path 7", nx.path_graph(7)),
    ("cycle 8", nx.cycle_graph(8)),
    ("path 8", nx.path_graph(8)),
    ("star 8", nx.star_graph(7)),
    ("random tree 8", nx.random_labeled_tree(8, seed=1)),
    ("ladder 2×4", nx.ladder_graph(4)),
    ("G(8, 11)", nx.gnm_random_graph(8, 11, seed=2)),
    ("G(7, 10)", nx.gnm_random_graph(7, 10, seed=5)),
    ("cube 3", nx.hypercube_graph(3)),
]
SETTINGS = [("1/2", 1, "adversary"), ("3/10", 2, "strict")]


def evaluation_rows() -> None:
    print("| graph | agents | states | classes | evaluation s | min-cut s | same verdict |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for name, G in EVAL_GRAPHS:
        g = parse_graph(G)
        rng = np.random.default_rng(1)
        sy = (rng.random(g.n) < 0.3).astype(np.int64)
        sx = ((rng.random(g.n) < 0.2) & (sy == 0)).astype(np.int64)
        pol, alpha = DIPolicy.static(g.n, sx, sy), Fraction(1, 10)
        start = time.perf_counter()
        v = evaluate_policy(g, alpha, pol, "x" * g.n)
        seconds = time.perf_counter() - start
        classes = len(policy_potentials(g, alpha, pol).classes)
        start = time.perf_counter()
        labels = g.labels
        m = validate_on_graph(
            alpha=alpha,
            profile="x" * g.n,
            x_adversaries=[labels[i] for i in np.flatnonzero(sx)],
            y_adversaries=[labels[i] for i in np.flatnonzero(sy)],
            graph=g,
        )
        cut = time.perf_counter() - start
        same = (v.efficiency, v.target_stable, v.target_unique) == (m.efficiency, m.target_stable, m.target_unique)
        print(f"| {name} | {g.n} | {1 << g.n} | {classes} | {seconds:.2f} | {cut:.3f} | {'yes' if same else 'NO'} |")


def search_rows(limit: float, names: list[str] | None = None) -> None:
    print("\n| graph | agents | α | B | ties | SI η | SI s | DI η | proven | lower bound | DI s | targets | solves |")
    print("|---|---:|---|---:|---|---|---:|---|---|---|---:|---:|---:|")
    for name, G in SEARCH_GRAPHS:
        if names and name not in names:
            continue
        for alpha, budget, ties in SETTINGS:
            start = time.perf_counter()
            si = worst_case("SI", alpha=alpha, budget=budget, graph=G, ties=ties)
            si_s = time.perf_counter() - start
            start = time.perf_counter()
            wc = worst_case("DI", alpha=alpha, budget=budget, graph=G, ties=ties, time_limit=limit)
            di_s = time.perf_counter() - start
            d = wc.dynamic
            print(
                f"| {name} | {G.number_of_nodes()} | {alpha} | {budget} | {ties} | {si.efficiency} | {si_s:.2f} | "
                f"{wc.efficiency} | {'yes' if wc.proven else 'NO'} | {wc.lower_bound} | {di_s:.2f} | "
                f"{d.targets_decided} | {d.cut_rounds} |",
                flush=True,
            )


def random_graphs(count: int, agents: int) -> list[tuple[str, nx.Graph]]:
    out, seed = [], 0
    while len(out) < count:
        rng = np.random.default_rng(seed)
        G = nx.gnm_random_graph(agents, int(rng.integers(agents - 1, 2 * agents + 1)), seed=seed)
        if nx.is_connected(G):
            out.append((f"G({agents}, {G.number_of_edges()}) seed {seed}", G))
        seed += 1
    return out


def random_rows(count: int, agents: int, limit: float, settings: list[int]) -> None:
    print("| setting | graphs | proven | median s | slowest s | intervals |")
    print("|---|---:|---:|---:|---:|---|")
    graphs = random_graphs(count, agents)
    for alpha, budget, ties in [SETTINGS[k] for k in settings]:
        times, open_ = [], []
        for name, G in graphs:
            start = time.perf_counter()
            wc = worst_case("DI", alpha=alpha, budget=budget, graph=G, ties=ties, time_limit=limit)
            times.append(time.perf_counter() - start)
            if not wc.proven:
                open_.append(f"{name}: [{wc.lower_bound}, {wc.efficiency}]")
        print(
            f"| α = {alpha}, B = {budget}, {ties} | {len(graphs)} | {len(graphs) - len(open_)} | "
            f"{float(np.median(times)):.2f} | {max(times):.2f} | {'; '.join(open_) or '—'} |",
            flush=True,
        )


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--limit", type=float, default=60.0, help="time limit of each DI search (s)")
    parser.add_argument("--search-only", action="store_true", help="only the second table")
    parser.add_argument("--graphs", nargs="*", help="only these graphs of the second table (names as printed)")
    parser.add_argument("--random", type=int, default=0, help="instead: K random connected graphs")
    parser.add_argument("--agents", type=int, default=8, help="agents of the random graphs")
    parser.add_argument("--settings", default="0,1", help="which of SETTINGS the random graphs run (indices)")
    args = parser.parse_args()
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, HiGHS threads = 1")
    if args.random:
        random_rows(args.random, args.agents, args.limit, [int(k) for k in args.settings.split(",")])
        return
    if not args.search_only:
        evaluation_rows()
    search_rows(args.limit, args.graphs)


if __name__ == "__main__":
    main()
