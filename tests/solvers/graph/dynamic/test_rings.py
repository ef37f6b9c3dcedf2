"""The exact DI worst case on small rings against the paper's policy family (issue 22,
item 3): the ring solver's finite DI value (aggressive, frontier and all-y policies, every
static placement) is a DI policy's value, so the exact search is never above it; where it
is below, a policy outside the family was found, and docs/dynamic.md records it."""

from fractions import Fraction

import pytest

from solvers import worst_case
from solvers.graph.dynamic import DIPolicy, evaluate_policy
from solvers.graph.read.graphs import parse_graph

# (n, α, B, ties, exact DI over randomized and over deterministic policies)
CASES = [
    (3, "3/10", 1, "adversary", "10/13"),
    (3, "3/10", 2, "strict", "10/13"),
    (3, "1/2", 1, "adversary", "2/3"),
    (3, "1/2", 1, "strict", "1"),
    (3, "1/2", 2, "strict", "2/3"),
    (3, "2/3", 1, "adversary", "1"),
    (3, "2/3", 2, "adversary", "3/5"),
    (3, "2/3", 2, "strict", "1"),
    (4, "3/10", 1, "adversary", "10/13"),
    (4, "3/10", 1, "strict", "10/13"),
    (4, "1/2", 1, "adversary", "2/3"),
    (4, "1/2", 1, "strict", "1"),
    (4, "1/2", 2, "adversary", "2/3"),
    (4, "1/2", 2, "strict", "2/3"),  # the paper's family gives 1 here
    (4, "2/3", 2, "adversary", "3/5"),  # and here
    (5, "1/2", 2, "strict", "2/3"),  # and on the larger rings in both settings
    (5, "2/3", 2, "adversary", "3/5"),
    (6, "1/2", 2, "strict", "2/3"),
    (6, "2/3", 2, "adversary", "3/5"),
    (5, "1/2", 2, "adversary", "2/3"),
    (6, "3/10", 2, "strict", "10/13"),
]
# Where the paper's policies, their offensive adversary counted in the budget, give 1: the
# exact value equals theirs with that adversary free (one more adversary).
BEATEN = {(4, "1/2", 2, "strict"), (4, "2/3", 2, "adversary")}
BEATEN |= {(n, a, 2, t) for n in (5, 6) for a, t in (("1/2", "strict"), ("2/3", "adversary"))}


@pytest.mark.parametrize("randomized", [True, False])
@pytest.mark.parametrize("n, alpha, budget, ties, exact", CASES)
def test_exact_di_on_small_rings_against_the_papers_family(n, alpha, budget, ties, exact, randomized):
    ring = worst_case("DI", alpha=alpha, gamma=Fraction(budget, n), n=n, ties=ties, method="exact")
    ring_graph = {"family": "ring", "n": n}
    wc = worst_case(
        "DI", alpha=alpha, budget=budget, graph=ring_graph, ties=ties, randomized=randomized, time_limit=300
    )
    assert wc.proven and wc.efficiency == Fraction(exact) <= ring.efficiency
    if (n, alpha, budget, ties) not in BEATEN:
        assert wc.efficiency == ring.efficiency
        return
    free = worst_case("DI", alpha=alpha, gamma=Fraction(budget, n), n=n, ties=ties, method="exact", offensive="free")
    assert ring.efficiency == 1 > wc.efficiency == free.efficiency


def test_two_adversaries_hold_all_y_on_the_four_ring_where_the_papers_policies_cannot():
    """α = 1/2, strict: one frontier adversary holds all-y only for α < 1/2 and the
    aggressive all-y policy needs three; this deterministic two-adversary policy makes all-y
    the unique stochastically stable state (η = 2/3, against 1)."""
    table = {
        "xxxx": [{"y_adversaries": [1]}],
        "xyxx": [{"y_adversaries": [2]}],
        "xyyx": [{"y_adversaries": [1, 2]}],
        "xxyy": [{"y_adversaries": [2]}],
        "yxyy": [{"y_adversaries": [0, 2]}],
        "xyyy": [{"y_adversaries": [1, 3]}],
        "yyyy": [{"y_adversaries": [2, 3]}],
    }
    g = parse_graph({"family": "ring", "n": 4})
    v = evaluate_policy(g, Fraction(1, 2), DIPolicy.from_table(g, table, 2), "yyyy")
    assert v.target_unique and v.efficiency == Fraction(2, 3)
    assert worst_case("DI", alpha="1/2", gamma="1/2", n=4, ties="strict", method="exact").efficiency == 1
