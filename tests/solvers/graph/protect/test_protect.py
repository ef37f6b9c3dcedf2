"""The defender's problem (issue 11): exact against brute force, the API's promises, bad input."""

import re
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import InvalidInput, protect, protection_curve, worst_case
from solvers.graph.exact.automorphisms import automorphisms
from solvers.graph.read.graphs import parse_graph
from solvers.graph.protect.search import AttackPool, solve_protection
from solvers.graph.exact.milp import solve_graph

from ..brute_force import protection_values

ALPHAS = [Fraction(0), Fraction(3, 10), Fraction(1, 2), Fraction(1)]


def _random_graphs(count: int, seed: int, most: int = 7):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        n = int(rng.integers(3, most + 1))
        g = nx.gnp_random_graph(n, float(rng.uniform(0.3, 0.8)), seed=int(rng.integers(10**6)))
        if g.number_of_edges():
            out.append(parse_graph({"edges": [list(e) for e in g.edges()], "nodes": list(range(n))}))
    return out


def _curve_of(graph, alpha, budget, ties):
    pool, start, values = AttackPool(graph), None, []
    for k in range(graph.n + 1):
        sol = solve_protection(graph, alpha, budget, k, ties, time_limit=60, pool=pool, start=start)
        assert sol.status.value == "optimal" and sol.value == sol.upper_bound
        values.append(sol.value)
        start = (frozenset(sol.protected), sol.value, sol.attack)
    return values


def _check(graph, alpha, seed):
    budget = int(np.random.default_rng(seed).integers(1, graph.n + 1))
    for ties in ("adversary", "strict"):
        assert _curve_of(graph, alpha, budget, ties) == protection_values(graph, alpha, budget, ties)


@pytest.mark.parametrize("index, graph", list(enumerate(_random_graphs(8, 11, most=6))))
@pytest.mark.parametrize("alpha", ALPHAS[1:3])
def test_random_graphs_equal_brute_force(index, graph, alpha):
    _check(graph, alpha, index)


@pytest.mark.slow
@pytest.mark.parametrize("index, graph", list(enumerate(_random_graphs(40, 12))))
@pytest.mark.parametrize("alpha", ALPHAS)
def test_many_random_graphs_up_to_seven_agents_equal_brute_force(index, graph, alpha):
    _check(graph, alpha, index)


@pytest.mark.parametrize(
    "family, alpha, gamma", [({"family": "ring", "n": 12}, "1/2", "3/5"), ({"family": "florentine"}, "3/10", "2/5")]
)
def test_k_zero_is_the_worst_case_and_v_rises(family, alpha, gamma):
    curve = protection_curve(alpha=alpha, gamma=gamma, graph=family, max_protect=3)
    wc = worst_case("SI", alpha=alpha, gamma=gamma, graph=family)
    values = [s.efficiency for s in curve.steps]
    assert values[0] == wc.efficiency == curve.steps[0].unprotected
    assert values == sorted(values) and all(s.proven for s in curve.steps)


def test_the_protected_set_achieves_its_value():
    g = parse_graph({"family": "ring", "n": 12})
    p = protect(alpha="1/2", budget=5, graph={"family": "ring", "n": 12}, protect=3)
    mask = g.indicator(p.protected, "protected")
    again = solve_graph(g, Fraction(1, 2), 5, "adversary", protected=mask)
    assert p.proven and again.attack.efficiency == again.certificate.lower_bound == p.efficiency == 1
    assert p.unprotected == Fraction(13, 18) and len(p.protected) == 3
    assert not set(p.attack.x_adversaries + p.attack.y_adversaries) & set(p.protected)


def test_protecting_every_needed_agent_gives_one():
    graph = {"edges": [[0, 1], [1, 2], [2, 3]]}
    wc = worst_case("SI", alpha="1/2", budget=2, graph=graph)
    assert wc.efficiency < 1
    curve = protection_curve(alpha="1/2", budget=2, graph=graph, max_protect=4)
    assert curve.steps[-1].efficiency == 1 and curve.steps[0].efficiency == wc.efficiency
    first_one = next(s for s in curve.steps if s.efficiency == 1)
    assert first_one.proven and first_one.attack.efficiency == 1


