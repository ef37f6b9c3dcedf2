"""Sweeps on Dask (issue 12): 1000 ring cases and 100 graph cases, run by a plain loop in
one process and by ``run_sweep`` on a local cluster of 2 workers, in the same run.

Run: .venv/bin/python bench/bench_sweep.py [--workers 2] [--ring 1000] [--graph 100]
Prints a Markdown table: wall seconds of the loop (a warmed-up process), of the sweep on
a cluster already running (as in the service) and of ``run_sweep`` from cold (cluster
start included, as in the CLI); the speed-ups, the overhead per case on the warm cluster
((sweep wall − loop wall / workers) / cases) and whether every result is the same
(timings aside).
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import tempfile

from solvers.sweep import JobStore, SweepRunner, run_sweep, without_timings
from solvers.sweep.local import prepare_sweep
from solvers.sweep.operations import run_case
from solvers.sweep.warm import warm_up


def ring_spec(count: int) -> dict:
    alphas = [f"{k}/40" for k in range(1, 40, 2)]  # 20 values of α
    gammas = [f"{k}/25" for k in range(25)]  # 25 values of γ
    cases = [
        {"model": m, "alpha": a, "gamma": g, "method": "milp"} for m in ("SI", "DI") for a in alphas for g in gammas
    ][:count]
    return {"operation": "worst-case", "cases": cases}


def graph_spec(count: int) -> dict:
    cases = [
        {
            "model": "SI",
            "alpha": a,
            "budget": b,
            "time_limit": 60,
            "graph": {"family": "erdos-renyi", "n": 16, "p": "1/4", "seed": s},
        }
        for s in range(10)
        for a in ("3/10", "1/2")
        for b in (1, 2, 3, 4, 5)
    ][:count]
    return {"operation": "worst-case", "cases": cases}


def loop(spec: dict) -> tuple[float, list]:
    _, cases = prepare_sweep(spec)
    start = time.perf_counter()
    results = [run_case(job, payload)[1] for job, payload, _, _ in cases]
    return time.perf_counter() - start, results


def cold(spec: dict, workers: int) -> tuple[float, list]:
    start = time.perf_counter()
    out = run_sweep(spec, workers=workers)
    assert out.state == "done", out.state
    return time.perf_counter() - start, [r["result"] for r in out.records]


def warm(runner: SweepRunner, spec: dict) -> tuple[float, list]:
    op, cases = prepare_sweep(spec)
    job = runner.store.create(op, spec, cases)
    start = time.perf_counter()
    runner.submit(job)
    runner.wait(job)
    assert runner.store.get(job).state == "done"
    return time.perf_counter() - start, [r.result for r in runner.store.results(job)]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--ring", type=int, default=1000)
    ap.add_argument("--graph", type=int, default=100)
    args = ap.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python "
        f"{platform.python_version()}; local cluster of {args.workers} workers (1 thread each)\n"
    )
    print(
        "| sweep | cases | loop, 1 process (s) | Dask, warm cluster (s) | speed-up | overhead per case (ms) "
        "| run_sweep from cold (s) | speed-up | same results |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|")
    warm_up()
    runner = SweepRunner(JobStore(os.path.join(tempfile.mkdtemp(), "bench.sqlite3")), workers=args.workers)
    runner.client  # start the cluster before the clock
    for name, spec in (
        ("ring worst cases (MILP)", ring_spec(args.ring)),
        ("graph worst cases (MILP)", graph_spec(args.graph)),
    ):
        n = len(spec["cases"])
        t_loop, r_loop = loop(spec)
        t_warm, r_warm = warm(runner, spec)
        t_cold, r_cold = cold(spec, args.workers)
        same = all([without_timings(a) for a in r_loop] == [without_timings(b) for b in r] for r in (r_warm, r_cold))
        overhead = (t_warm - t_loop / args.workers) / n * 1000
        print(
            f"| {name} | {n} | {t_loop:.1f} | {t_warm:.1f} | {t_loop / t_warm:.2f}× | {overhead:.2f} | "
            f"{t_cold:.1f} | {t_loop / t_cold:.2f}× | {'yes' if same else 'NO'} |",
            flush=True,
        )
    runner.close()


if __name__ == "__main__":
    main()
