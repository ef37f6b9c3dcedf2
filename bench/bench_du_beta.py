"""DU at a finite β: what log-linear learning does, against the β → ∞ value of Theorem 2.2.

Run: .venv/bin/python bench/bench_du_beta.py [--quick]

On small rings, for one static set T and one random adversary (the DU policy), the table
gives at each β the exact stationary mean E_π[W]/W_opt (Grassmann–Taksar–Heyman reduction,
:mod:`solvers.graph.simulate.stationary`), the share of time at all-x, and beside it a
simulation from all-x and from all-y (10⁹ steps each, the jump chain) and whether the
two runs agree within 0.01 (they also do when both settle in one state and miss the
other).  The last column is the exact DU
value (resistance trees, β → ∞).  Not a speed benchmark: the evidence for the finding in
docs/uninformed.md.
"""

from __future__ import annotations

import argparse
import platform
import time
from fractions import Fraction

import networkx as nx

from solvers import simulate
from solvers.graph.read.graphs import parse_graph
from solvers.graph.simulate.stationary import stationary_law
from solvers.graph.uninformed.api import uninformed

ALPHA = Fraction(3, 10)


def _simulated(G, static, beta: float) -> tuple[float, float]:
    runs = []
    for start in ("all-x", "all-y"):
        r = simulate(
            alpha=ALPHA,
            beta=beta,
            graph=G,
            policy={"y_adversaries": static, "random_adversaries": 1},
            steps=10**9,
            initial=start,
            trace=2,
            seed=1,
            time_limit=120,
        )
        assert r.trace is not None
        runs.append(r.trace[-1].efficiency)  # the second half of the run
    return runs[0], runs[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="the 8-ring only")
    args = ap.parse_args()
    cases = [(8, [6])] if args.quick else [(8, [6]), (10, [0])]
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, α = {ALPHA}")
    print("\n| ring | T | β | exact E_π[η] | P(all-x) | sim. from all-x | from all-y | runs agree | DU value (β → ∞) |")
    print("|---|---|---:|---:|---:|---:|---:|---|---|")
    for n, static in cases:
        G = nx.cycle_graph(n)
        du = uninformed("DU", alpha=ALPHA, budget=len(static) + 1, graph=G).law.mean
        for beta in (4, 8, 12, 20, 30, 40, 60):
            start = time.perf_counter()
            law = stationary_law(parse_graph(G), ALPHA, beta, y_static=static, random_count=1)
            hi, lo = _simulated(G, static, beta)
            agree = "yes" if abs(hi - lo) <= 0.01 else "no"
            print(
                f"| {n} | {static} | {beta} | {law.mean_efficiency:.4f} | {law.probabilities[0]:.4f} | {hi:.4f} | "
                f"{lo:.4f} | {agree} | {du} ({time.perf_counter() - start:.1f} s) |",
                flush=True,
            )


if __name__ == "__main__":
    main()
