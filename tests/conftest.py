"""Suite-wide set-up."""

import os
from fractions import Fraction

import networkx as nx
import pytest

from solvers.graph.exact.fold import PendantFold
from solvers.graph.exact.forest_speed import SPEED_ENV
from solvers.graph.read.graphs import parse_graph

# The forest DP's budgets at the reference machine's speed, not this one's (which method
# answers must not depend on the machine; worker processes inherit it).
os.environ[SPEED_ENV] = "1"


@pytest.fixture(scope="session", autouse=True)
def compiled_forest_kernels() -> None:
    """Compile the forest DP's numba kernels once per test process, before any test runs.

    In a fresh clone the first call compiles them (1.5 s quiet, several seconds under load),
    and that time counts against the caller's time limit: a forest DP or a pendant fold cut
    short by it falls back to the portfolio or the plain model. That is right for the product
    (whose workers warm up the same kernels before serving), but it made tests that check
    which method answered depend on the machine's speed (one CI run's fold fell back)."""
    lollipop = nx.cycle_graph(4)
    lollipop.add_edge(0, 4)
    assert PendantFold(parse_graph(lollipop), Fraction(1, 2), 2, "adversary").complete
