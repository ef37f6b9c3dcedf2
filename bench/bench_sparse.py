"""The networks users bring (issue 20): sparse graphs of 40–300 agents, the worst case as the
product answers it beside the plain bilevel formulation, in the same run.

Run: .venv/bin/python bench/bench_sparse.py [--limit S] [--quick]   (a Markdown table).
Each case: α ∈ {3/10, 1/2}, γ ∈ {1/5, 3/5}, ties = adversary, one solve at a time.  "product"
is ``worst_case`` (forest DP, ring DP, portfolio + MILP); "plain" is the bilevel MILP with no
symmetry and no rounded rows (``solve_graph(strengthen=False)``).  A case not proven within
the limit counts at the limit in the medians and ratios.  Then the size rows: trees of 10⁴
agents, rings of 40 and 1000 agents through the graph path, and graphs of 10³–10⁵ agents
(the answer's interval and the wall time against the limit).
"""

from __future__ import annotations

import argparse
import math
import platform
import random
import statistics
import time
from fractions import Fraction

import networkx as nx

from solvers import worst_case
from solvers.certificate import Status
from solvers.graph.exact.milp import solve_graph
from solvers.graph.portfolio.memory import MEMORY
from solvers.graph.read.graphs import parse_graph


def _rgg(n: int, degree: float, seed: int) -> nx.Graph:
    """The largest component of a random geometric graph with about ``degree`` mean degree."""
    g = nx.random_geometric_graph(n, math.sqrt(degree / (math.pi * n)), seed=seed)
    return nx.convert_node_labels_to_integers(g.subgraph(max(nx.connected_components(g), key=len)).copy())


def _holes(rows: int, cols: int, holes: int, seed: int) -> nx.Graph:
    """A grid with ``holes`` random agents removed (largest component kept)."""
    g = nx.grid_2d_graph(rows, cols)
    g.remove_nodes_from(random.Random(seed).sample(sorted(g.nodes), holes))
    return nx.convert_node_labels_to_integers(g.subgraph(max(nx.connected_components(g), key=len)).copy())


def _chorded(n: int, chords: int, seed: int) -> nx.Graph:
    g = nx.cycle_graph(n)
    rng = random.Random(seed)
    while g.number_of_edges() < n + chords:
        u, v = rng.sample(range(n), 2)
        if abs(u - v) % n not in (1, n - 1):
            g.add_edge(u, v)
    return g


def _tree_plus(n: int, extra: int, seed: int) -> nx.Graph:
    g = nx.random_labeled_tree(n, seed=seed)
    rng = random.Random(seed)
    while g.number_of_edges() < n - 1 + extra:
        u, v = rng.sample(range(n), 2)
        g.add_edge(u, v)
    return g


def sparse_suite() -> list[tuple[str, nx.Graph]]:
    return [
        ("random tree 60", nx.random_labeled_tree(60, seed=11)),
        ("random tree 150", nx.random_labeled_tree(150, seed=12)),
        ("random tree 300", nx.random_labeled_tree(300, seed=13)),
        ("balanced 3-ary tree 121", nx.balanced_tree(3, 4)),
        ("balanced binary tree 255", nx.balanced_tree(2, 7)),
        ("tree 120 + 4 edges", _tree_plus(120, 4, 5)),
        ("tree 300 + 8 edges", _tree_plus(300, 8, 6)),
        ("ladder 50", nx.ladder_graph(25)),
        ("chorded cycle 70 (3 chords)", _chorded(70, 3, 2)),
        ("hexagonal lattice 4×6", nx.convert_node_labels_to_integers(nx.hexagonal_lattice_graph(4, 6))),
        ("grid 9×9 with 8 holes", _holes(9, 9, 8, 3)),
        ("RGG 250 (degree 5)", _rgg(250, 5.0, 4)),
        ("ring 70", nx.cycle_graph(70)),
    ]


CASES = [(Fraction(a), Fraction(g)) for a in ("3/10", "1/2") for g in ("1/5", "3/5")]


def _product(graph, alpha, budget, limit):
    start = time.perf_counter()
    wc = worst_case("SI", alpha=alpha, budget=budget, graph=graph, time_limit=limit)
    return wc, time.perf_counter() - start


def _plain(graph, alpha, budget, limit):
    start = time.perf_counter()
    sol = solve_graph(parse_graph(graph), alpha, budget, "adversary", time_limit=limit, strengthen=False)
    return sol, time.perf_counter() - start


