"""solvers.graph.draw.pictures: the attack picture's legend, labels and sizes."""

import re

import networkx as nx
import pytest

from solvers import InvalidInput
from solvers.graph.draw.pictures import MAX_LABELLED_AGENTS, render_attack
from solvers.graph.read.graphs import parse_graph


def _svg(graph, **kw) -> str:
    return render_attack(graph, "x" * (graph.n - 2) + "yy", [0], [graph.n - 1], fmt="svg", **kw).decode()


def test_labels_are_written_beside_the_agents_in_their_text_form():
    g = parse_graph(nx.grid_2d_graph(3, 3))
    texts = set(re.findall(r"<text[^>]*>([^<]*)</text>", _svg(g, labels=True)))
    assert {"0,0", "1,2", "2,2"} <= texts and "x-adversary" in texts
    assert "0,0" not in set(re.findall(r"<text[^>]*>([^<]*)</text>", _svg(g)))


@pytest.mark.parametrize("graph", [nx.path_graph(6), nx.star_graph(12), nx.grid_2d_graph(5, 5)])
def test_the_legend_is_in_a_strip_below_every_agent(graph):
    """SVG y grows downwards: every legend entry lies below every agent drawn."""
    svg = _svg(parse_graph(graph))
    drawing, legend = svg.split('<g id="legend_1">')
    agents_y = [float(y) for y in re.findall(r'<use [^>]*y="([\d.]+)"', drawing)]
    legend_y = [float(y) for y in re.findall(r'<use [^>]*y="([\d.]+)"', legend)]
    assert len(agents_y) >= graph.number_of_nodes() and legend_y and min(legend_y) > max(agents_y) + 5


def test_labels_on_a_graph_too_large_to_read_are_refused():
    g = parse_graph({"family": "ring", "n": MAX_LABELLED_AGENTS + 1})
    with pytest.raises(InvalidInput, match="^labels: "):
        _svg(g, labels=True)
