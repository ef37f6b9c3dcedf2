"""Layouts for drawing (solvers.graph.draw.layout): a ring is a circle in cycle order, small
graphs are networkx's spring layout, large ones the compiled Fruchterman–Reingold kernel:
in [−1, 1]², deterministic, neighbours closer than strangers, no two agents on one point."""

import networkx as nx
import numpy as np
import pytest

from solvers import InvalidInput
from solvers.graph.read.graphs import parse_graph
from solvers.graph.draw.layout import MAX_DRAW_AGENTS, SMALL_GRAPH, layout


def test_a_ring_is_a_circle_in_cycle_order():
    g = parse_graph({"family": "ring", "n": 12})
    pos = layout(g)
    assert np.allclose(np.hypot(pos[:, 0], pos[:, 1]), 1)
    for u, v in g.edges:
        assert np.linalg.norm(pos[u] - pos[v]) == pytest.approx(2 * np.sin(np.pi / 12))


def test_a_small_graph_is_networkx_spring_layout():
    g = parse_graph({"family": "karate"})
    expected = nx.spring_layout(g.to_networkx(), seed=0, iterations=100)
    assert np.allclose(layout(g), [expected[i] for i in range(g.n)])


@pytest.mark.parametrize(
    "spec",
    [
        {"family": "grid", "rows": 25, "cols": 30},
        {"family": "barabasi-albert", "n": 900, "m": 2, "seed": 3},
        {"family": "erdos-renyi", "n": 800, "p": "1/800", "seed": 2},
    ],
)
def test_a_large_graph_is_spread_with_neighbours_close(spec):
    g = parse_graph(spec)
    assert g.n > SMALL_GRAPH
    pos = layout(g)
    assert np.array_equal(pos, layout(g))
    assert np.isfinite(pos).all() and np.abs(pos).max() == pytest.approx(1)
    diff = pos[:, None, :] - pos[None, :, :]
    dist = np.sqrt((diff**2).sum(-1))[np.triu_indices(g.n, 1)]
    edge = np.linalg.norm(pos[g.edges[:, 0]] - pos[g.edges[:, 1]], axis=1)
    assert edge.mean() < 0.5 * dist.mean()
    assert dist.min() > 0


def test_a_grid_comes_out_unfolded():
    """Grid columns stay in order along one axis: the pivot-MDS start unfolds what a random start folds."""
    g = parse_graph({"family": "grid", "rows": 20, "cols": 30})
    pos = layout(g)
    cols = np.array([i % 30 for i in range(g.n)])
    best = max(abs(np.corrcoef(cols, pos[:, axis])[0, 1]) for axis in (0, 1))
    assert best > 0.95


def test_too_many_agents_to_draw():
    with pytest.raises(InvalidInput, match=f"^graph: pictures are drawn for at most {MAX_DRAW_AGENTS} agents"):
        layout(parse_graph({"family": "path", "n": MAX_DRAW_AGENTS + 1}))
