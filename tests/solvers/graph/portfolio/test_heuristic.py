"""The heuristic attack for large graphs: validated, within budget, an upper bound."""

from fractions import Fraction

import numpy as np
import pytest

from solvers.graph.read.graphs import parse_graph
from solvers.graph.portfolio.heuristic import heuristic_attack
from solvers.graph.validate.mincut import graph_static_stability
from solvers.graph.portfolio.tiling import tiling_placement, search_order


@pytest.mark.parametrize(
    "spec, alpha, budget",
    [
        ({"family": "ring", "n": 30}, Fraction(3, 10), 18),
        ({"family": "grid", "rows": 8, "cols": 8}, Fraction(1, 5), 30),
        ({"family": "random-regular", "n": 60, "d": 3, "seed": 2}, Fraction(3, 10), 36),
    ],
)
def test_the_attack_is_validated_and_within_budget(spec, alpha, budget):
    g = parse_graph(spec)
    att = heuristic_attack(g, alpha, budget, "adversary", time_limit=2)
    assert len(att.x_adversaries) + len(att.y_adversaries) <= budget
    sx, sy = np.zeros(g.n, np.int64), np.zeros(g.n, np.int64)
    sx[list(att.x_adversaries)], sy[list(att.y_adversaries)] = 1, 1
    assert graph_static_stability(g, alpha, sx, sy).efficiency == att.efficiency


def test_on_a_ring_a_tiling_beats_holding_everything_at_y():
    g = parse_graph({"family": "ring", "n": 30})
    att = heuristic_attack(g, Fraction(3, 10), 18, "adversary", time_limit=1e6)  # no clock: runs to the end
    assert Fraction(87, 130) <= att.efficiency < Fraction(10, 13)  # exact worst case ≤ η < all-y


def test_a_tiling_pays_whole_periods_only():
    g = parse_graph({"family": "ring", "n": 12})
    sx, sy = tiling_placement(g, search_order(g), 7, 3, 1, 0, 2)  # y³x¹: 2 y-ends + 1 x a period
    assert int(sy.sum()) == 4 and int(sx.sum()) == 2  # two periods (6 adversaries), not a third's part


def test_a_large_graph_keeps_the_heuristic_attack_with_the_milp_bound(monkeypatch):
    from solvers import worst_case
    from solvers.graph import solve
    from solvers.graph.portfolio import heuristic

    # The heuristic runs to completion (no clock: about 3 s here), so its attack is the
    # same on any machine; the MILP after it may or may not improve it in its 5 s.
    found = heuristic.heuristic_attack(
        parse_graph({"family": "ring", "n": 600}), Fraction(3, 10), 360, "adversary", time_limit=1e6
    )
    assert found.efficiency == Fraction(1801, 2600) < Fraction(10, 13)  # a tiling, better than all-y
    monkeypatch.setattr(solve, "heuristic_attack", lambda *args, **kwargs: found)
    wc = worst_case("SI", alpha="3/10", gamma="3/5", graph={"family": "ring", "n": 600}, time_limit=5)
    assert wc.attack.efficiency == wc.efficiency <= found.efficiency
    assert not wc.proven or wc.efficiency == wc.certificate.lower_bound
    assert wc.certificate.lower_bound is None or wc.certificate.lower_bound <= wc.efficiency
