"""Independent check of the DI all-y policies of solvers.ring.finite by resistance trees.

For a state-dependent policy the resistance of agent i switching from a_i to b is
[Ũ_i(a_i) − Ũ_i(b)]₊ under the placement S(a) (§5).  We compute, exactly and over all 2ⁿ
states, the recurrent classes of the zero-resistance graph and, when they are all-x and
all-y only, the least-resistance paths between them (Dijkstra): all-y is stochastically
stable iff ρ(all-x → all-y) ≤ ρ(all-y → all-x), and the unique one iff <.
"""

import heapq
from fractions import Fraction

import pytest


def _longest_y_run(a):
    n, best = len(a), None
    for start in range(n):
        if a[start] == "y" and a[start - 1] == "x":
            length = 0
            while length < n and a[(start + length) % n] == "y":
                length += 1
            if best is None or length > best[1]:
                best = (start, length)
    return best


def frontier_policy(a):
    """One y-adversary on the first x agent next to a y agent (agent 0 otherwise)."""
    n = len(a)
    for i in range(n):
        if a[i] == "x" and "y" in (a[i - 1], a[(i + 1) % n]):
            return {i}
    return {0}


def aggressive_all_y_policy(a):
    """Definition 3 aimed at all-y: defenders on the longest y run's ends, one offensive."""
    n = len(a)
    if "x" not in a:
        return set()
    run = _longest_y_run(a)
    if run is None:
        return {0}
    start, length = run
    placed = {(start - 1) % n}
    if length >= 2:
        placed |= {start, (start + length - 1) % n}
    return placed


def _utility(a, i, action, adv, alpha):
    n = len(a)
    u = sum((1 + alpha if action == "x" else 1) for j in (i - 1, (i + 1) % n) if a[j] == action)
    return u + (1 if (i in adv and action == "y") else 0)


def _moves(a, policy, alpha):
    adv = policy(a)
    for i in range(len(a)):
        b = "y" if a[i] == "x" else "x"
        r = max(Fraction(0), _utility(a, i, a[i], adv, alpha) - _utility(a, i, b, adv, alpha))
        yield a[:i] + b + a[i + 1 :], r


def _dijkstra(src, dst, policy, alpha):
    dist, heap = {src: Fraction(0)}, [(Fraction(0), src)]
    while heap:
        d, a = heapq.heappop(heap)
        if a == dst:
            return d
        if d > dist[a]:
            continue
        for b, r in _moves(a, policy, alpha):
            if d + r < dist.get(b, d + r + 1):
                dist[b] = d + r
                heapq.heappush(heap, (d + r, b))
    raise AssertionError("unreachable")


def _reaches_all_y_at_zero(a, policy, alpha):
    seen, stack = {a}, [a]
    while stack:
        s = stack.pop()
        if "x" not in s:
            return True
        for b, r in _moves(s, policy, alpha):
            if r == 0 and b not in seen:
                seen.add(b)
                stack.append(b)
    return False


def all_y_status(n, alpha, policy):
    """(stable, unique) for all-y, after checking all-x / all-y are the only recurrent classes."""
    import itertools

    for bits in itertools.product("xy", repeat=n):
        a = "".join(bits)
        if a != "x" * n:
            assert _reaches_all_y_at_zero(a, policy, alpha), a
    up = _dijkstra("x" * n, "y" * n, policy, alpha)
    down = _dijkstra("y" * n, "x" * n, policy, alpha)
    return up <= down, up < down


@pytest.mark.parametrize("n", [3, 5, 8])
@pytest.mark.parametrize("alpha", [Fraction(1, 5), Fraction(1, 2), Fraction(3, 5)], ids=str)
def test_frontier_policy_holds_all_y_iff_alpha_at_most_half(n, alpha):
    stable, unique = all_y_status(n, alpha, frontier_policy)
    assert stable == (alpha <= Fraction(1, 2))
    assert unique == (alpha < Fraction(1, 2))


@pytest.mark.parametrize("n", [3, 4, 6, 9])
@pytest.mark.parametrize("alpha", [Fraction(1, 2), Fraction(3, 5), Fraction(2, 3)], ids=str)
def test_aggressive_all_y_policy_holds_up_to_two_thirds(n, alpha):
    stable, unique = all_y_status(n, alpha, aggressive_all_y_policy)
    assert stable
    assert unique or alpha == Fraction(2, 3)


@pytest.mark.parametrize("alpha", [Fraction(7, 10), Fraction(4, 5), Fraction(9, 10)], ids=str)
def test_aggressive_all_y_rule_for_large_alpha(alpha):
    from solvers.ring.finite import _dynamic_all_y_options

    for n in range(3, 11):
        stable, unique = all_y_status(n, alpha, aggressive_all_y_policy)
        for ties, expected in (("adversary", stable), ("strict", unique)):
            assert ((3, "aggressive") in _dynamic_all_y_options(n, alpha, ties)) == expected
        assert stable == ((n - 2) * (1 - alpha) >= 2 * alpha - 1)
