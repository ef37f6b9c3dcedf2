"""Updates per second of the compiled log-linear learning kernel vs a plain Python loop.

Run: .venv/bin/python bench/bench_simulate.py
Rings n = 30, 10^3, 10^6 under the realized SI attack (α = 1/2, γ = 0.6, strict).  β = 25
from the target (the paper's setting: flips are rare, the jump chain skips the idle steps
exactly) and β = 1 (a flip every few steps: the kernel does O(log n) work per flip).  The
Python loop runs the same dynamics step by step (u < p) on the same ring, in the same run.
Then ``advcoord table1`` (30 reps × 10^6 steps per cell, 36 cells) is timed end to end.

``--only engine`` prints the engine table alone (issue 21, item 9): the 30-ring and the
990-ring (the 30-ring attack tiled 33 times) at β = 1, one chain per replica (the per-step
kernel) and 64 bit-packed lanes per replica, each the median of 3 runs, beside the Python
loop (median of 3) in the same run.

``--only dynamic``: the realized DI attack (a state-dependent policy, re-placed after every
flip) on the engine's jump chain, rings of 30, 300 and 1000, β = 1 and 25, beside a plain
loop re-placing the policy every step.
"""

from __future__ import annotations

import math
import argparse
import platform
import random
import statistics
import subprocess
import sys
import time

from solvers.ring.policies import Policy
from solvers.ring.realize import realize
from solvers.ring.simulate import simulate


def python_loop(alpha: float, beta: float, attack: Policy, steps: int, seed: int = 0) -> float:
    """Steps per second of a plain per-step loop with incremental neighbour sums."""
    rng = random.Random(seed)
    n = attack.n
    state = [0 if c == "x" else 1 for c in attack.target]
    xs, ys = set(attack.x_adversaries), set(attack.y_adversaries)
    start = time.perf_counter()
    for _ in range(steps):
        i = rng.randrange(n)
        left, right = state[i - 1], state[(i + 1) % n]
        u_x = (1 + alpha) * ((left == 0) + (right == 0)) + (1 + alpha) * (i in xs)
        u_y = (left == 1) + (right == 1) + (i in ys)
        state[i] = 1 if rng.random() < 1.0 / (1.0 + math.exp(beta * (u_x - u_y))) else 0
    return steps / (time.perf_counter() - start)


def tiled(attack, copies: int) -> Policy:
    """The 30-ring attack repeated ``copies`` times around a longer ring (same patterns)."""
    n = attack.n
    shift = lambda idx: tuple(i + k * n for k in range(copies) for i in idx)  # noqa: E731
    return Policy(
        "static",
        n * copies,
        shift(attack.policy.x_adversaries),
        shift(attack.policy.y_adversaries),
        target=attack.profile * copies,
    )


