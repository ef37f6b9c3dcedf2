"""Suite-wide set-up."""

import os
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction

import networkx as nx
import pytest

from solvers.graph.exact.fold import PendantFold
from solvers.graph.exact.forest_speed import SPEED_ENV
from solvers.graph.read.graphs import parse_graph

# The forest DP's budgets at the reference machine's speed, not this one's (which method
# answers must not depend on the machine; worker processes inherit it).
os.environ[SPEED_ENV] = "1"


def pytest_configure(config) -> None:
    """Under pytest-xdist, compile every numba kernel into its on-disk cache once, in the
    controller and before any worker starts (two processes, one per half of the warm-up).

    In a fresh clone each test worker, each service worker a test starts and each CLI
    process would otherwise compile the kernels it meets, all at once on the same cores
    (the first server fixture took 43 s to be ready in a clean clone's run)."""
    if hasattr(config, "workerinput") or not config.getoption("numprocesses", None):
        return
    from solvers.sweep.warm import warm_kernels, warm_solvers

    with ProcessPoolExecutor(2) as pool:
        for done in [pool.submit(warm_solvers), pool.submit(warm_kernels)]:
            done.result()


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