def test_a_tiny_time_limit_keeps_both_bounds():
    p = protect(alpha="1/2", budget=18, graph={"family": "ring", "n": 30}, protect=5, time_limit=0.05)
    assert not p.proven and p.status.value == "time_limit" and "NOT PROVEN" in p.note
    assert p.efficiency <= p.upper_bound


def test_csv_has_one_row_per_k():
    curve = protection_curve(alpha="1/2", budget=2, graph={"edges": [[0, 1], [1, 2], [2, 3]]}, max_protect=2)
    lines = curve.csv().splitlines()
    assert lines[0].startswith("protect,efficiency") and [line.split(",")[0] for line in lines[1:]] == ["0", "1", "2"]


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"protect": -1}, "protect"),
        ({"protect": 5}, "protect"),
        ({"protect": True}, "protect"),
        ({"protect": 1, "gamma": "1/2"}, "budget"),
        ({"protect": 1, "budget": None}, "budget"),
        ({"protect": 1, "graph": {"edges": [[0, 0]]}}, "graph.edges[0]"),
        ({"protect": 1, "graph": {"family": "nope"}}, "graph.family"),
        ({"protect": 1, "time_limit": 0}, "time_limit"),
        ({"protect": 1, "ties": "maybe"}, "ties"),
    ],
)
def test_bad_input_names_the_field(kwargs, field):
    args = {"alpha": "1/2", "budget": 2, "graph": {"edges": [[0, 1], [1, 2], [2, 3]]}, **kwargs}
    with pytest.raises(InvalidInput) as err:
        protect(**args)
    assert err.value.field == field


def test_curve_bad_max_protect():
    with pytest.raises(InvalidInput) as err:
        protection_curve(alpha="1/2", budget=1, graph={"family": "ring", "n": 5}, max_protect=6)
    assert err.value.field == "max_protect"


@pytest.mark.parametrize("spec, count", [({"family": "ring", "n": 9}, 18), ({"family": "tutte"}, 3)])
def test_automorphisms_preserve_the_edges(spec, count):
    g = parse_graph(spec)
    perms = automorphisms(g)
    edges = {frozenset(e) for e in g.edges.tolist()}
    assert len(perms) == count and (perms[0] == np.arange(g.n)).all()
    for perm in perms:
        assert {frozenset((int(perm[u]), int(perm[v]))) for u, v in g.edges.tolist()} == edges


def test_the_karate_club_is_robust_without_help():
    """Issue 11's claim, checked: at α = 3/10 the karate club keeps η = 1 up to 23
    adversaries; 24 of its 34 agents hold it all at y (η = 1/(1+α) = 10/13)."""
    at = {b: worst_case("SI", alpha="3/10", budget=b, graph={"family": "karate"}) for b in (23, 24)}
    assert at[23].proven and at[23].efficiency == 1
    assert at[24].proven and at[24].efficiency == Fraction(10, 13) and set(at[24].attack.profile) == {"y"}


@pytest.mark.parametrize(
    "cutoff, status, bound",
    [
        (Fraction(2, 3), "infeasible", Fraction(2, 3)),
        (Fraction(5, 6), "optimal", Fraction(2, 3)),
        (Fraction(1, 2), "infeasible", Fraction(1, 2)),
    ],
)
def test_a_cutoff_at_or_below_the_worst_case_proves_only_the_cutoff(cutoff, status, bound):
    """HiGHS ends a search whose cutoff prunes everything as 'optimal' at its start point
    (η = 1 here); that must read as 'nothing below the cutoff', never as η = 1 proven."""
    g = parse_graph({"edges": [[0, 2], [0, 3], [1, 3], [1, 4], [3, 4]], "nodes": [0, 1, 2, 3, 4]})
    mask = np.array([0, 0, 0, 0, 1])
    assert solve_graph(g, Fraction(1, 2), 5, "adversary", protected=mask).attack.efficiency == Fraction(2, 3)
    sol = solve_graph(g, Fraction(1, 2), 5, "adversary", protected=mask, cutoff=cutoff)
    assert sol.certificate.status.value == status and sol.certificate.lower_bound == bound


