"""HiGHS's time limit measured on the monotonic clock (solvers.highs_run)."""

from fractions import Fraction
import time

import highspy
import networkx as nx
import pytest

from solvers.graph.exact import milp
from solvers.graph.read import parse_graph
from solvers.highs_run import run_highs


@pytest.fixture
def tree_milp():
    """The bilevel MILP of a 16-agent path at α = 3/10 with 8 adversaries: about a second."""
    g = parse_graph(nx.path_graph(16))
    return milp._highs(milp.build_model(g, Fraction(3, 10), 8, "adversary"), 1.0, None)


def test_highs_alone_stops_at_its_own_clock(tree_milp):
    tree_milp.setOptionValue("time_limit", 0.05)
    tree_milp.run()
    assert tree_milp.getModelStatus() == highspy.HighsModelStatus.kTimeLimit


def test_a_solve_cut_short_by_highs_clock_runs_again_for_what_is_left(tree_milp):
    """The first run gets 0.05 s (as if HiGHS's system clock had stepped 2.95 s ahead of
    the monotonic one); the monotonic clock then says 3 s are still left, and the solve
    is run again to optimality."""
    origin = time.perf_counter()
    readings = iter([0.0, 2.95])

    def clock():
        return next(readings, time.perf_counter() - origin)

    run_highs(tree_milp, 3.0, clock=clock)
    assert tree_milp.getModelStatus() == highspy.HighsModelStatus.kOptimal


def test_a_true_time_limit_is_kept(tree_milp):
    start = time.perf_counter()
    seconds = run_highs(tree_milp, 0.05)
    assert tree_milp.getModelStatus() == highspy.HighsModelStatus.kTimeLimit
    assert seconds == pytest.approx(time.perf_counter() - start, abs=0.05)
