"""Exact evaluation of DI policies on graphs (issue 22, item 1): resistance trees against
brute-force potential maximizers for static placements, against the ring's own resistance
tables for the ring's aggressive and random policies, and the input checks."""

import itertools
import re
from fractions import Fraction

import numpy as np
import pytest

from solvers import InvalidInput, worst_case
from solvers.graph.dynamic import DIPolicy, evaluate_policy, policy_potentials, resistance_table
from solvers.graph.read.graphs import parse_graph
from solvers.ring.policies import Policy, place, policy_arrays
from solvers.ring.realize import realize
from solvers.ring.resistance import dynamic_stability
from solvers.ring.resistance import resistance_table as ring_resistance_table
from solvers.ring.stability import validate
from tests.solvers.graph.brute_force import profiles, scaled_potentials
from tests.solvers.graph.dynamic.graphs import random_graph

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _random_graph(seed: int):
    rng = np.random.default_rng(seed)
    g = random_graph(rng, seed, 3, 9)
    k = g.n
    sy = (rng.random(k) < 0.3).astype(np.int64)
    sx = ((rng.random(k) < 0.25) & (sy == 0)).astype(np.int64)
    return g, sx, sy, ALPHAS[seed % len(ALPHAS)]


@pytest.mark.parametrize("seed", range(120))
def test_a_static_placement_is_stable_exactly_at_the_potential_maximizers(seed):
    g, sx, sy, alpha = _random_graph(seed)
    phi, welfare = scaled_potentials(g, alpha, sx, sy)
    top = np.flatnonzero(phi == phi.max())
    P = profiles(g.n)
    codes = ((1 - P[top]) << np.arange(g.n)).sum(axis=1)  # brute force rows: 1 = x; codes: bit set = y
    sp = policy_potentials(g, alpha, DIPolicy.static(g.n, sx, sy))
    assert sorted(sp.stable_states.tolist()) == sorted(codes.tolist())
    profile = "".join("x" if b else "y" for b in P[top[0]])
    v = evaluate_policy(g, alpha, DIPolicy.static(g.n, sx, sy), profile)
    least = Fraction(int(welfare[top].min()), int((alpha.numerator + alpha.denominator) * g.edge_weights.sum()))
    assert v.efficiency == least and v.target_stable and v.target_unique == (top.size == 1)
    assert v.stable_states == top.size


def _graph_policy(policy: Policy) -> DIPolicy:
    """The ring policy's placement in every state, as a graph DI policy (random-uninformed:
    the fixed set plus each other agent in turn, the support of its random draw)."""
    n = policy.n
    arrays = policy_arrays(policy)
    ox, oy = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    rows = []
    for s in range(1 << n):
        state = ((s >> np.arange(n)) & 1).astype(np.uint8)
        place(state, *arrays, ox, oy)
        base = (ox + 2 * oy).astype(np.uint8)
        if policy.kind == "random-uninformed" and policy.random_count:
            support = []
            for j in (j for j in range(n) if base[j] == 0):
                row = base.copy()
                row[j] = 2
                support.append(row)
            rows.append(np.stack(support))
        else:
            rows.append(base[None, :])
    width = max(r.shape[0] for r in rows)
    return DIPolicy(np.stack([np.resize(r, (width, n)) for r in rows]), policy.budget)


RING_CASES = [
    ("DI", "1/2", "3/5", 8, "strict"),
    ("DI", "1/2", "3/5", 10, "adversary"),
    ("DI", "3/10", "3/5", 9, "strict"),
    ("DI", "3/10", "2/5", 10, "adversary"),
    ("DI", "2/3", "1/2", 8, "adversary"),
    ("DU", "1/2", "3/5", 8, "adversary"),
    ("DU", "3/10", "1/2", 9, "strict"),
]


@pytest.mark.parametrize("model, alpha, gamma, n, ties", RING_CASES)
def test_the_rings_policies_on_the_ring_graph_give_the_rings_resistances_and_verdict(model, alpha, gamma, n, ties):
    at = realize(model, alpha=alpha, gamma=gamma, n=n, ties=ties)
    if at.policy.kind == "random-uninformed" and at.policy.random_count > 1:
        pytest.skip("the graph form lists one random agent per placement")
    g, a = parse_graph({"family": "ring", "n": n}), Fraction(alpha)
    pol = _graph_policy(at.policy)
    assert (resistance_table(g, a, pol) == ring_resistance_table(a, at.policy)).all()
    ring = dynamic_stability(a, at.profile, at.policy) if at.policy.kind != "static" else None
    mine = evaluate_policy(g, a, pol, at.profile)
    if ring is not None:
        assert (mine.efficiency, mine.target_stable, mine.target_unique, mine.stable_states) == (
            ring.efficiency,
            ring.target_stable,
            ring.target_unique,
            ring.stable_states,
        )
    assert mine.efficiency == at.efficiency and mine.target_stable


