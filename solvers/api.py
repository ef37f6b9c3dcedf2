"""Public entry points: ``worst_case``, ``curve`` (and ``saturation`` from closed_form).

Inputs are checked here, once, with messages that name the argument; the solver modules
below trust their arguments.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction

from .closed_form import du_efficiency, su_converted_share, su_efficiency
from .errors import InvalidInput
from .exact import asymptotic_envelope
from .finite import MAX_FINITE_N, finite_worst_case
from .model import budget, parse_alpha, parse_gamma, parse_ring_size
from .segments import INFORMED_MODELS, parse_model, parse_ties

__all__ = ["METHODS", "MAX_CURVE_POINTS", "Pattern", "WorstCase", "Curve", "worst_case", "curve"]

METHODS = ("exact",)
MAX_CURVE_POINTS = 10_001


@dataclass(frozen=True)
class Pattern:
    """One ingredient of a worst-case profile.

    ``kind`` is "pattern" (an x-segment of ``lx`` then a y-segment of ``ly`` agents) or a
    limit: "long-x" / "long-y" (asymptotic: arbitrarily long segments; finite n: the
    all-x / all-y ring).  ``adversaries`` is the count one occurrence needs (None for an
    asymptotic limit), ``cost_per_agent`` the adversaries per agent it spends.
    Asymptotic results give ``share`` (fraction of agents), finite ones ``repetitions``.
    """

    kind: str
    lx: int | None
    ly: int | None
    adversaries: int | None
    x_adversaries: int | None
    y_adversaries: int | None
    cost_per_agent: Fraction
    share: Fraction | None = None
    repetitions: int | None = None


@dataclass(frozen=True)
class WorstCase:
    """The least efficiency an adversary of ``model`` can force, and how."""

    model: str
    alpha: Fraction
    gamma: Fraction
    k: int
    n: int | None
    ties: str
    method: str
    efficiency: Fraction
    patterns: tuple[Pattern, ...]
    policy: str
    budget: int | None  # ⌊γn⌋ for finite n
    adversaries_used: Fraction  # per agent (asymptotic) or a count (finite n)


def _check_k(k: object, model: str, n: int | None) -> int:
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise InvalidInput("k", f"must be an integer >= 1, got {k!r}")
    if model in INFORMED_MODELS and k != 1:
        raise InvalidInput("k", f"{model} is solved on rings (k = 1) only, got k = {k}")
    if n is not None and k > n // 2:
        raise InvalidInput("k", f"a {n}-ring is at most {n // 2}-connected, got k = {k}")
    return k


def _check_method(method: object) -> str:
    if method not in METHODS:
        raise InvalidInput("method", f"must be one of {', '.join(METHODS)}, got {method!r}")
    return method  # type: ignore[return-value]


def _check(model, alpha, gamma, k, n, ties, method):
    model = parse_model(model)
    alpha, gamma = parse_alpha(alpha), parse_gamma(gamma)
    if n is not None:
        n = parse_ring_size(n, maximum=MAX_FINITE_N)
        if model not in INFORMED_MODELS:
            raise InvalidInput("n", f"finite-n worst cases are solved for SI and DI; {model} is asymptotic only")
    return model, alpha, gamma, _check_k(k, model, n), n, parse_ties(ties), _check_method(method)


def worst_case(model: str, *, alpha: object, gamma: object, k: int = 1, n: int | None = None,
               ties: str = "adversary", method: str = "exact") -> WorstCase:
    """The exact worst-case efficiency of log-linear learning under attack.

    ``model`` ∈ {SI, DI, SU, DU}; ``n=None`` gives the n → ∞ bound (Theorems 2.1, 2.2, 3.1,
    3.2, exact infimum), an integer n the exact minimum on the n-ring with budget ⌊γn⌋.
    """
    model, alpha, gamma, k, n, ties, method = _check(model, alpha, gamma, k, n, ties, method)
    args = dict(model=model, alpha=alpha, gamma=gamma, k=k, n=n, ties=ties, method=method)
    if model == "SU":
        return WorstCase(**args, **_su(alpha, gamma, k))
    if model == "DU":
        return WorstCase(**args, **_du(alpha, gamma, k))
    if n is None:
        return WorstCase(**args, **_asymptotic(model, alpha, gamma, ties))
    return WorstCase(**args, **_finite(model, alpha, gamma, n, ties))


def _limit(kind: str, cost: Fraction, share: Fraction) -> Pattern:
    return Pattern(kind, None, None, None, None, None, cost, share=share)


def _no_attack(n: int | None = None) -> dict:
    pat = _limit("long-x", Fraction(0), Fraction(1))
    if n is not None:
        pat = Pattern("long-x", None, None, 0, 0, 0, Fraction(0), repetitions=1)
    return dict(efficiency=Fraction(1), patterns=(pat,), policy="none", budget=None,
                adversaries_used=Fraction(0))


def _su(alpha, gamma, k) -> dict:
    f = su_converted_share(alpha, gamma, k)
    if f == 0:
        return _no_attack()
    pats = (_limit("long-y", Fraction(1), f),)
    if f < 1:
        pats += (_limit("long-x", k * alpha, 1 - f),)
    return dict(efficiency=su_efficiency(alpha, gamma, k), patterns=pats, policy="su-arrangement",
                budget=None, adversaries_used=gamma)


def _du(alpha, gamma, k) -> dict:
    eff = du_efficiency(alpha, gamma, k)
    if eff == 1:
        return _no_attack()
    return dict(efficiency=eff, patterns=(_limit("long-y", Fraction(0), Fraction(1)),),
                policy="random-uninformed", budget=None, adversaries_used=Fraction(0))


def _asymptotic(model, alpha, gamma, ties) -> dict:
    if gamma == 0:
        return _no_attack()
    value, used = asymptotic_envelope(model, alpha, ties).evaluate(gamma)
    if value == 1 + alpha:
        return _no_attack()
    pats = []
    for vertex, share in used:
        pc = vertex.pattern
        if pc is None:
            pats.append(_limit(vertex.kind, vertex.cost, share))
        else:
            pats.append(Pattern("pattern", pc.lx, pc.ly, pc.adversaries, pc.x_adversaries,
                                pc.y_adversaries, vertex.cost, share=share))
    spent = sum((v.cost * s for v, s in used), Fraction(0))
    policy = "static" if model == "SI" else "aggressive"
    return dict(efficiency=value / (1 + alpha), patterns=tuple(pats), policy=policy, budget=None,
                adversaries_used=spent)


def _finite(model, alpha, gamma, n, ties) -> dict:
    b = budget(gamma, n)
    res = finite_worst_case(model, alpha, b, n, ties)
    if res.shape == "all-x":
        return {**_no_attack(n), "budget": b}
    if res.shape == "all-y":
        pats = (Pattern("long-y", None, None, res.adversaries, 0, res.adversaries,
                        Fraction(res.adversaries, n), repetitions=1),)
    else:
        pats = tuple(Pattern("pattern", pc.lx, pc.ly, pc.adversaries, pc.x_adversaries, pc.y_adversaries,
                             Fraction(pc.adversaries, pc.length), repetitions=r) for pc, r in res.patterns)
    return dict(efficiency=res.efficiency, patterns=pats, policy=res.policy, budget=b,
                adversaries_used=Fraction(res.adversaries))


@dataclass(frozen=True)
class Curve:
    """Worst-case efficiency along γ (Figure 1's data for one model)."""

    model: str
    alpha: Fraction
    k: int
    n: int | None
    ties: str
    gammas: tuple[Fraction, ...]
    efficiencies: tuple[Fraction, ...]


def curve(model: str, *, alpha: object, gammas: Iterable[object], k: int = 1, n: int | None = None,
          ties: str = "adversary", method: str = "exact") -> Curve:
    """``worst_case(...).efficiency`` at every γ of ``gammas`` (at most MAX_CURVE_POINTS)."""
    grid = list(gammas) if not isinstance(gammas, (str, bytes)) else None
    if grid is None or not grid:
        raise InvalidInput("gammas", "expected a non-empty list of rationals in [0, 1]")
    if len(grid) > MAX_CURVE_POINTS:
        raise InvalidInput("gammas", f"at most {MAX_CURVE_POINTS} points, got {len(grid)}")
    parsed = []
    for i, g in enumerate(grid):
        try:
            parsed.append(parse_gamma(g))
        except InvalidInput as err:
            raise InvalidInput(f"gammas[{i}]", err.reason) from None
    results = [worst_case(model, alpha=alpha, gamma=g, k=k, n=n, ties=ties, method=method) for g in parsed]
    first = results[0]
    return Curve(first.model, first.alpha, first.k, first.n, first.ties, tuple(parsed),
                 tuple(r.efficiency for r in results))
