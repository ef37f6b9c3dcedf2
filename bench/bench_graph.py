"""The graph MILP (issue 10): time to a proven optimum, beside the plain formulation.

Run: .venv/bin/python bench/bench_graph.py [--limit S] [--baseline]   (a Markdown table).
Each case is solved with ties = adversary and a time limit (default 60 s); "proven" means
status optimal (the attack re-validated by a minimum cut equals the MILP's bound).  With
--baseline the plain formulation (no symmetry, no rounded flip rows) runs beside it.
Also: min-cut validation of a 10⁵-agent graph and the heuristic on 10⁴ agents
(`--heuristic-only` runs just those rows).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from fractions import Fraction

import numpy as np

from solvers.certificate import Status
from solvers.graph.read.graphs import parse_graph
from solvers.graph.portfolio.heuristic import heuristic_attack
from solvers.graph.validate.mincut import graph_static_stability
from solvers.graph.exact.milp import solve_graph

RINGS = [
    ({"family": "ring", "n": n}, Fraction(a), Fraction(3, 5)) for n in (20, 30, 40) for a in ("3/10", "1/2", "7/10")
]
GRAPHS = [
    (spec, Fraction(1, 2), Fraction(g))
    for spec in (
        {"family": "karate"},
        {"family": "florentine"},
        {"family": "davis"},
        {"family": "grid", "rows": 6, "cols": 6},
        {"family": "random-regular", "n": 40, "d": 3, "seed": 1},
        {"family": "watts-strogatz", "n": 40, "k": 4, "p": "1/10", "seed": 1},
    )
    for g in ("1/10", "1/5", "2/5", "3/5")
]


def run(spec, alpha, gamma, limit, strengthen):
    g = parse_graph(spec)
    b = int(gamma * g.n)
    start = time.perf_counter()
    sol = solve_graph(g, alpha, b, "adversary", time_limit=limit, strengthen=strengthen)
    return g, b, sol, time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=float, default=60.0)
    ap.add_argument("--baseline", action="store_true")
    ap.add_argument("--heuristic-only", action="store_true")
    args = ap.parse_args()
    if args.heuristic_only:
        heuristic_rows()
        return
    print(
        f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, HiGHS threads = 1, "
        f"limit {args.limit:g} s"
    )
    head = "| graph | α | γ | budget | η | proven | s |" + (
        " plain s | plain proven | ratio |" if args.baseline else ""
    )
    print(head)
    print("|---|---|---|---:|---|---|---:|" + ("---:|---|---:|" if args.baseline else ""))
    times = []
    for spec, alpha, gamma in RINGS + GRAPHS:
        g, b, sol, secs = run(spec, alpha, gamma, args.limit, True)
        ok = sol.certificate.status is Status.OPTIMAL
        times.append(secs if ok else float("inf"))
        row = f"| {g.name} | {alpha} | {gamma} | {b} | {sol.attack.efficiency} | {'yes' if ok else 'NO'} | {secs:.2f} |"
        if args.baseline:
            _, _, plain, psecs = run(spec, alpha, gamma, args.limit, False)
            pok = plain.certificate.status is Status.OPTIMAL
            row += f" {psecs:.2f} | {'yes' if pok else 'NO'} | {psecs / secs:.1f}× |"
        print(row, flush=True)
    finite = [t for t in times if t != float("inf")]
    print(f"\nproven {len(finite)}/{len(times)}; median {statistics.median(times):.2f} s; max {max(times):.2f} s")
    big = parse_graph({"family": "random-regular", "n": 100_000, "d": 6, "seed": 1})
    rng = np.random.default_rng(0)
    a = rng.integers(0, 3, big.n)
    start = time.perf_counter()
    graph_static_stability(big, Fraction(3, 10), (a == 1).astype(np.int64), (a == 2).astype(np.int64))
    print(f"min-cut validation, {big.n} agents, {big.m} edges: {time.perf_counter() - start:.2f} s")
    heuristic_rows()


def heuristic_rows() -> None:
    """The heuristic on 10⁴ agents, γ = 3/5, 10 s each, beside all-y (1/(1+α)) and, on the
    ring, the exact n → ∞ worst case (the finite ring's is within 1/n of it)."""
    from solvers import worst_case

    print("\n| graph (10⁴ agents) | α | heuristic η | s | all-y η (1/(1+α), where it can be held) | ring n → ∞ exact |")
    print("|---|---|---:|---:|---:|---:|")
    for spec in (
        {"family": "ring", "n": 10_000},
        {"family": "torus", "rows": 100, "cols": 100},
        {"family": "watts-strogatz", "n": 10_000, "k": 4, "p": "1/10", "seed": 1},
        {"family": "random-regular", "n": 10_000, "d": 3, "seed": 1},
    ):
        g = parse_graph(spec)
        for alpha in (Fraction(3, 10), Fraction(1, 2)):
            start = time.perf_counter()
            att = heuristic_attack(g, alpha, int(Fraction(3, 5) * g.n), "adversary", time_limit=10)
            secs = time.perf_counter() - start
            ring = (
                f"{float(worst_case('SI', alpha=alpha, gamma='3/5').efficiency):.4f}"
                if spec["family"] == "ring"
                else "-"
            )
            print(
                f"| {g.name} | {alpha} | {float(att.efficiency):.4f} | {secs:.1f} | {float(1 / (1 + alpha)):.4f} | "
                f"{ring} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
