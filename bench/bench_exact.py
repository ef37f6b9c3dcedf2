"""Per-query time of the exact asymptotic solver vs the paper's bounded all-pairs search.

Run: make bench   (or .venv/bin/python bench/bench_exact.py [--reps R])
For each α (denominators 10 … 10000) the exact solver runs uncached (the envelope cache is
cleared before every query); the baseline, in the same process, enumerates every pattern
with lx, ly ≤ 30 and every pair of them, as the paper's Figure 1 did (with its bound).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from fractions import Fraction

from solvers import worst_case
from solvers.ring.exact import asymptotic_envelope
from solvers.ring.segments import pattern_cost, pattern_half_welfare

ALPHAS = [
    Fraction(3, 10),
    Fraction(37, 100),
    Fraction(1, 100),
    Fraction(377, 1000),
    Fraction(3777, 10000),
    Fraction(1, 10000),
    Fraction(9999, 10000),
]
GAMMA = Fraction(3, 5)


def paper_all_pairs(alpha: Fraction, gamma: Fraction, bound: int = 30) -> Fraction:
    """min over single patterns and pairs (lengths ≤ bound) mixed to spend ≤ γ per agent."""
    pts = []
    for lx in range(1, bound + 1):
        for ly in range(1, bound + 1):
            pc = pattern_cost("SI", lx, ly, alpha, "adversary")
            if pc is not None:
                pts.append((Fraction(pc.adversaries, pc.length), pattern_half_welfare(lx, ly, alpha) / pc.length))
    best = 1 + alpha
    cheap = [(x, y) for x, y in pts if x <= gamma]
    dear = [(x, y) for x, y in pts if x > gamma]
    for xa, ya in cheap:
        best = min(best, ya)
        for xb, yb in dear:
            w = (xb - gamma) / (xb - xa)
            best = min(best, w * ya + (1 - w) * yb)
    return best / (1 + alpha)


def time_exact(alpha: Fraction, reps: int) -> tuple[float, Fraction]:
    samples = []
    for _ in range(reps):
        asymptotic_envelope.cache_clear()
        t0 = time.perf_counter()
        value = worst_case("SI", alpha=alpha, gamma=GAMMA, method="exact").efficiency
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples), value


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--reps", type=int, default=20)
    args = parser.parse_args()
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, γ = {GAMMA}, SI")
    print(
        f"{'alpha':>11} {'denominator':>11} {'exact ms':>10} {'pairs≤30 ms':>12} {'speed-up':>9}"
        "  exact value vs bounded"
    )
    for alpha in ALPHAS:
        t_exact, exact = time_exact(alpha, args.reps)
        t0 = time.perf_counter()
        bounded = paper_all_pairs(alpha, GAMMA)
        t_pairs = time.perf_counter() - t0
        gap = "equal" if bounded == exact else f"{float(exact):.6f} < {float(bounded):.6f}"
        assert exact <= bounded
        print(
            f"{str(alpha):>11} {alpha.denominator:>11} {t_exact * 1e3:>10.3f} {t_pairs * 1e3:>12.1f} "
            f"{t_pairs / t_exact:>8.0f}×  {gap}"
        )


if __name__ == "__main__":
    main()
