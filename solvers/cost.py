"""Up-front estimates of solve time, so that work that cannot finish in time is refused at
once (naming the field that makes it long) instead of running into a time limit.

The constants are upper fits to the times measured by ``bench/bench_limits.py`` on the
reference machine (2-core Xeon VM, see ``docs/limits.md``), where the same script prints
each estimate beside the measured time.  They err on the long side: an estimate is a
reason to refuse, not a promise.
"""

from __future__ import annotations

from fractions import Fraction

from .errors import InvalidInput

__all__ = ["worst_case_seconds", "curve_seconds", "figure_seconds", "simulation_seconds", "check_time"]

_MILP_BASE, _MILP_PER_Q = 0.05, 8e-7  # column generation, one family (SI or DI)
_EXACT_BASE, _EXACT_PER_P = 0.01, 3e-6  # SI envelope: ~2·min(p+1, q) candidate lengths per x-run
_FINITE_AT_2000 = 1.0  # the finite DP or ILP at n = 2000, one family; grows as n²
_CURVE_POINT = 2e-4  # one more γ on a computed envelope


def _milp_family(alpha: Fraction) -> float:
    return _MILP_BASE + _MILP_PER_Q * alpha.denominator


def _exact_family(alpha: Fraction) -> float:
    return _EXACT_BASE + _EXACT_PER_P * min(alpha.numerator + 1, alpha.denominator)


def _finite(n: int) -> float:
    return 0.01 + _FINITE_AT_2000 * (n / 2000) ** 2


def worst_case_seconds(model: str, alpha: Fraction, n: int | None, method: str, cross_check: bool = False) -> float:
    """Estimated seconds of one ``worst_case`` (arguments already checked)."""
    if model in ("SU", "DU"):
        return 0.001
    families = 2 if model == "DI" else 1
    if n is not None:
        solves = 1 + (method != "exact" and cross_check)
        return families * solves * _finite(n)
    exact = _exact_family(alpha) + (0.01 if model == "DI" else 0.0)  # DI's own envelope has 2 candidates
    if method == "exact":
        return exact
    return families * _milp_family(alpha) + (exact if cross_check else 0.0)


_STEP = 1e-8  # one simulated revision step (bench_simulate: about 10⁸ steps/s)


def simulation_seconds(steps: int, replicas: int) -> float:
    """A rough estimate of a simulation's seconds (steps where no one changes are skipped,
    so real runs are often shorter); the synchronous service judges simulations by their
    measured pace instead."""
    return _STEP * steps * replicas + 0.01


def curve_seconds(model: str, alpha: Fraction, n: int | None, method: str, points: int) -> float:
    """Estimated seconds of ``curve`` over ``points`` values of γ."""
    if method != "exact":
        return points * worst_case_seconds(model, alpha, n, method)
    if model in ("SU", "DU"):
        return points * 1e-4
    families = 2 if model == "DI" else 1
    once = families * _finite(n) * 1.2 if n is not None else _exact_family(alpha) + 0.01 * (families - 1)
    return once + points * families * _CURVE_POINT


def figure_seconds(models, alpha: Fraction, n: int | None, points: int) -> float:
    """Estimated seconds of the figure: one exact curve per model, plus drawing."""
    return 0.3 + sum(
        curve_seconds(
            m,
            alpha,
            n if m in ("SI", "DI") else None,
            "exact",
            n + 1 if n is not None and m in ("SI", "DI") else points,
        )
        for m in models
    )


def check_time(estimate: float, limit: float, field: str, hint: str) -> None:
    """Refuse (InvalidInput on ``field``) work estimated to take longer than ``limit`` s."""
    if estimate > limit:
        raise InvalidInput(field, f"estimated {estimate:.3g} s, over the {limit:g} s limit; {hint}")
