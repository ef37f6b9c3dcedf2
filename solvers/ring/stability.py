"""Exact stochastic stability of an attack (docs/methods.md): static placements on any ring by a
dynamic program, state-dependent policies on small rings by resistance trees
(:mod:`solvers.ring.resistance`), and ``validate`` over both.

Static placements (any n; integers scaled by q must stay below 2^62, i.e. (q+p)·n·3 < 2^62):
log-linear learning is a potential game with potential
φ(a;S) = W(a)/2 + Σ_{S_x} V(a_i,x) + Σ_{S_y} V(a_i,y), and the stochastically stable states are
its maximizers.  Around the ring, φ is a sum of link terms and agent terms, so fixing a_0
and sweeping i = 1..n−1 with the 2 states a_i finds, in O(n) exact integer steps (scaled by
q for α = p/q), the maximum of φ, the number of maximizers, and the least welfare among
them (η of the placement: the minimum over all SSS).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numba as nb
import numpy as np

from ..errors import InvalidInput
from ..model import parse_alpha, parse_profile, potential
from .policies import KINDS, Policy, target_segments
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


_COUNT_CAP = 1 << 62  # maximizer counts saturate here (only "one" or "several" matters)


@nb.njit(cache=True)
def _link(a, b, p, q):
    return 0 if a != b else (q + p if a == 0 else q)


@nb.njit(cache=True)
def _saturating_add(a, b):
    return _COUNT_CAP if a >= _COUNT_CAP - b else a + b


@nb.njit(cache=True)
def _static_dp(n, p, q, bonus_x, bonus_y):
    """(max φ, least welfare among maximizers, #maximizers, a worst maximizer), scaled by q."""
    best_phi, best_w, total, best_prof = np.int64(-1), np.int64(0), np.int64(0), np.zeros(n, np.uint8)
    phi = np.zeros((n, 2), np.int64)
    wel = np.zeros((n, 2), np.int64)
    cnt = np.zeros((n, 2), np.int64)
    back = np.zeros((n, 2), np.uint8)
    for a0 in range(2):
        bonus0 = bonus_x[0] if a0 == 0 else bonus_y[0]
        phi[0, a0], wel[0, a0], cnt[0, a0] = bonus0, 0, 1
        phi[0, 1 - a0], cnt[0, 1 - a0] = np.int64(-(1 << 62)), 0
        for i in range(1, n):
            for c in range(2):
                bonus = bonus_x[i] if c == 0 else bonus_y[i]
                top, low, k, arg = np.int64(-(1 << 62)), np.int64(0), np.int64(0), 0
                for b in range(2):
                    if cnt[i - 1, b] == 0:
                        continue
                    link = _link(b, c, p, q)
                    f, w = phi[i - 1, b] + link + bonus, wel[i - 1, b] + link
                    if f > top:
                        top, low, k, arg = f, w, cnt[i - 1, b], b
                    elif f == top:
                        k = _saturating_add(k, cnt[i - 1, b])
                        if w < low:
                            low, arg = w, b
                phi[i, c], wel[i, c], cnt[i, c], back[i, c] = top, low, k, arg
        for c in range(2):
            if cnt[n - 1, c] == 0:
                continue
            link = _link(c, a0, p, q)
            f, w = phi[n - 1, c] + link, wel[n - 1, c] + link
            if f > best_phi or (f == best_phi and w < best_w) or best_phi < 0:
                if f > best_phi:
                    total = 0
                best_phi, best_w = f, w
                state = c
                for i in range(n - 1, -1, -1):
                    best_prof[i] = state
                    state = back[i, state]
            if f == best_phi:
                total = _saturating_add(total, cnt[n - 1, c])
    return best_phi, best_w, total, best_prof


def static_stability(n: int, alpha: Fraction, x_adversaries, y_adversaries) -> StaticStability:
    """Maximizers of φ(a;S) on the n-ring (arguments checked), exact."""
    p, q = alpha.numerator, alpha.denominator
    bx, by = np.zeros(n, np.int64), np.zeros(n, np.int64)
    bx[list(x_adversaries)] = q + p
    by[list(y_adversaries)] = q
    phi, w, count, prof = _static_dp(n, p, q, bx, by)
    profile = "".join("x" if c == 0 else "y" for c in prof)
    return StaticStability(Fraction(int(phi), q), int(count), Fraction(int(w), (q + p) * n), profile)


def check_policy(policy: Policy, n: int) -> Policy:
    """Input checks of a policy on an n-ring (indices, one adversary per agent, target)."""
    if policy.kind not in KINDS:
        raise InvalidInput("policy", f"kind must be one of {', '.join(KINDS)}, got {policy.kind!r}")
    if policy.n != n:
        raise InvalidInput("policy", f"the policy is for {policy.n} agents, the profile has {n}")
    potential("x" * n, 0, x_adversaries=policy.x_adversaries, y_adversaries=policy.y_adversaries)
    if policy.target is not None:
        parse_profile(policy.target, n=n, field="policy.target")
    if policy.kind in ("aggressive", "frontier", "aggressive-all-y") and policy.target is None:
        raise InvalidInput("policy.target", f"a {policy.kind} policy needs its target profile")
    if policy.kind not in ("static", "random-uninformed") and (policy.x_adversaries or policy.y_adversaries):
        raise InvalidInput(
            "policy.x_adversaries",
            f"a {policy.kind} policy places its adversaries itself; "
            "give fixed adversaries only with kind static or random-uninformed (y)",
        )
    if policy.kind == "random-uninformed" and policy.x_adversaries:
        raise InvalidInput("policy.x_adversaries", "a random-uninformed policy has y-adversaries only")
    _check_defend(policy)
    free = n - len(policy.y_adversaries)
    if policy.kind != "random-uninformed" and policy.random_count:
        raise InvalidInput("policy.random_count", "only a random-uninformed policy draws random adversaries")
    if policy.random_count > free:
        raise InvalidInput(
            "policy.random_count", f"at most {free} (the agents without a fixed adversary), got {policy.random_count}"
        )
    return policy


def _check_defend(policy: Policy) -> None:
    """``defend`` has one flag per target segment (aggressive), and nothing otherwise."""
    if policy.kind != "aggressive":
        if policy.defend:
            raise InvalidInput("policy.defend", f"only an aggressive policy defends segments, not {policy.kind}")
        return
    assert policy.target is not None  # check_policy: an aggressive policy has its target
    segments = len(target_segments(policy.target))
    if len(policy.defend) != segments:
        raise InvalidInput(
            "policy.defend",
            f"one flag per segment of the target ({segments} segments, "
            f"starting at the first agent whose left neighbour differs), got {len(policy.defend)}",
        )


def validate(
    *, alpha: object, profile, policy: Policy | dict, method: str = "exact", graph=None, weight: str | None = None
):
    """Is ``profile`` stochastically stable under ``policy``, and what is η?  Exact.

    Static policies: the potential DP (any n ≥ 3).  State-dependent ones: recurrent classes,
    least resistances and stochastic potentials (Lemma 5.1), n ≤ MAX_DYNAMIC_N.  With
    ``graph=``: a static placement (adversaries and ``profile`` by the agents' labels, or
    ``profile`` as x/y letters in agent order) by one minimum cut
    (:func:`solvers.graph.api.validate_on_graph`); a DI policy ``{"table": {profile:
    [placement, ...]}, "budget": B}`` (graphs of at most 16 agents) by resistance trees
    (:func:`solvers.graph.dynamic.evaluate_policy`).
    """
    if graph is not None:
        from ..graph.read.graphs import parse_graph

        return _validate_graph(alpha, profile, policy, method, parse_graph(graph, weight=weight))
    if weight is not None:
        raise InvalidInput("weight", "edge weights apply to a graph (give graph=)")
    a = parse_alpha(alpha)
    prof = parse_profile(profile)
    if method != "exact":
        raise InvalidInput("method", f"only 'exact' is available, got {method!r}")
    if not isinstance(policy, Policy):
        raise InvalidInput("policy", "on a ring a policy is a Policy (a table or a plain placement needs graph=)")
    pol = check_policy(policy, len(prof))
    if pol.kind == "static":
        st = static_stability(len(prof), a, pol.x_adversaries, pol.y_adversaries)
        phi = potential(prof, a, x_adversaries=pol.x_adversaries, y_adversaries=pol.y_adversaries)
        stable = phi == st.maximum
        return Validation(
            "potential-dp", st.efficiency, stable, stable and st.maximizers == 1, st.maximizers, st.worst_profile
        )
    if len(prof) > MAX_DYNAMIC_N:
        raise InvalidInput(
            "profile",
            f"state-dependent policies are checked on rings of at most {MAX_DYNAMIC_N} agents, got {len(prof)}",
        )
    return dynamic_stability(a, prof, pol)


def _validate_graph(alpha, profile, policy, method, graph):
    from ..graph.api import validate_on_graph

    if method != "exact":
        raise InvalidInput("method", f"only 'exact' is available, got {method!r}")
    if isinstance(policy, Policy):
        if policy.kind != "static":
            raise InvalidInput("policy", f"on a graph only static policies are validated, got {policy.kind}")
        xs, ys = policy.x_adversaries, policy.y_adversaries
    elif isinstance(policy, dict) and "table" in policy:
        return _validate_table(alpha, profile, policy, graph)
    elif isinstance(policy, dict):
        _static_keys(policy)
        xs, ys = policy.get("x_adversaries", ()), policy.get("y_adversaries", ())
    else:
        raise InvalidInput(
            "policy",
            "expected a static Policy, {'x_adversaries': [...], 'y_adversaries': [...]} or a DI policy "
            "{'table': {profile: [placement, ...]}}",
        )
    return validate_on_graph(alpha=alpha, profile=profile, x_adversaries=xs, y_adversaries=ys, graph=graph)


def _static_keys(policy: dict) -> None:
    """A static placement as a dict: its two lists (and kind 'static'), nothing misspelt."""
    unknown = set(policy) - {"x_adversaries", "y_adversaries", "kind"}
    if unknown:
        raise InvalidInput(
            f"policy.{sorted(map(str, unknown))[0]}",
            "a static placement is {'x_adversaries': [...], 'y_adversaries': [...]}; a DI policy is {'table': {...}}",
        )
    if policy.get("kind", "static") != "static":
        raise InvalidInput(
            "policy.kind", f"on a graph a policy is static or given state by state, got {policy['kind']!r}"
        )


def _validate_table(alpha, profile, policy: dict, graph):
    """A DI policy given as a table (:mod:`solvers.graph.dynamic.policy`), by resistance trees."""
    from ..graph.dynamic import DIPolicy, evaluate_policy

    unknown = set(policy) - {"table", "budget"} - ({"kind"} if policy.get("kind") == "table" else set())
    if unknown:
        raise InvalidInput(f"policy.{sorted(unknown)[0]}", "a DI policy is {'table': {...}} and an optional 'budget'")
    budget = policy.get("budget")
    if budget is not None and (isinstance(budget, bool) or not isinstance(budget, int) or budget < 0):
        raise InvalidInput("policy.budget", f"must be a non-negative integer, got {budget!r}")
    a = parse_alpha(alpha)
    if not isinstance(profile, str) or len(profile) != graph.n or set(profile) - {"x", "y"}:
        raise InvalidInput("profile", f"expected {graph.n} letters x or y (one per agent, in agent order)")
    return evaluate_policy(graph, a, DIPolicy.from_table(graph, policy["table"], budget), profile)
