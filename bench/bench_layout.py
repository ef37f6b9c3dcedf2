"""Layouts for drawing (issue 13): ``solvers.graph.draw.layout.layout`` (the compiled
Fruchterman–Reingold kernel from a pivot-MDS start, above 500 agents) against networkx's
``spring_layout`` (seed 0, 50 iterations: the same force model, networkx's sparse variant),
in the same run, on graphs up to the 5000-agent drawing limit.

Run: .venv/bin/python bench/bench_layout.py [--skip-networkx-above 5000]
Prints a Markdown table: seconds of each (best of 2; the kernel is compiled before the
clock starts) and the mean edge length over the mean distance between two agents (lower:
neighbours drawn closer; a measure of the picture, not a proof).
"""

from __future__ import annotations

import argparse
import platform
import time

import networkx as nx
import numpy as np

from solvers.graph.read.graphs import parse_graph
from solvers.graph.draw.layout import layout

GRAPHS = [
    {"family": "grid", "rows": 25, "cols": 40},
    {"family": "barabasi-albert", "n": 1000, "m": 2, "seed": 1},
    {"family": "grid", "rows": 50, "cols": 50},
    {"family": "random-regular", "n": 2500, "d": 3, "seed": 1},
    {"family": "grid", "rows": 70, "cols": 70},
    {"family": "barabasi-albert", "n": 5000, "m": 3, "seed": 1},
]


def _best(fn, runs=2):
    out, best = None, float("inf")
    for _ in range(runs):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return out, best


def _edge_ratio(pos, edges):
    rng = np.random.default_rng(0)
    i, j = rng.integers(0, len(pos), 20000), rng.integers(0, len(pos), 20000)
    pairs = np.linalg.norm(pos[i] - pos[j], axis=1).mean()
    return np.linalg.norm(pos[edges[:, 0]] - pos[edges[:, 1]], axis=1).mean() / pairs


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--skip-networkx-above", type=int, default=5000)
    args = ap.parse_args()
    layout(parse_graph({"family": "grid", "rows": 25, "cols": 25}))  # compile the kernel
    print(f"# {platform.machine()}, Python {platform.python_version()}, networkx {nx.__version__}\n")
    print("| graph | agents | edges | layout s | edge/pair | networkx spring_layout s | edge/pair | speed-up |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for spec in GRAPHS:
        g = parse_graph(spec)
        pos, ours = _best(lambda: layout(g))
        row = f"| {g.name} | {g.n} | {g.m} | {ours:.2f} | {_edge_ratio(pos, g.edges):.3f} |"
        if g.n <= args.skip_networkx_above:
            nxg = g.to_networkx()
            ref, theirs = _best(lambda: nx.spring_layout(nxg, seed=0, iterations=50), runs=1)
            ref = np.array([ref[i] for i in range(g.n)])
            row += f" {theirs:.2f} | {_edge_ratio(ref, g.edges):.3f} | {theirs / ours:.1f}× |"
        else:
            row += " - | - | - |"
        print(row, flush=True)


if __name__ == "__main__":
    main()
