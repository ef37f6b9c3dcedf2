"""A ring worst case's fields: the asymptotic envelope or the finite-n solvers, and the
closed forms of SU and DU, turned into :class:`~solvers.results.WorstCase`'s fields.

The MILP's certificate is cross-checked against the exact method when asked
(:func:`checked_certificate`); DI takes the better of its aggressive envelope and SI's (a
static policy is a dynamic one).
"""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction
from typing import NotRequired, TypedDict

from ..certificate import Certificate, Status
from ..model import budget
from ..results import Pattern
from .closed_form import du_efficiency, su_converted_share, su_efficiency
from .exact import asymptotic_envelope
from .finite import FiniteWorstCase, finite_worst_case
from .milp_finite import solve_finite

__all__ = [
    "RingFields",
    "asymptotic_fields",
    "checked_certificate",
    "du_fields",
    "finite_fields",
    "finite_result_fields",
    "limit_pattern",
    "no_attack_fields",
    "segment_pattern",
    "su_fields",
    "trivial_certificate",
]


class RingFields(TypedDict):
    """The fields of a ring's :class:`~solvers.results.WorstCase` that its solver gives
    (the others, model to ties and method, come from the call)."""

    efficiency: Fraction
    patterns: tuple[Pattern, ...]
    policy: str
    budget: int | None
    adversaries_per_agent: Fraction
    adversaries_used: int | None
    certificate: NotRequired[Certificate | None]
    offensive_adversaries: NotRequired[int]


def limit_pattern(kind: str, cost: Fraction, share: Fraction) -> Pattern:
    return Pattern(kind, None, None, None, None, None, cost, share=share)


def segment_pattern(pc, cost: Fraction, **where) -> Pattern:
    """A segment pattern's entry (its lengths and adversaries) with its cost per agent and
    ``share`` (n → ∞) or ``repetitions`` (finite n)."""
    return Pattern("pattern", pc.lx, pc.ly, pc.adversaries, pc.x_adversaries, pc.y_adversaries, cost, **where)


def no_attack_fields(n: int | None = None) -> RingFields:
    pat = limit_pattern("long-x", Fraction(0), Fraction(1))
    if n is not None:
        pat = Pattern("long-x", None, None, 0, 0, 0, Fraction(0), repetitions=1)
    return RingFields(
        efficiency=Fraction(1),
        patterns=(pat,),
        policy="none",
        budget=None,
        adversaries_per_agent=Fraction(0),
        adversaries_used=None if n is None else 0,
    )


def su_fields(alpha: Fraction, gamma: Fraction, k: int) -> RingFields:
    f = su_converted_share(alpha, gamma, k)
    if f == 0:
        return no_attack_fields()
    pats: tuple[Pattern, ...] = (limit_pattern("long-y", Fraction(1), f),)
    if f < 1:
        pats += (limit_pattern("long-x", k * alpha, 1 - f),)
    return RingFields(
        efficiency=su_efficiency(alpha, gamma, k),
        patterns=pats,
        policy="su-arrangement",
        budget=None,
        adversaries_per_agent=gamma,
        adversaries_used=None,
    )


def du_fields(alpha: Fraction, gamma: Fraction, k: int) -> RingFields:
    eff = du_efficiency(alpha, gamma, k)
    if eff == 1:
        return no_attack_fields()
    return RingFields(
        efficiency=eff,
        patterns=(limit_pattern("long-y", Fraction(0), Fraction(1)),),
        policy="random-uninformed",
        budget=None,
        adversaries_per_agent=Fraction(0),
        adversaries_used=None,
    )


def checked_certificate(cert: Certificate, exact_value: Fraction | None, value: Fraction) -> Certificate:
    """Record the exact method's efficiency; a disagreement makes the result ``failed``."""
    if exact_value is None:
        return cert
    status, message = cert.status, cert.message
    if status is Status.OPTIMAL and exact_value != value:
        status, message = Status.FAILED, f"cross-check: exact method gives {exact_value}"
    bound = cert.lower_bound if status is Status.OPTIMAL or status is cert.status else None
    return replace(cert, status=status, message=message, cross_check=exact_value, lower_bound=bound)


def trivial_certificate(message: str) -> Certificate:
    return Certificate("milp", Status.OPTIMAL, (), 0.0, 0, 0, 0.0, 0.0, message, lower_bound=Fraction(1))