def test_csv_quotes_labels_with_commas_and_ends_with_a_newline():
    import csv
    import io

    import networkx as nx

    ring = nx.relabel_nodes(nx.cycle_graph(12), lambda i: (i, 0))  # tuple labels, written "i,0"
    curve = protection_curve(alpha="1/2", budget=5, graph=ring, max_protect=3)
    text = curve.csv()
    rows = list(csv.DictReader(io.StringIO(text)))
    assert text.endswith("\n") and [r["protect"] for r in rows] == ["0", "1", "2", "3"]
    assert [r["efficiency"] for r in rows] == ["13/18", "13/18", "13/18", "1"]  # three guards hold the ring
    protected = rows[3]["protected"].split(";")
    assert len(protected) == 3 and all(p.endswith(",0") for p in protected)


@pytest.mark.parametrize("index, graph", list(enumerate(_random_graphs(10, 23, most=6))))
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_worst_case_with_protected_agents_equals_brute_force(index, graph, ties):
    """Issue 21: worst_case(protected=P) is the least η over placements avoiding P."""
    from ..brute_force import protected_worst_cases

    rng = np.random.default_rng(index)
    alpha = ALPHAS[index % 3]
    chosen = sorted({int(i) for i in rng.choice(graph.n, size=int(rng.integers(1, graph.n)), replace=False)})
    truth = protected_worst_cases(graph, alpha, set(chosen))[ties]
    spec = {"edges": graph.edges.tolist(), "nodes": list(range(graph.n))}
    for b in range(graph.n + 1):
        wc = worst_case("SI", alpha=alpha, budget=b, graph=spec, ties=ties, protected=[graph.labels[i] for i in chosen])
        assert wc.proven and wc.efficiency == truth[b], (b, chosen)
        assert not set(wc.attack.x_adversaries + wc.attack.y_adversaries) & set(chosen)


@pytest.mark.parametrize(
    "graph, alpha, budget, k",
    [
        ({"family": "florentine"}, "3/10", 4, 2),
        ({"family": "ring", "n": 12}, "1/2", 5, 3),
        (nx.balanced_tree(2, 3), "1/2", 4, 2),
    ],
)
def test_worst_case_with_protects_own_set_equals_its_value(graph, alpha, budget, k):
    p = protect(alpha=alpha, budget=budget, graph=graph, protect=k)
    wc = worst_case("SI", alpha=alpha, budget=budget, graph=graph, protected=list(p.protected))
    assert p.proven and wc.proven and wc.efficiency == p.efficiency and wc.protected == p.protected


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"protected": ["Nobody"], "graph": {"family": "florentine"}}, "protected[0]"),
        ({"protected": "Medici", "graph": {"family": "florentine"}}, "protected"),
        ({"protected": [0], "n": 10}, "protected"),
    ],
)
def test_bad_protected_agents_are_refused(kwargs, field):
    budget = {"budget": 2} if "graph" in kwargs else {"gamma": "1/2"}
    with pytest.raises(InvalidInput, match=rf"^{re.escape(field)}: "):
        worst_case("SI", alpha="1/2", **budget, **kwargs)


@pytest.mark.slow
def test_florentine_six_protected_families_are_proven():
    """Issue 21: every 6 protected families leave a 6-adversary all-y hold (10/13); without
    the attack families the search did not prove it in a minute."""
    p = protect(alpha="3/10", gamma="2/5", graph={"family": "florentine"}, protect=6, time_limit=60)
    assert p.proven and p.efficiency == p.unprotected == Fraction(10, 13)
