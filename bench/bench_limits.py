"""Every documented limit, run at its limit: measured time beside the up-front estimate.

Run: .venv/bin/python bench/bench_limits.py   (prints a Markdown table; docs/limits.md
records the last run).  Each row is timed once after a warm-up of the kernels; the
estimates come from solvers.cost, the numbers the service refuses work by.
"""

from __future__ import annotations

import platform
import time
from fractions import Fraction

from solvers import curve, realize, simulate, validate, worst_case
from solvers.ring.exact import asymptotic_envelope
from solvers.cost import curve_seconds, figure_seconds, worst_case_seconds
from solvers.ring.figure import render_figure
from solvers.ring.policies import Policy
from solvers.ring.simulate import SimulationTooLong
from solvers.ring.table1 import table1

HARD_ALPHAS = ("1/999983", "499991/999983", "999982/999983")


def _refused(fn) -> None:
    try:
        fn()
    except SimulationTooLong:
        return
    raise AssertionError("expected the projection to refuse the run")


def timed(fn) -> float:
    """Seconds of one call from cold caches (a fresh worker process has none either)."""
    asymptotic_envelope.cache_clear()
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def rows():
    for a in HARD_ALPHAS:
        q = Fraction(a)
        for model in ("SI", "DI"):
            for method in ("milp", "exact"):
                yield (
                    f"worst-case {model} n → ∞ {method}",
                    f"α = {a}",
                    worst_case_seconds(model, q, None, method),
                    lambda: worst_case(model, alpha=a, gamma="3/5", method=method),
                )
    for a in ("1/2", "499991/999983"):
        for model in ("SI", "DI"):
            for method in ("milp", "exact"):
                yield (
                    f"worst-case {model} n = 2000 {method}",
                    f"α = {a}",
                    worst_case_seconds(model, Fraction(a), 2000, method),
                    lambda: worst_case(model, alpha=a, gamma="3/5", n=2000, method=method),
                )
    grid = [Fraction(i, 10000) for i in range(10001)]
    for n in (None, 2000):
        a = "999982/999983" if n is None else "1/2"
        yield (
            f"curve DI exact, 10001 points, n = {n or '∞'}",
            f"α = {a}",
            curve_seconds("DI", Fraction(a), n, "exact", 10001),
            lambda: curve("DI", alpha=a, gammas=grid, n=n),
        )
    yield (
        "curve DI milp, 201 points, n → ∞",
        "α = 499991/999983",
        curve_seconds("DI", Fraction(499991, 999983), None, "milp", 201),
        None,
    )
    yield (
        "curve DI milp, 201 points, n → ∞",
        "α = 3/10",
        curve_seconds("DI", Fraction(3, 10), None, "milp", 201),
        lambda: curve("DI", alpha="3/10", gammas=grid[::50], method="milp"),
    )
    yield (
        "realize DI n = 2000",
        "α = 1/2, γ = 3/5",
        2 * worst_case_seconds("DI", Fraction(1, 2), 2000, "auto"),
        lambda: realize("DI", alpha="1/2", gamma="3/5", n=2000),
    )
    big = realize("SI", alpha="1/2", gamma="3/5", n=2000)
    profile = big.profile * 10
    static = Policy(
        "static",
        20000,
        tuple(i + k * 2000 for k in range(10) for i in big.policy.x_adversaries),
        tuple(i + k * 2000 for k in range(10) for i in big.policy.y_adversaries),
    )
    yield (
        "validate static n = 20000",
        "potential DP",
        None,
        lambda: validate(alpha="1/2", profile=profile, policy=static),
    )
    at14 = realize("DI", alpha="1/3", gamma=Fraction(9, 14), n=14, ties="strict")
    yield (
        "validate dynamic n = 14",
        "resistance trees, α = 1/3",
        None,
        lambda: validate(alpha="1/3", profile=at14.profile, policy=at14.policy),
    )
    at30 = realize("DI", alpha="1/2", gamma="3/5", n=30, ties="strict")
    yield (
        "simulate 10^12 steps at the target (1.5e6 flips)",
        "DI n = 30, β = 25",
        None,
        lambda: simulate(alpha="1/2", beta=25, n=30, policy=at30, steps=10**12),
    )
    yield (
        "simulate 10^18 steps, time_limit 30 s: refused after",
        "DI n = 30, β = 25",
        None,
        lambda: _refused(lambda: simulate(alpha="1/2", beta=25, n=30, policy=at30, steps=10**18, time_limit=30)),
    )
    ring = realize("SI", alpha="1/2", gamma="3/5", n=2000)
    yield (
        "simulate β = 1, 10^7 steps",
        "SI n = 2000",
        None,
        lambda: simulate(alpha="1/2", beta=1, n=2000, policy=ring, steps=10**7),
    )
    yield (
        "figure, 4 models, n → ∞",
        "α = 999982/999983",
        figure_seconds(["SI", "DI", "SU", "DU"], Fraction(999982, 999983), None, 201),
        lambda: render_figure(alpha="999982/999983"),
    )
    yield (
        "figure SI, DI steps, n = 2000",
        "α = 1/2",
        figure_seconds(["SI", "DI"], Fraction(1, 2), 2000, 201),
        lambda: render_figure(alpha="1/2", models=["SI", "DI"], n=2000),
    )
    yield ("table1 (30 × 10^6 steps, 36 cells)", "γ = 0.6", None, lambda: table1())


def main() -> None:
    worst_case("DI", alpha="1/3", gamma="1/2", n=10)  # load the kernels
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, one process")
    print("| operation at its limit | input | estimate (s) | measured (s) |")
    print("|---|---|---:|---:|")
    for name, inp, estimate, fn in rows():
        est = "—" if estimate is None else f"{estimate:.2f}"
        measured = "refused (estimate)" if fn is None else f"{timed(fn):.2f}"
        print(f"| {name} | {inp} | {est} | {measured} |", flush=True)


if __name__ == "__main__":
    main()