def _solve_family(family, alpha, gamma, ties, method, time_limit, cross_check):
    """(E(γ), mix, certificate) of one envelope (SI static or DI aggressive)."""
    if method == "exact":
        value, used = asymptotic_envelope(family, alpha, ties).evaluate(gamma)
        return value, used, None
    from .milp import solve_asymptotic  # Pyomo loads only for the MILP

    sol = solve_asymptotic(family, alpha, gamma, ties, time_limit=time_limit)
    exact = asymptotic_envelope(family, alpha, ties).evaluate(gamma)[0] if cross_check else None
    cert = checked_certificate(sol.certificate, None if exact is None else exact / (1 + alpha), sol.value / (1 + alpha))
    return sol.value, sol.mix, cert


def _least_bound(*bounds: Fraction | None) -> Fraction | None:
    known = [b for b in bounds if b is not None]
    return min(known) if len(known) == len(bounds) else None


def _best_family(model, alpha, gamma, ties, method, time_limit, cross_check):
    """SI: its envelope.  DI: the lower of its aggressive envelope and SI's (a static policy
    is a dynamic one); a certificate is optimal only if both solves are, and its lower
    bound is the lesser of the two."""
    value, used, cert = _solve_family(model, alpha, gamma, ties, method, time_limit, cross_check)
    if model == "SI":
        return "SI", value, used, cert
    si_value, si_used, si_cert = _solve_family("SI", alpha, gamma, ties, method, time_limit, cross_check)
    if cert is not None:
        bound = _least_bound(cert.lower_bound, si_cert.lower_bound)
        cert, si_cert = replace(cert, lower_bound=bound), replace(si_cert, lower_bound=bound)
        if si_cert.status is not Status.OPTIMAL:
            cert = replace(cert, status=si_cert.status, message=f"SI part: {si_cert.message}")
    if si_value < value:
        note = "static SI placement beats the aggressive policy"
        merged = None if cert is None else replace(si_cert, status=cert.status, message=cert.message or note)
        return "SI", si_value, si_used, merged
    return "DI", value, used, cert


def asymptotic_fields(
    model: str,
    alpha: Fraction,
    gamma: Fraction,
    n: int | None,
    ties: str,
    method: str,
    time_limit: float,
    cross_check: bool,
) -> RingFields:
    if gamma == 0:
        cert = trivial_certificate("gamma = 0: no adversary, nothing to solve")
        cert = checked_certificate(cert, Fraction(1) if cross_check else None, Fraction(1))
        return {**no_attack_fields(), "certificate": cert if method == "milp" else None}
    family, value, used, cert = _best_family(model, alpha, gamma, ties, method, time_limit, cross_check)
    if value == 1 + alpha:
        return {**no_attack_fields(), "certificate": cert}
    pats = []
    for vertex, share in used:
        pc = vertex.pattern
        if pc is None:
            pats.append(limit_pattern(vertex.kind, vertex.cost, share))
        else:
            pats.append(segment_pattern(pc, vertex.cost, share=share))
    spent = sum((v.cost * s for v, s in used), Fraction(0))
    policy = "static" if family == "SI" else "aggressive"
    return RingFields(
        efficiency=value / (1 + alpha),
        patterns=tuple(pats),
        policy=policy,
        budget=None,
        adversaries_per_agent=spent,
        adversaries_used=None,
        certificate=cert,
    )


def finite_fields(
    model: str,
    alpha: Fraction,
    gamma: Fraction,
    n: int,
    ties: str,
    method: str,
    time_limit: float,
    cross_check: bool,
) -> RingFields:
    b = budget(gamma, n)
    cert = None
    if method == "milp":
        res, cert = solve_finite(model, alpha, b, n, ties, time_limit=time_limit)
        exact = finite_worst_case(model, alpha, b, n, ties).efficiency if cross_check else None
        cert = checked_certificate(cert, exact, res.efficiency)
    else:
        res = finite_worst_case(model, alpha, b, n, ties)
    return finite_result_fields(res, n, b, cert)


def finite_result_fields(res: FiniteWorstCase, n: int, b: int, cert: Certificate | None) -> RingFields:
    if res.shape == "all-x":
        return {**no_attack_fields(n), "budget": b, "certificate": cert}
    offensive = 1 if res.policy == "aggressive" else 0
    if res.shape == "all-y":
        held = res.adversaries - offensive
        pats: tuple[Pattern, ...] = (Pattern("long-y", None, None, held, 0, held, Fraction(held, n), repetitions=1),)
    else:
        pats = tuple(segment_pattern(pc, Fraction(pc.adversaries, pc.length), repetitions=r) for pc, r in res.patterns)
    return RingFields(
        efficiency=res.efficiency,
        patterns=pats,
        policy=res.policy,
        budget=b,
        adversaries_per_agent=Fraction(res.adversaries, n),
        adversaries_used=res.adversaries,
        offensive_adversaries=offensive,
        certificate=cert,
    )