def test_the_table_form_round_trips_and_validate_reads_it():
    g = parse_graph({"edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "a"]]})
    table = {"xxxx": [{"y_adversaries": ["a"]}], "yxxx": [{"y_adversaries": ["b"]}, {"y_adversaries": ["d"]}]}
    pol = DIPolicy.from_table(g, table)
    assert pol.budget == 1 and not pol.deterministic
    back = pol.table(g)
    assert len(back) == 16 and back["yxxx"] == [
        {"x_adversaries": [], "y_adversaries": ["b"]},
        {"x_adversaries": [], "y_adversaries": ["d"]},
    ]
    assert back["xyxy"] == [{"x_adversaries": [], "y_adversaries": []}]
    assert DIPolicy.from_table(g, back).table(g) == back
    v = validate(alpha="1/2", profile="xxxx", policy={"table": table, "budget": 1}, graph=g)
    assert v == evaluate_policy(g, Fraction(1, 2), pol, "xxxx") and v.method == "resistance-trees"


@pytest.mark.parametrize(
    "policy, profile, field",
    [
        ({"table": {"xxx": []}}, "xxxx", "policy.table.xxx"),
        ({"table": {"xxxx": []}}, "xxxx", "policy.table.xxxx"),
        ({"table": {"xxxx": [{"y_adversaries": ["z"]}]}}, "xxxx", "policy.table.xxxx[0].y_adversaries[0]"),
        (
            {"table": {"xyxx": [{}, {"x_adversaries": ["a"], "y_adversaries": ["a"]}]}},
            "xxxx",
            "policy.table.xyxx[1].y_adversaries",
        ),
        ({"table": {"xxxx": [{"y_adversaries": ["a", "b"]}]}, "budget": 1}, "xxxx", "policy.table.xxxx[0]"),
        ({"table": {"xxxx": [{"z": []}]}}, "xxxx", "policy.table.xxxx[0]"),
        ({"table": {}, "budget": -1}, "xxxx", "policy.budget"),
        ({"table": {}, "kind": "static"}, "xxxx", "policy.kind"),
        ({"table": []}, "xxxx", "policy.table"),
        ({"table": {}}, "xxx", "profile"),
        ({"tabel": {}}, "xxxx", "policy.tabel"),
        (
            {"table": {"xxxx": [{"y_adversaries": ["a", "b", "a"]}]}},
            "xxxx",
            "policy.table.xxxx[0].y_adversaries[2]",
        ),  # misspelt: not read as an empty static placement
        ({"x_adversaries": ["a"], "kind": "frontier"}, "xxxx", "policy.kind"),
    ],
)
def test_bad_tables_name_the_entry(policy, profile, field):
    g = parse_graph({"edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "a"]]})
    with pytest.raises(InvalidInput, match="^" + re.escape(field) + ": "):
        validate(alpha="1/2", profile=profile, policy=policy, graph=g)


def test_graphs_over_16_agents_are_refused_naming_the_table():
    with pytest.raises(InvalidInput, match=r"^policy\.table: .*at most 16 agents"):
        validate(alpha="1/2", profile="x" * 17, policy={"table": {}}, graph={"family": "ring", "n": 17})


def _frontier_table():
    nbrs = {"a": "bd", "b": "ac", "c": "bd", "d": "ac"}
    table = {}
    for profile in map("".join, itertools.product("xy", repeat=4)):
        act = dict(zip("abcd", profile))
        front = [v for v in "abcd" if act[v] == "x" and any(act[u] == "y" for u in nbrs[v])]
        if profile != "yyyy":
            table[profile] = [{"y_adversaries": [front[0] if front else "a"]}]
    return table


@pytest.mark.parametrize(
    "alpha, eta, stable, unique",
    [("2/5", Fraction(5, 7), True, True), ("1/2", Fraction(2, 3), True, False), ("3/5", Fraction(1), False, False)],
)
def test_the_documented_frontier_policy_on_the_four_cycle(alpha, eta, stable, unique):
    """docs/dynamic.md: one dynamic adversary holds all-y on the 4-cycle for α ≤ 1/2 (uniquely
    below 1/2), where one static adversary leaves η = 1."""
    square = {"edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "a"]]}
    v = validate(alpha=alpha, profile="yyyy", policy={"table": _frontier_table(), "budget": 1}, graph=square)
    assert (v.efficiency, v.target_stable, v.target_unique) == (eta, stable, unique)
    assert worst_case("SI", alpha=alpha, budget=1, graph=square).efficiency == 1
