"""The uninformed adversaries on graphs: SU Monte Carlo on graphs of 10⁴ agents, DU exactly.

Run: .venv/bin/python bench/bench_uninformed.py [--samples N]

1. SU: ``uninformed("SU", ...)`` with N draws (default 1000) on graphs of about 10⁴ agents
   (a random tree, a 100×100 grid, the largest component of a random geometric graph of mean
   degree ≈ 6, a Barabási–Albert graph), beside the plain baseline in the same run: networkx's maximum
   flow (preflow-push) on the same network for the first 20 draws, which must give the same
   max φ.
2. DU: the exact law over every static set on rings and small graphs (resistance trees).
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

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_sparse import _rgg  # noqa: E402  (the sparse suite's random geometric graphs)

from solvers import uninformed  # noqa: E402
from solvers.graph.read.graphs import parse_graph  # noqa: E402
from solvers.graph.uninformed.static import placements  # noqa: E402
from solvers.graph.validate.mincut import graph_static_stability  # noqa: E402

SU_GRAPHS = [
    ("random tree 10⁴", lambda: nx.random_labeled_tree(10_000, seed=1)),
    ("grid 100×100", lambda: nx.grid_2d_graph(100, 100)),
    ("RGG, degree ≈ 6 (largest component)", lambda: _rgg(12_000, 6.0, 2)),
    ("Barabási–Albert 10⁴, m = 2", lambda: nx.barabasi_albert_graph(10_000, 2, seed=3)),
]
SU_SETTINGS = [("3/10", "1/5"), ("1/10", "3/5")]
DU_GRAPHS = [
    ("ring 12", nx.cycle_graph(12)),
    ("2-ring 12", nx.circulant_graph(12, [1, 2])),
    ("grid 3×4", nx.grid_2d_graph(3, 4)),
    ("Petersen", nx.petersen_graph()),
    ("ring 16", nx.cycle_graph(16)),
]


def _networkx_max_phi(g, alpha: Fraction, agents: np.ndarray) -> Fraction:
    """max φ of y-adversaries on ``agents`` by networkx's preflow-push on the same energy."""
    p, q = alpha.numerator, alpha.denominator
    sy = np.zeros(g.n, np.int64)
    sy[agents] = 1
    d1 = -(p * g.weighted_degrees)
    d0 = -(2 * q * g.weight_scale * sy)
    delta = d1 - d0
    D = nx.DiGraph()
    D.add_nodes_from(["s", "t"])
    lam = (2 * q + p) * g.edge_weights
    for (i, j), c in zip(g.edges.tolist(), lam.tolist()):
        D.add_edge(i, j, capacity=c)
        D.add_edge(j, i, capacity=c)
    for i, d in enumerate(delta.tolist()):
        if d < 0:
            D.add_edge("s", i, capacity=-d)
        elif d > 0:
            D.add_edge(i, "t", capacity=d)
    flow = nx.maximum_flow_value(D, "s", "t")
    energy = flow + int(np.minimum(d0, d1).sum()) - 2 * q * int(g.edge_weights.sum())
    return Fraction(-energy, 2 * q * g.weight_scale)


def su_rows(samples: int) -> None:
    print(
        "| graph | agents | edges | α | γ | draws | s | ms/draw | mean η | 95 % interval | min | max "
        "| networkx ms/draw | same max φ |"
    )
    print("|---|---:|---:|---|---|---:|---:|---:|---|---|---|---|---:|---|")
    for name, make in SU_GRAPHS:
        G = make()
        g = parse_graph(G)
        for alpha, gamma in SU_SETTINGS:
            a = Fraction(alpha)
            start = time.perf_counter()
            u = uninformed("SU", alpha=a, gamma=gamma, graph=g, samples=samples, seed=0, time_limit=600)
            seconds = time.perf_counter() - start
            law = u.law
            sets, _ = placements(g.n, u.budget, 20, 0)
            zero = np.zeros(g.n, np.int64)
            ours, theirs, same = 0.0, 0.0, True
            for agents in sets:
                sy = zero.copy()
                sy[agents] = 1
                t0 = time.perf_counter()
                mine = graph_static_stability(g, a, zero, sy).maximum
                t1 = time.perf_counter()
                other = _networkx_max_phi(g, a, agents)
                theirs += time.perf_counter() - t1
                ours += t1 - t0
                same &= mine == other
            lo, hi = law.interval
            print(
                f"| {name} | {g.n} | {g.m} | {alpha} | {gamma} | {law.draws} | {seconds:.2f} | "
                f"{1000 * seconds / law.draws:.1f} | {float(law.mean):.4f} | [{lo:.4f}, {hi:.4f}] | "
                f"{float(law.worst.efficiency):.4f} | {float(law.best.efficiency):.4f} | "
                f"{1000 * theirs / 20:.0f} | {'yes' if same else 'NO'} |",
                flush=True,
            )


def du_rows() -> None:
    print("\n| graph | agents | α | B | ties | static sets | exhaustive | s | mean η | min | max |")
    print("|---|---:|---|---:|---|---:|---|---:|---|---|---|")
    for name, G in DU_GRAPHS:
        for alpha, budget, ties in [("1/5", 3, "adversary"), ("3/5", 4, "strict")]:
            start = time.perf_counter()
            u = uninformed("DU", alpha=alpha, budget=budget, graph=G, ties=ties, samples=1000, time_limit=600)
            law = u.law
            print(
                f"| {name} | {u.graph.agents} | {alpha} | {budget} | {ties} | {law.draws} | "
                f"{'yes' if law.exhaustive else 'no'} | {time.perf_counter() - start:.2f} | {law.mean} | "
                f"{law.worst.efficiency} | {law.best.efficiency} |",
                flush=True,
            )


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=1000, help="SU draws per row")
    parser.add_argument("--only", choices=["su", "du"], help="one table only")
    args = parser.parse_args()
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    if args.only != "du":
        su_rows(args.samples)
    if args.only != "su":
        du_rows()


if __name__ == "__main__":
    main()
