"""The defender's problem (issue 11): V(K) with rounds and time, beside plain enumeration.

Run: .venv/bin/python bench/bench_protect.py [--limit S] [--cases florentine,tutte,ring-1/2,ring-3/10]
(a Markdown table per case).  Each K is one search with a time limit (default 600 s),
the attacks found reused from K − 1 as the product's protection_curve does.  The
baseline solves the attacker MILP for every protected set of size K (no pool, no
master) and takes the best; it runs where it has at most --enumerate sets.
"""

from __future__ import annotations

import argparse
import itertools
import math
import platform
import time
from fractions import Fraction

import numpy as np

from solvers.graph.read.graphs import parse_graph
from solvers.graph.protect.search import AttackPool, solve_protection
from solvers.graph.exact.milp import solve_graph

CASES = {
    "florentine": ({"family": "florentine"}, Fraction(3, 10), Fraction(2, 5), 6),
    "tutte": ({"family": "tutte"}, Fraction(1, 2), Fraction(3, 5), 4),
    "ring-1/2": ({"family": "ring", "n": 30}, Fraction(1, 2), Fraction(3, 5), 6),
    "ring-3/10": ({"family": "ring", "n": 30}, Fraction(3, 10), Fraction(3, 5), 6),
}


def enumerate_best(g, alpha, budget, k, limit):
    """max over every P with |P| = K of the attacker's proven worst case (None past ``limit``)."""
    start, best = time.perf_counter(), Fraction(-1)
    for P in itertools.combinations(range(g.n), k):
        mask = np.zeros(g.n, dtype=np.int64)
        mask[list(P)] = 1
        sol = solve_graph(g, alpha, budget, "adversary", protected=mask, time_limit=limit)
        if sol.certificate.status.value != "optimal" or time.perf_counter() - start > limit:
            return None, time.perf_counter() - start
        best = max(best, sol.attack.efficiency)
    return best, time.perf_counter() - start


def run_case(name, limit, most_sets):
    spec, alpha, gamma, k_max = CASES[name]
    g = parse_graph(spec)
    budget = int(gamma * g.n)
    print(f"\n### {g.name}: α = {alpha}, γ = {gamma} ({budget} adversaries), ties = adversary\n")
    print("| K | V(K) | ≈ | proven | protected | rounds | s | s/round | attacks in master | enumeration s | same |")
    print("|---:|---|---:|---|---|---:|---:|---:|---:|---:|---|")
    pool, start = AttackPool(g), None
    for k in range(k_max + 1):
        sol = solve_protection(g, alpha, budget, k, "adversary", time_limit=limit, pool=pool, start=start)
        start = (frozenset(sol.protected), sol.value, sol.attack)
        proven = "yes" if sol.status.value == "optimal" else f"NO ({sol.value}..{sol.upper_bound})"
        per = sol.seconds / len(sol.rounds) if sol.rounds else 0.0
        enum, same = "-", "-"
        if math.comb(g.n, k) <= most_sets:
            value, secs = enumerate_best(g, alpha, budget, k, limit)
            enum = f"{secs:.2f}" if value is not None else f">{secs:.0f}"
            same = "-" if value is None else ("yes" if value == sol.value else f"NO: {value}")
        who = ", ".join(str(g.labels[i]) for i in sol.protected) or "nobody"
        print(
            f"| {k} | {sol.value} | {float(sol.value):.4f} | {proven} | {who} | {len(sol.rounds)} | "
            f"{sol.seconds:.2f} | {per:.2f} | {len(pool.best)} | {enum} | {same} |",
            flush=True,
        )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=float, default=600.0, help="seconds per K")
    ap.add_argument("--cases", default=",".join(CASES))
    ap.add_argument("--enumerate", type=int, default=500, help="largest number of sets the baseline enumerates")
    args = ap.parse_args()
    print(
        f"# {platform.machine()}, Python {platform.python_version()}, HiGHS threads = 1, limit {args.limit:g} s per K"
    )
    for name in args.cases.split(","):
        run_case(name, args.limit, args.enumerate)


if __name__ == "__main__":
    main()
