"""The warm-up of a worker (a service worker or a Dask worker) before it takes work: every
compiled kernel loaded (or compiled once and cached on disk) and every solver imported, so
that the first request is not the slow one and its time limit is not spent compiling."""

from __future__ import annotations

from fractions import Fraction

from ..ring.realize import realize
from ..ring.simulate import simulate
from ..ring.stability import validate
from .operations import JOBS

__all__ = ["warm_kernels", "warm_solvers", "warm_up"]


def warm_up() -> None:
    """Load the compiled kernels and solvers once, so the first request is not the slow one."""
    warm_solvers()
    warm_kernels()


def warm_solvers() -> None:
    """The ring and graph solvers' first calls, with the kernels they compile."""
    from ..graph.exact.forest_speed import speed_factor

    solve = JOBS["worst_case"]

    solve({"model": "SI", "alpha": "3/10", "gamma": "3/5"})
    solve({"model": "DI", "alpha": "3/10", "gamma": "3/5", "n": 10})
    at = realize("DI", alpha="1/2", gamma="3/5", n=6, ties="strict")
    validate(alpha="1/2", profile=at.profile, policy=at.policy)
    simulate(alpha="1/2", beta=1, n=6, policy=at, steps=100)
    static = realize("SI", alpha="1/2", gamma="3/5", n=6, ties="strict")  # the engine's per-step and jump kernels
    simulate(alpha="1/2", beta=1, n=6, policy=static, steps=100)
    simulate(alpha="1/2", beta=25, n=6, policy=static, steps=100)
    # graphs: the forest DP's kernels (int32 tables on a tree, int64 in the pendant fold), this
    # machine's speed on them, the portfolio and the graph MILP (so their first request is not cut short)
    solve({"model": "SI", "alpha": "3/10", "budget": 2, "graph": {"family": "path", "n": 6}})
    solve({"model": "SI", "alpha": "3/10", "budget": 2, "graph": {"edges": [[0, 1], [1, 2], [1, 3], [3, 4]]}})
    speed_factor()
    solve({"model": "SI", "alpha": "3/10", "budget": 2, "graph": {"edges": [[0, 1], [1, 2], [2, 0], [2, 3]]}})


def warm_kernels() -> None:
    """The numba kernels :func:`warm_solvers` leaves cold: bit-packed lanes, the per-step and
    the weighted engine, the ring's static DP, SU's minimum cuts (Dinic; a tree's DP), the
    forest Lagrangian and the layout of large graphs (each compiled once, then cached on disk)."""
    import networkx as nx

    from ..graph.draw.layout import SMALL_GRAPH, layout
    from ..graph.exact.forest_lagrangian import forest_lagrangian
    from ..graph.read.graphs import parse_graph
    from ..graph.uninformed.api import uninformed

    static = realize("SI", alpha="1/2", gamma="3/5", n=6, ties="strict")
    simulate(alpha="1/2", beta=1, n=6, policy=static, steps=100, lanes=4)
    simulate(alpha="1/2", beta=0.001, graph=nx.cycle_graph(6), policy={"x_adversaries": [0]}, steps=100, occupancy=True)
    weighted = nx.path_graph(4)
    nx.set_edge_attributes(weighted, 2, "weight")
    simulate(alpha="1/2", beta=1, graph=weighted, weight="weight", policy={"x_adversaries": [0]}, steps=100)
    validate(alpha="1/2", profile=static.profile, policy=static.policy)
    for graph in (nx.cycle_graph(5), nx.path_graph(5)):
        uninformed("SU", alpha="1/5", budget=1, graph=graph)
    forest_lagrangian(parse_graph(nx.path_graph(6)), Fraction(3, 10), 2, "adversary")
    layout(parse_graph(nx.path_graph(SMALL_GRAPH + 1)))