def suite_rows(limit: float, quick: bool, only: str | None = None) -> None:
    print(
        "| graph | agents | edges | α | γ | B | product η | method | proven | s | plain proven | plain s | speed-up |"
    )
    print("|---|---:|---:|---|---|---:|---|---|---|---:|---|---:|---:|")
    ours, plain, ratios = [], [], []
    for name, g in sparse_suite():
        if only is not None and only not in name:
            continue
        for alpha, gamma in CASES[:2] if quick else CASES:
            MEMORY.clear()
            b = int(gamma * g.number_of_nodes())
            wc, secs = _product(g, alpha, b, limit)
            sol, psecs = _plain(g, alpha, b, limit)
            pok = sol.certificate.status is Status.OPTIMAL
            if wc.proven and pok:
                assert sol.attack.efficiency == wc.efficiency, (name, alpha, gamma)
            t, pt = (secs if wc.proven else limit), (psecs if pok else limit)
            ours.append(wc.proven)
            plain.append(pok)
            ratios.append(pt / max(t, 1e-3))
            eta = str(wc.efficiency) if wc.proven else f"[{wc.lower_bound}, {wc.efficiency}]"
            print(
                f"| {name} | {g.number_of_nodes()} | {g.number_of_edges()} | {alpha} | {gamma} | {b} | {eta} | "
                f"{wc.method} | {'yes' if wc.proven else 'NO'} | {secs:.2f} | {'yes' if pok else 'NO'} | "
                f"{psecs:.2f} | {pt / max(t, 1e-3):.1f}× |",
                flush=True,
            )
    print(
        f"\nproduct proven {sum(ours)}/{len(ours)}; plain proven {sum(plain)}/{len(plain)}; median speed-up "
        f"{statistics.median(ratios):.1f}× (unproven counted at the {limit:g} s limit)"
    )


def size_rows(limit: float) -> None:
    print("\n| instance | agents | edges | B | limit s | wall s | method | proven | interval |")
    print("|---|---:|---:|---:|---:|---:|---|---|---|")
    rows = [
        ("random tree 10⁴, α = 1/2", nx.random_labeled_tree(10_000, seed=21), "1/2", "3/5", 10.0),
        ("random tree 10⁴, α = 3/10", nx.random_labeled_tree(10_000, seed=21), "3/10", "3/5", 10.0),
        ("random tree 10⁴ (seed 25), α = 3/10", nx.random_labeled_tree(10_000, seed=25), "3/10", "1/5", 10.0),
        ("balanced 3-ary tree 9841, α = 3/10", nx.balanced_tree(3, 8), "3/10", "3/5", 10.0),
        ("path 10⁴, α = 3/10", nx.path_graph(10_000), "3/10", "3/5", 10.0),
        ("path 3·10⁴, α = 3/10", nx.path_graph(30_000), "3/10", "1/5", 10.0),
        ("star 10⁴, α = 1/2", nx.star_graph(9_999), "1/2", "1/5", 10.0),
        ("Barabási–Albert tree 10⁴, α = 3/10", nx.barabasi_albert_graph(10_000, 1, seed=3), "3/10", "3/5", 10.0),
        ("the same, limit 15 s", nx.barabasi_albert_graph(10_000, 1, seed=3), "3/10", "3/5", 15.0),
        ("the same, limit 30 s", nx.barabasi_albert_graph(10_000, 1, seed=3), "3/10", "3/5", 30.0),
        ("random tree 5·10⁴, α = 3/10", nx.random_labeled_tree(50_000, seed=1), "3/10", "3/5", 60.0),
        (
            "random forest 10⁴ (4 trees), α = 1/2",
            nx.disjoint_union_all([nx.random_labeled_tree(2500, seed=s) for s in range(4)]),
            "1/2",
            "1/5",
            10.0,
        ),
        ("random tree 200, α = 3/10", nx.random_labeled_tree(200, seed=22), "3/10", "3/5", 1.0),
        ("ring 40 (graph path), α = 3/10", nx.cycle_graph(40), "3/10", "2/5", 5.0),
        ("ring 1000 (graph path), α = 3/10", nx.cycle_graph(1000), "3/10", "2/5", 10.0),
        ("Barabási–Albert 2000, α = 3/10", nx.barabasi_albert_graph(2000, 2, seed=1), "3/10", "3/5", limit),
        ("grid 40×40, α = 3/10", nx.grid_2d_graph(40, 40), "3/10", "3/5", limit),
        ("torus 100×100, α = 3/10", nx.grid_2d_graph(100, 100, periodic=True), "3/10", "3/5", limit),
        ("RGG 5000 (degree 6), α = 1/10", _rgg(5000, 6.0, 7), "1/10", "4/5", limit),
        ("Barabási–Albert 10⁵, α = 3/10", nx.barabasi_albert_graph(100_000, 2, seed=3), "3/10", "1/5", limit),
    ]
    for name, g, a, gam, lim in rows:
        MEMORY.clear()
        b = int(Fraction(gam) * g.number_of_nodes())
        wc, secs = _product(g, a, b, lim)
        interval = (
            str(wc.efficiency) if wc.proven else (f"[{float(wc.lower_bound or 0):.4f}, {float(wc.efficiency):.4f}]")
        )
        print(
            f"| {name} | {g.number_of_nodes()} | {g.number_of_edges()} | {b} | {lim:g} | {secs:.2f} | "
            f"{wc.method} | {'yes' if wc.proven else 'NO'} | {interval} |",
            flush=True,
        )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=float, default=60.0)
    ap.add_argument("--quick", action="store_true", help="α = 3/10 only")
    ap.add_argument("--sizes-only", action="store_true")
    ap.add_argument("--only", help="the suite's graphs whose name contains this text (no size rows)")
    args = ap.parse_args()
    print(
        f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, HiGHS threads = 1, "
        f"limit {args.limit:g} s"
    )
    if not args.sizes_only:
        suite_rows(args.limit, args.quick, args.only)
    if args.only is None:
        size_rows(args.limit)


if __name__ == "__main__":
    main()
