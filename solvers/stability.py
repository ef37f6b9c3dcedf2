"""Exact stochastic stability of an attack (SPEC §6): static placements on any ring by a
dynamic program, state-dependent policies on small rings by resistance trees
(:mod:`solvers.resistance`), and ``validate`` over both.

Static placements: log-linear learning is a potential game with potential
φ(a;S) = W(a)/2 + Σ_{S_x} V(a_i,x) + Σ_{S_y} V(a_i,y), and the stochastically stable states are
its maximizers.  Around the ring, φ is a sum of link terms and agent terms, so fixing a_0
and sweeping i = 1..n−1 with the 2 states a_i finds, in O(n) exact integer steps (scaled by
q for α = p/q), the maximum of φ, the number of maximizers, and the least welfare among
them (η of the placement: the minimum over all SSS).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from .errors import InvalidInput
from .model import parse_alpha, parse_profile, potential
from .policies import KINDS, Policy
from .resistance import MAX_DYNAMIC_N, dynamic_stability

__all__ = ["StaticStability", "Validation", "static_stability", "validate", "check_policy"]


@dataclass(frozen=True)
class StaticStability:
    maximum: Fraction  # max_a φ(a;S)
    maximizers: int  # how many profiles attain it
    efficiency: Fraction  # least W/W_opt over the maximizers
    worst_profile: str  # a maximizer of least welfare


@dataclass(frozen=True)
class Validation:
    """Exact verdict on a profile under a policy."""

    method: str  # "potential-dp" or "resistance-trees"
    efficiency: Fraction  # η: least efficiency over the stochastically stable states
    target_stable: bool  # the profile is stochastically stable
    target_unique: bool  # ... and the only stochastically stable state
    stable_states: int  # number of stochastically stable states
    worst_profile: str


def _link(a: int, b: int, p: int, q: int) -> int:
    return 0 if a != b else (q + p if a == 0 else q)


def static_stability(n: int, alpha: Fraction, x_adversaries, y_adversaries) -> StaticStability:
    """Maximizers of φ(a;S) on the n-ring (arguments checked), exact."""
    p, q = alpha.numerator, alpha.denominator
    sx, sy = set(x_adversaries), set(y_adversaries)
    bonus = [[(q + p) if i in sx else 0, q if i in sy else 0] for i in range(n)]
    closed = []  # (phi, welfare, count, profile) for a_0 = x and a_0 = y
    for a0 in (0, 1):
        rows = [{a0: (bonus[0][a0], 0, 1, None)}]  # rows[i][c]: best prefix ending in c
        for i in range(1, n):
            rows.append({c: _merge([(phi + _link(b, c, p, q) + bonus[i][c], w + _link(b, c, p, q), cnt, b)
                                    for b, (phi, w, cnt, _) in rows[-1].items()]) for c in (0, 1)})
        phi, w, cnt, last = _merge([(phi + _link(c, a0, p, q), w + _link(c, a0, p, q), cnt, c)
                                    for c, (phi, w, cnt, _) in rows[-1].items()])
        closed.append((phi, w, cnt, _backtrack(rows, last)))
    phi, w, cnt, profile = _merge(closed)
    return StaticStability(Fraction(phi, q), cnt, Fraction(w, (q + p) * n), profile)


def _merge(cands):
    """Best (phi, welfare, count, back): max phi, then least welfare; counts of max phi add."""
    top = max(c[0] for c in cands)
    tied = [c for c in cands if c[0] == top]
    low = min(tied, key=lambda c: c[1])
    return (top, low[1], sum(c[2] for c in tied), low[3])


def _backtrack(rows, last) -> str:
    out, c = [], last
    for i in range(len(rows) - 1, -1, -1):
        out.append("x" if c == 0 else "y")
        if i:
            c = rows[i][c][3]
    return "".join(reversed(out))


def check_policy(policy: Policy, n: int) -> Policy:
    """Input checks of a policy on an n-ring (indices, one adversary per agent, target)."""
    if policy.kind not in KINDS:
        raise InvalidInput("policy", f"kind must be one of {', '.join(KINDS)}, got {policy.kind!r}")
    if policy.n != n:
        raise InvalidInput("policy", f"the policy is for {policy.n} agents, the profile has {n}")
    potential("x" * n, 0, x_adversaries=policy.x_adversaries, y_adversaries=policy.y_adversaries)
    if policy.target is not None:
        parse_profile(policy.target, n=n, field="policy.target")
    return policy


def validate(*, alpha: object, profile: str, policy: Policy, method: str = "exact") -> Validation:
    """Is ``profile`` stochastically stable under ``policy``, and what is η?  Exact.

    Static policies: the potential DP (any n ≥ 3).  State-dependent ones: recurrent classes,
    least resistances and stochastic potentials (Lemma 5.1), n ≤ MAX_DYNAMIC_N.
    """
    a = parse_alpha(alpha)
    prof = parse_profile(profile)
    if method != "exact":
        raise InvalidInput("method", f"only 'exact' is available, got {method!r}")
    pol = check_policy(policy, len(prof))
    if pol.kind == "static":
        st = static_stability(len(prof), a, pol.x_adversaries, pol.y_adversaries)
        phi = potential(prof, a, x_adversaries=pol.x_adversaries, y_adversaries=pol.y_adversaries)
        stable = phi == st.maximum
        return Validation("potential-dp", st.efficiency, stable, stable and st.maximizers == 1,
                          st.maximizers, st.worst_profile)
    if len(prof) > MAX_DYNAMIC_N:
        raise InvalidInput("profile", f"state-dependent policies are checked on rings of at most "
                           f"{MAX_DYNAMIC_N} agents, got {len(prof)}")
    return dynamic_stability(a, prof, pol)

