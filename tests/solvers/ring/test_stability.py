"""Exact stability checks (issue 4): the potential DP against brute force, resistance trees
against an independent Dijkstra and a brute-force arborescence, and input checking."""

import itertools
import random
from fractions import Fraction

import pytest

from solvers import InvalidInput
from solvers.model import efficiency, potential
from solvers.ring.policies import Policy
from solvers.resistance_trees import min_arborescence
from solvers.ring.resistance import MAX_DYNAMIC_N
from solvers.ring.stability import static_stability, validate

from .test_dynamic_all_y import aggressive_all_y_policy, all_y_status, frontier_policy


def _brute_static(n, alpha, xs, ys):
    profiles = ["".join(b) for b in itertools.product("xy", repeat=n)]
    phis = {a: potential(a, alpha, x_adversaries=xs, y_adversaries=ys) for a in profiles}
    top = max(phis.values())
    best = [a for a in profiles if phis[a] == top]
    return top, len(best), min(efficiency(a, alpha) for a in best)


@pytest.mark.parametrize("seed", range(40))
def test_potential_dp_equals_brute_force(seed):
    rng = random.Random(seed)
    n = rng.randint(3, 10)
    alpha = Fraction(rng.randint(0, 9), 10)
    agents = list(range(n))
    rng.shuffle(agents)
    k = rng.randint(0, n)
    split = rng.randint(0, k)
    xs, ys = agents[:split], agents[split:k]
    st = static_stability(n, alpha, xs, ys)
    assert (st.maximum, st.maximizers, st.efficiency) == _brute_static(n, alpha, xs, ys)
    assert potential(st.worst_profile, alpha, x_adversaries=xs, y_adversaries=ys) == st.maximum
    assert efficiency(st.worst_profile, alpha) == st.efficiency


@pytest.mark.parametrize("n", [3, 5, 8])
@pytest.mark.parametrize("alpha", [Fraction(1, 5), Fraction(1, 2), Fraction(3, 5)], ids=str)
@pytest.mark.parametrize(
    "kind, reference", [("frontier", frontier_policy), ("aggressive-all-y", aggressive_all_y_policy)]
)
def test_resistance_trees_agree_with_independent_dijkstra(n, alpha, kind, reference):
    v = validate(alpha=alpha, profile="y" * n, policy=Policy(kind, n, target="y" * n, budget=3))
    stable, unique = all_y_status(n, alpha, reference)
    assert (v.target_stable, v.target_unique) == (stable, unique)


def _brute_arborescence(w, root):
    nodes = [u for u in range(len(w)) if u != root]
    best = None
    for choice in itertools.product(range(len(w)), repeat=len(nodes)):
        parent = dict(zip(nodes, choice))
        if any(u == v or w[u][v] is None for u, v in parent.items()):
            continue
        ok = True
        for u in nodes:  # every node must reach the root
            seen, v = set(), u
            while v != root and v not in seen:
                seen.add(v)
                v = parent[v]
            ok &= v == root
        if ok:
            cost = sum(w[u][v] for u, v in parent.items())
            best = cost if best is None else min(best, cost)
    return best


@pytest.mark.parametrize("seed", range(30))
def test_edmonds_equals_brute_force(seed):
    rng = random.Random(seed)
    k = rng.randint(2, 5)
    w = [[None if u == v else rng.randint(0, 9) for v in range(k)] for u in range(k)]
    for root in range(k):
        assert min_arborescence(w, root) == _brute_arborescence(w, root)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(profile="xxyz", policy=Policy("static", 4)), "profile"),
        (dict(profile="xy", policy=Policy("static", 2)), "profile"),
        (dict(profile="xxyy", policy=Policy("static", 5)), "policy"),
        (dict(profile="xxyy", policy=Policy("static", 4, y_adversaries=(4,))), "y_adversaries"),
        (dict(profile="xxyy", policy=Policy("static", 4, x_adversaries=(1,), y_adversaries=(1,))), "y_adversaries"),
        (dict(profile="xxyy", policy=Policy("magic", 4)), "policy"),
        (dict(profile="x" * 15, policy=Policy("frontier", 15, target="y" * 15)), "profile"),
        (dict(profile="xxyy", policy=Policy("aggressive", 4, target="xxy")), "policy.target"),
    ],
)
def test_bad_input_names_the_field(kwargs, field):
    with pytest.raises(InvalidInput, match=f"^{field}: "):
        validate(alpha="0.3", **kwargs)
    assert MAX_DYNAMIC_N == 14
