"""Per-query latency of ``method="milp"`` beside ``method="exact"``, in the same run.

Run: .venv/bin/python bench/bench_milp.py [--queries 50] [--seed 0]
Queries: (model, α, γ, ties) drawn with denominators ≤ 40 (asymptotic), and the same with
n ∈ [10, 200] (finite n).  Exact caches are cleared before every exact query, so both
columns are uncached.  Dinkelbach iterations = HiGHS solves; model build (Pyomo model and
its HiGHS copy, or building the rows) is reported apart from HiGHS time.
"""

from __future__ import annotations

import argparse
import platform
import random
import statistics
import time
from fractions import Fraction

from solvers import worst_case
from solvers.ring.exact import asymptotic_envelope


def draw(rng: random.Random, finite: bool) -> dict:
    q = rng.randint(2, 40)
    s = rng.randint(2, 40)
    query = dict(
        model=rng.choice(["SI", "DI"]),
        alpha=Fraction(rng.randint(1, q - 1), q),
        gamma=Fraction(rng.randint(1, s), s),
        ties=rng.choice(["adversary", "strict"]),
    )
    if finite:
        query["n"] = rng.randint(10, 200)
    return query


def measure(queries: list[dict], method: str) -> tuple[list[float], list]:
    times, results = [], []
    for q in queries:
        asymptotic_envelope.cache_clear()
        t0 = time.perf_counter()
        results.append(worst_case(**q, method=method))
        times.append(time.perf_counter() - t0)
    return times, results


def p95(xs: list[float]) -> float:
    return sorted(xs)[max(0, int(round(0.95 * len(xs))) - 1)]


def report(label: str, queries: list[dict]) -> None:
    worst_case(**queries[0], method="milp")  # warm the imports
    t_milp, r_milp = measure(queries, "milp")
    t_exact, r_exact = measure(queries, "exact")
    assert all(a.efficiency == b.efficiency for a, b in zip(r_milp, r_exact)), "milp and exact disagree"
    certs = [r.certificate for r in r_milp if r.certificate is not None]
    assert all(c.status.value == "optimal" for c in certs)
    solves = [c.solves for c in certs]
    build = [c.build_seconds for c in certs]
    highs = [c.solve_seconds for c in certs]
    print(
        f"| {label} | {len(queries)} | {statistics.median(t_milp) * 1e3:.2f} | {p95(t_milp) * 1e3:.2f} | "
        f"{statistics.median(t_exact) * 1e3:.2f} | {p95(t_exact) * 1e3:.2f} | "
        f"{statistics.median(solves):g} / {max(solves)} | {statistics.median(build) * 1e3:.2f} | "
        f"{statistics.median(highs) * 1e3:.2f} |"
    )


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--queries", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    print(
        f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
        f"{args.queries} queries per row, seed {args.seed}; all milp values equal exact"
    )
    print(
        "| queries | count | milp median ms | milp p95 ms | exact median ms | exact p95 ms "
        "| HiGHS solves median / max | build ms (median) | HiGHS ms (median) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    report("asymptotic", [draw(rng, False) for _ in range(args.queries)])
    report("finite n ≤ 200", [draw(rng, True) for _ in range(args.queries)])


if __name__ == "__main__":
    main()
