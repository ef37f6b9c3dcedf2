"""The game on a ring: exact rationals, profiles, welfare, efficiency, potential.

Paper §1: agents on a ring play x or y; a coordinated x–x link pays 1+α to each end, a y–y
link pays 1, a mixed link pays 0.  W(a) = Σ_i U_i(a) counts every link twice, so
W(a)/2 = (1+α)·#xx + #yy and W_opt = 2(1+α)·n on an n-ring (n links).
Static adversaries S_x, S_y (disjoint, one per agent) give the potential (§4)
φ(a;S) = W(a)/2 + (1+α)·|{i∈S_x : a_i=x}| + |{i∈S_y : a_i=y}|.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from numbers import Rational

from .errors import InvalidInput

__all__ = [
    "MIN_RING",
    "MAX_ALPHA_DENOMINATOR",
    "to_rational",
    "parse_alpha",
    "parse_gamma",
    "parse_ring_size",
    "parse_profile",
    "half_welfare",
    "welfare",
    "efficiency",
    "potential",
    "budget",
]

MIN_RING = 3
MAX_ALPHA_DENOMINATOR = 10**6


def to_rational(value: object, *, field: str) -> Fraction:
    """Read ``value`` as an exact rational.

    Accepted: ``Fraction``/integers, ``"p/q"``, decimal strings (``"0.3"``, ``"1e-2"``) and
    floats, which are read as the shortest decimal they print as (``0.3`` → 3/10).
    Booleans, NaN, infinities and anything else raise :class:`InvalidInput`.
    """
    if isinstance(value, bool):
        raise InvalidInput(field, "expected a rational number, got a boolean")
    if isinstance(value, Rational):
        return Fraction(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InvalidInput(field, f"expected a finite number, got {value!r}")
        return Fraction(Decimal(repr(value)))
    if isinstance(value, str):
        return _parse_rational_text(value.strip(), field=field)
    raise InvalidInput(field, f"expected a rational number, got {type(value).__name__}")


def _parse_rational_text(text: str, *, field: str) -> Fraction:
    if "/" in text:
        num, _, den = text.partition("/")
        try:
            p, q = int(num.strip()), int(den.strip())
        except ValueError:
            raise InvalidInput(field, f"expected 'p/q' with integers p and q, got {text!r}") from None
        if q == 0:
            raise InvalidInput(field, f"zero denominator in {text!r}")
        return Fraction(p, q)
    try:
        dec = Decimal(text)
    except InvalidOperation:
        raise InvalidInput(field, f"expected a rational like '3/10' or '0.3', got {text!r}") from None
    if not dec.is_finite():
        raise InvalidInput(field, f"expected a finite number, got {text!r}")
    return Fraction(dec)


def parse_alpha(value: object) -> Fraction:
    """α ∈ [0, 1): the x–x bonus (paper §1; α ≥ 1 leaves no attack, footnote of Thm 2.1)."""
    alpha = to_rational(value, field="alpha")
    if not 0 <= alpha < 1:
        raise InvalidInput("alpha", f"must satisfy 0 <= alpha < 1, got {alpha}")
    if alpha.denominator > MAX_ALPHA_DENOMINATOR:
        raise InvalidInput(
            "alpha", f"denominator at most {MAX_ALPHA_DENOMINATOR} (exact work grows with it), got {alpha}"
        )
    return alpha


def parse_gamma(value: object) -> Fraction:
    """γ ∈ [0, 1]: the fraction of agents the adversary may influence."""
    gamma = to_rational(value, field="gamma")
    if not 0 <= gamma <= 1:
        raise InvalidInput("gamma", f"must satisfy 0 <= gamma <= 1, got {gamma}")
    return gamma


def parse_ring_size(value: object, *, field: str = "n", maximum: int | None = None) -> int:
    """An integer ring size n ≥ 3 (and ≤ ``maximum`` when given)."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise InvalidInput(field, f"expected an integer, got {type(value).__name__}")
    if value < MIN_RING:
        raise InvalidInput(field, f"a ring needs at least {MIN_RING} agents, got {value}")
    if maximum is not None and value > maximum:
        raise InvalidInput(field, f"at most {maximum} agents are supported, got {value}")
    return value


def parse_profile(profile: object, *, n: int | None = None, field: str = "profile") -> str:
    """A ring profile: a string of ``x``/``y`` of length ≥ 3 (and exactly ``n`` if given)."""
    if not isinstance(profile, str):
        raise InvalidInput(field, f"expected a string of 'x'/'y', got {type(profile).__name__}")
    bad = set(profile) - {"x", "y"}
    if bad:
        raise InvalidInput(field, f"only 'x' and 'y' are allowed, found {sorted(bad)!r}")
    if len(profile) < MIN_RING:
        raise InvalidInput(field, f"a ring needs at least {MIN_RING} agents, got {len(profile)}")
    if n is not None and len(profile) != n:
        raise InvalidInput(field, f"expected {n} agents, got {len(profile)}")
    return profile


def _link_value(a: str, b: str, alpha: Fraction) -> Fraction:
    if a != b:
        return Fraction(0)
    return 1 + alpha if a == "x" else Fraction(1)


def half_welfare(profile: str, alpha: Fraction) -> Fraction:
    """W(a)/2: the payoff of every link of the ring counted once."""
    n = len(profile)
    return sum((_link_value(profile[i], profile[(i + 1) % n], alpha) for i in range(n)), Fraction(0))


def welfare(profile: str, alpha: object) -> Fraction:
    """W(a) = Σ_i U_i(a) on the ring (eq. W)."""
    a = parse_alpha(alpha)
    return 2 * half_welfare(parse_profile(profile), a)


def efficiency(profile: str, alpha: object) -> Fraction:
    """W(a)/W_opt with W_opt = W(all-x) = 2(1+α)n (eq. eff, for one profile)."""
    a = parse_alpha(alpha)
    p = parse_profile(profile)
    return half_welfare(p, a) / ((1 + a) * len(p))


def potential(
    profile: str, alpha: object, *, x_adversaries: Iterable[int] = (), y_adversaries: Iterable[int] = ()
) -> Fraction:
    """φ(a;S) = W(a)/2 + Σ_{S_x} V(a_i,x) + Σ_{S_y} V(a_i,y) (§4), S_x ∩ S_y = ∅."""
    a = parse_alpha(alpha)
    p = parse_profile(profile)
    sx, sy = _placement(x_adversaries, y_adversaries, len(p))
    bonus = sum(1 + a for i in sx if p[i] == "x") + sum(1 for i in sy if p[i] == "y")
    return half_welfare(p, a) + bonus


def _placement(xs: Iterable[int], ys: Iterable[int], n: int) -> tuple[set[int], set[int]]:
    sets = []
    for name, idx in (("x_adversaries", xs), ("y_adversaries", ys)):
        items = list(idx)
        for i in items:
            if isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < n:
                raise InvalidInput(name, f"agent indices must be integers in [0, {n}), got {i!r}")
        if len(set(items)) != len(items):
            raise InvalidInput(name, "an agent can carry at most one adversary")
        sets.append(set(items))
    if sets[0] & sets[1]:
        raise InvalidInput("y_adversaries", "an agent can carry at most one adversary (also in x_adversaries)")
    return sets[0], sets[1]


def budget(gamma: Fraction, n: int) -> int:
    """⌊γn⌋: the number of agents the adversary may influence on an n-ring."""
    return math.floor(gamma * n)
