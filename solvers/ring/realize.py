"""Turn a worst case into a concrete attack on an n-ring (docs/methods.md).

- SI: the finite-n worst profile (x^lx y^ly blocks in order, starting at agent 0) with the
  W1 ∪ W2 placement of the proof of Step 1 on every y-segment (W1 = {t : ⌊α(t+1)⌋ > ⌊αt⌋},
  W2 = {first, w, last}, padded to the count docs/model.md asks) and x-adversaries on the ends
  of x-segments; all-y: the W1 spread over the ring, padded.
- DI: the same profile with the aggressive policy of Definition 3 (or the frontier / all-y
  policies, or the static placement, whichever the finite worst case used).
- SU: Theorem 2.1's arrangement: y-adversaries on every agent of a block of f agents and the
  rest spread evenly; the uninformed adversary does not choose, so f is the one that leaves
  the highest η (f = 0 is the even spread).  η by the potential DP.
- DU: a policy of Π* (Theorem 2.2): B−1 static y-adversaries spread evenly (T) and one drawn
  at random among the others at every step.  Under it all-x and all-y are the only recurrent
  classes, ρ(all-x → all-y) = 1+2α and ρ(all-y → all-x) = 2 + (|T|−1)(1−α) (2 if T = ∅),
  checked by resistance trees in the tests; η = 1/(1+α) iff ρ_xy ≤ ρ_yx, else 1.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import TypedDict

import numpy as np

from ..api import worst_case
from .finite import MAX_FINITE_N, FiniteWorstCase, parse_offensive
from .placement import layout_patterns, spread, static_placement, y_segment_placement
from ..model import budget, parse_alpha, parse_gamma, parse_ring_size
from .policies import Policy, place, policy_arrays, target_segments
from .segments import PatternCost, parse_model, parse_ties, x_segment_cost
from .stability import static_stability

__all__ = ["RingAttack", "realize", "spread", "y_segment_placement"]


@dataclass(frozen=True)
class RingAttack:
    """A concrete attack: the target profile, who is influenced, and the exact η."""

    model: str
    alpha: Fraction
    gamma: Fraction
    n: int
    ties: str
    profile: str  # the target: the worst case's patterns laid out in order from agent 0
    x_at_target: tuple[int, ...]  # where the policy puts x-adversaries when the ring is at the target
    y_at_target: tuple[int, ...]  # (a static policy: always; its lists are policy.x/y_adversaries)
    policy: Policy
    budget: int
    adversaries_used: int
    efficiency: Fraction
    offensive: str = "counted"  # DI: "free" when the offensive adversary is beyond the budget


class _Head(TypedDict):
    """The fields of a :class:`RingAttack` that come from the call."""

    model: str
    alpha: Fraction
    gamma: Fraction
    n: int
    ties: str
    budget: int
    offensive: str


def _di_policy(alpha, n, ties, res) -> tuple[str, Policy]:
    if res.shape == "all-y":
        kind = "frontier" if res.policy == "frontier" else "aggressive-all-y"
        return "y" * n, Policy(kind, n, target="y" * n, budget=res.adversaries)
    profile, _ = layout_patterns(res.patterns)
    segments = target_segments(profile)
    single = sum(t == 0 for *_, t in segments) == 1
    defend = tuple(
        t == 0 and x_segment_cost("DI", length, alpha, ties, single=single) == 2 for _, length, t in segments
    )
    return profile, Policy("aggressive", n, target=profile, defend=defend, budget=res.adversaries)


def _su(alpha, n, b) -> tuple[str, Policy, Fraction]:
    best = None
    for f in range(b + 1):
        ys = list(range(f)) + spread(b - f, f, n - f)
        st = static_stability(n, alpha, [], ys)
        if best is None or st.efficiency > best[2]:
            best = (st.worst_profile, Policy("static", n, y_adversaries=tuple(ys), budget=b), st.efficiency)
    assert best is not None  # b >= 0: at least f = 0
    return best


def _du(alpha, n, b, ties) -> tuple[str, Policy, Fraction]:
    if b == 0:
        return "x" * n, Policy("static", n), Fraction(1)
    t = spread(b - 1, 0, n)
    rho_xy = 1 + 2 * alpha
    rho_yx = 2 + (len(t) - 1) * (1 - alpha) if t else Fraction(2)
    holds = rho_xy <= rho_yx if ties == "adversary" else rho_xy < rho_yx
    policy = Policy("random-uninformed", n, y_adversaries=tuple(t), random_count=1, budget=b)
    return ("y" * n, policy, 1 / (1 + alpha)) if holds else ("x" * n, policy, Fraction(1))


def realize(
    model: str, *, alpha: object, gamma: object, n: int, ties: str = "adversary", offensive: str = "counted"
) -> RingAttack:
    """The worst-case attack on the n-ring, built explicitly (see the module docstring);
    ``offensive="free"`` (DI) lets the dynamic policy use ⌊γn⌋ + 1 adversaries."""
    model = parse_model(model)
    a, g = parse_alpha(alpha), parse_gamma(gamma)
    n = parse_ring_size(n, maximum=MAX_FINITE_N)
    ties = parse_ties(ties)
    offensive = parse_offensive(offensive, model, n)
    b = budget(g, n)
    head = _Head(model=model, alpha=a, gamma=g, n=n, ties=ties, budget=b, offensive=offensive)
    if model == "SU":
        profile, policy, eff = _su(a, n, b)
        return RingAttack(
            **head,
            profile=profile,
            x_at_target=(),
            y_at_target=policy.y_adversaries,
            policy=policy,
            adversaries_used=b,
            efficiency=eff,
        )
    if model == "DU":
        profile, policy, eff = _du(a, n, b, ties)
        return RingAttack(
            **head,
            profile=profile,
            x_at_target=(),
            y_at_target=policy.y_adversaries,
            policy=policy,
            adversaries_used=policy.budget,
            efficiency=eff,
        )
    res = _as_finite(worst_case(model, alpha=a, gamma=g, n=n, ties=ties, offensive=offensive))
    if model == "SI" or res.policy in ("static", "none"):
        profile, xs, ys = static_placement(a, n, ties, res)
        policy = Policy("static", n, tuple(xs), tuple(ys), budget=len(xs) + len(ys))
        return RingAttack(
            **head,
            profile=profile,
            x_at_target=tuple(xs),
            y_at_target=tuple(ys),
            policy=policy,
            adversaries_used=len(xs) + len(ys),
            efficiency=res.efficiency,
        )
    profile, policy = _di_policy(a, n, ties, res)
    x_at, y_at = _placement_at(profile, policy)
    return RingAttack(
        **head,
        profile=profile,
        x_at_target=x_at,
        y_at_target=y_at,
        policy=policy,
        adversaries_used=res.adversaries,
        efficiency=res.efficiency,
    )


def _as_finite(wc) -> FiniteWorstCase:
    """The finite result of ``worst_case`` in the layout realize builds from (same patterns,
    same order: what worst_case prints is what realize lays out)."""
    if wc.policy == "none":
        return FiniteWorstCase(wc.efficiency, "all-x", (), 0, "none")
    if wc.patterns[0].kind == "long-y":
        return FiniteWorstCase(wc.efficiency, "all-y", (), wc.adversaries_used, wc.policy)
    pats = tuple((PatternCost(p.lx, p.ly, p.x_adversaries, p.y_adversaries), p.repetitions) for p in wc.patterns)
    return FiniteWorstCase(wc.efficiency, "patterns", pats, wc.adversaries_used, wc.policy)


def _placement_at(profile: str, policy: Policy) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The placement the policy uses when the ring is at its target."""
    state = np.array([0 if c == "x" else 1 for c in profile], np.uint8)
    ox, oy = np.zeros(len(profile), np.uint8), np.zeros(len(profile), np.uint8)
    place(state, *policy_arrays(policy), ox, oy)
    return tuple(int(i) for i in np.flatnonzero(ox)), tuple(int(i) for i in np.flatnonzero(oy))