def engine_rows() -> None:
    """The engine at β = 1 on the 30- and 990-ring: one lane and 64 lanes vs the Python loop."""
    print("| n | β | lanes | regime | steps × lanes | engine steps/s | flips/step | Python loop steps/s | speed-up |")
    print("|---:|---:|---:|---|---:|---:|---:|---:|---:|")
    base = realize("SI", alpha="0.5", gamma="0.6", n=30, ties="strict")
    for n in (30, 990):
        attack = tiled(base, n // 30)
        py = statistics.median(python_loop(0.5, 1.0, attack, 200_000, seed=s) for s in range(3))
        for lanes, steps, regime in ((1, 10**7, "per step, one chain"), (64, 4 * 10**6, "per step, bit-packed")):
            simulate(alpha="0.5", beta=1, n=n, policy=attack, steps=1000, lanes=lanes)  # JIT
            runs = [simulate(alpha="0.5", beta=1, n=n, policy=attack, steps=steps, lanes=lanes) for _ in range(3)]
            rate = statistics.median(r.steps_per_second for r in runs)
            print(
                f"| {n} | 1 | {lanes} | {regime} | {steps * lanes:.2e} | {rate:.3g} | "
                f"{runs[0].flips / (steps * lanes):.3f} | {py:.3g} | {rate / py:.0f}× |",
                flush=True,
            )


def python_loop_placed(alpha: float, beta: float, attack, steps: int, seed: int = 0) -> float:
    """Steps per second of a plain per-step loop that re-places a DI policy every step (the
    placement itself is the compiled ``place``, as in the engine)."""
    import numpy as np

    from solvers.ring.policies import place, policy_arrays

    rng, n = random.Random(seed), attack.policy.n
    arrays = policy_arrays(attack.policy)
    state = np.array([0 if c == "x" else 1 for c in attack.profile], np.uint8)
    ox, oy = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    start = time.perf_counter()
    for _ in range(steps):
        place(state, *arrays, ox, oy)
        i = rng.randrange(n)
        left, right = state[i - 1], state[(i + 1) % n]
        u_x = (1 + alpha) * ((left == 0) + (right == 0) + ox[i])
        u_y = (left == 1) + (right == 1) + oy[i]
        state[i] = 1 if rng.random() < 1.0 / (1.0 + math.exp(beta * (u_x - u_y))) else 0
    return steps / (time.perf_counter() - start)


def dynamic_rows() -> None:
    """The realized DI attack (aggressive policy) on rings, on the engine's re-placing jump
    chain, beside the plain loop in the same run."""
    print("| n | β | steps | engine steps/s | flips | flips/s | Python loop steps/s | speed-up |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in (30, 300, 1000):
        attack = realize("DI", alpha="0.5", gamma="0.6", n=n, ties="strict")
        py = python_loop_placed(0.5, 1.0, attack, 20_000)
        simulate(alpha="0.5", beta=1, n=n, policy=attack, steps=1000)  # JIT
        for beta, steps in ((1.0, 10**7), (25.0, 10**12)):
            res = simulate(alpha="0.5", beta=beta, n=n, policy=attack, steps=steps)
            print(
                f"| {n} | {beta:g} | {steps:.0e} | {res.steps_per_second:.3g} | {res.flips} | "
                f"{res.flips_per_second:.3g} | {py:.3g} | {res.steps_per_second / py:.0f}× |",
                flush=True,
            )


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--only", choices=["engine", "dynamic"], help="print one table only")
    only = parser.parse_args().only
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, one core")
    if only == "engine":
        return engine_rows()
    if only == "dynamic":
        return dynamic_rows()
    print("| n | β | kernel steps | kernel steps/s | flips | Python loop steps/s | speed-up |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    simulate(alpha="0.5", beta=1, n=30, policy=realize("SI", alpha="0.5", gamma="0.6", n=30), steps=10)  # JIT
    base = realize("SI", alpha="0.5", gamma="0.6", n=30, ties="strict")
    for n in (30, 990, 999_990):
        attack = tiled(base, n // 30)
        for beta, steps in ((25.0, 10**9), (1.0, 10**7 if n < 10**6 else 10**6)):
            res = simulate(alpha="0.5", beta=beta, n=n, policy=attack, steps=steps)
            assert n > 30 or beta < 25 or res.time_at_target > 0.999
            py = python_loop(0.5, beta, attack, 200_000)
            print(
                f"| {n} | {beta:g} | {steps:.0e} | {res.steps_per_second:.3g} | {res.flips} | {py:.3g} | "
                f"{res.steps_per_second / py:.0f}× |"
            )
    graph_rows()
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "solvers.cli", "table1"], check=True, capture_output=True)
    print(f"\n`advcoord table1` (30 reps × 10^6 steps, 36 cells): {time.perf_counter() - start:.1f} s wall")


def python_loop_graph(graph, alpha: float, beta: float, ys: set, steps: int) -> float:
    """Per-step log-linear learning on a graph in plain Python (the baseline)."""
    rng = random.Random(0)
    indptr, indices = graph.csr
    nbrs = [indices[indptr[i] : indptr[i + 1]].tolist() for i in range(graph.n)]
    state = [rng.randrange(2) for _ in range(graph.n)]  # 1 = x
    start = time.perf_counter()
    for _ in range(steps):
        i = rng.randrange(graph.n)
        kx = sum(state[j] for j in nbrs[i])
        u_x = (1 + alpha) * kx
        u_y = (len(nbrs[i]) - kx) + (i in ys)
        state[i] = 1 if rng.random() < 1.0 / (1.0 + math.exp(beta * (u_y - u_x))) else 0
    return steps / (time.perf_counter() - start)


def graph_rows() -> None:
    from solvers.graph.read.graphs import parse_graph

    print("\nGraphs, per-step regime (β = 1), static y-adversaries on every third agent, from a random profile:")
    print("| graph | agents | kernel steps | kernel steps/s | flips/step | Python loop steps/s | speed-up |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for spec in (
        {"family": "ring", "n": 1000},
        {"family": "torus", "rows": 100, "cols": 100},
        {"family": "random-regular", "n": 100_000, "d": 3, "seed": 1},
    ):
        g = parse_graph(spec)
        ys = [g.labels[i] for i in range(0, g.n, 3)]
        simulate(alpha="1/2", beta=1, graph=g, policy={"y_adversaries": ys}, steps=10**5, initial="random")  # JIT
        steps = 10**8
        res = simulate(alpha="1/2", beta=1, graph=g, policy={"y_adversaries": ys}, steps=steps, initial="random")
        py = python_loop_graph(g, 0.5, 1.0, set(range(0, g.n, 3)), 200_000)
        print(
            f"| {g.name} | {g.n} | {steps:.0e} | {res.steps_per_second:.3g} | {res.flips / steps:.3f} | "
            f"{py:.3g} | {res.steps_per_second / py:.0f}× |",
            flush=True,
        )


if __name__ == "__main__":
    main()
