"""Graphs as input (solvers.graph.read.graphs, families): every form, labels kept, bad input refused."""

import json

import networkx as nx
import pytest

from solvers import InvalidInput
from solvers.graph.read.families import size_bound
from solvers.graph.read.files import read_graph_file
from solvers.graph.read.graphs import FAMILIES, parse_graph

FAMILY_SPECS = [
    ({"family": "ring", "n": 7}, 7, 7),
    ({"family": "k-ring", "n": 9, "k": 2}, 9, 18),
    ({"family": "path", "n": 5}, 5, 4),
    ({"family": "grid", "rows": 3, "cols": 4}, 12, 17),
    ({"family": "torus", "rows": 3, "cols": 4}, 12, 24),
    ({"family": "random-regular", "n": 10, "d": 3, "seed": 1}, 10, 15),
    ({"family": "erdos-renyi", "n": 12, "p": "1/2", "seed": 3}, 12, None),
    ({"family": "watts-strogatz", "n": 20, "k": 4, "p": 0.1, "seed": 2}, 20, 40),
    ({"family": "barabasi-albert", "n": 20, "m": 2, "seed": 0}, 20, 36),
    ({"family": "karate"}, 34, 78),
    ({"family": "florentine"}, 15, 20),
    ({"family": "davis"}, 32, 89),
    ({"family": "les-miserables"}, 77, 254),
    ({"family": "tutte"}, 46, 69),
]


@pytest.mark.parametrize("spec, n, m", FAMILY_SPECS)
def test_families(spec, n, m):
    g = parse_graph(spec)
    assert g.n == n and (m is None or g.m == m)
    bound = size_bound(spec)
    assert bound[0] >= g.n and bound[1] >= g.m
    assert (g.edges[:, 0] < g.edges[:, 1]).all()


def test_every_family_is_covered():
    assert {s["family"] for s, _, _ in FAMILY_SPECS} == set(FAMILIES)


def test_edge_lists_keep_labels_and_isolated_agents():
    g = parse_graph({"edges": [["a", "b"], ["b", 3]], "nodes": ["z"]})
    assert g.labels == ("z", "a", "b", 3) and g.n == 4 and g.m == 2 and g.degrees.tolist() == [0, 1, 2, 1]


def test_networkx_graphs_keep_their_node_objects_and_write_them_as_text():
    g = parse_graph(nx.grid_2d_graph(2, 2))
    assert set(g.labels) == {(0, 0), (0, 1), (1, 0), (1, 1)} and g.m == 4
    assert set(g.label_texts) == {"0,0", "0,1", "1,0", "1,1"}
    assert g.index((1, 0)) == g.index("1,0")  # the text form names the same agent


def test_a_tuple_labelled_graphs_attack_indexes_the_graph():
    """Issue 21: the attack's labels are the networkx nodes, so G.nodes[v] works on them;
    JSON writes them in their text form."""
    import json

    from solvers import protect, worst_case
    from solvers.report import protection_json, worst_case_json

    G = nx.grid_2d_graph(4, 4)
    nx.set_node_attributes(G, "sensor", "kind")
    wc = worst_case("SI", alpha="3/10", budget=8, graph=G)
    assert wc.proven and len(wc.attack.y_adversaries) == 8
    assert all(G.nodes[v]["kind"] == "sensor" for v in wc.attack.y_adversaries + wc.attack.x_adversaries)
    data = json.loads(json.dumps(worst_case_json(wc)))
    assert data["attack"]["y_adversaries"] == [f"{r},{c}" for r, c in wc.attack.y_adversaries]
    p = protect(graph=G, alpha="3/10", budget=3, protect=1)
    assert all(v in G for v in p.protected) and protection_json(p)["protected"] == [f"{r},{c}" for r, c in p.protected]


@pytest.mark.parametrize(
    "spec, field",
    [
        ({"edges": [[1, 1]]}, "graph.edges[0]"),
        ({"edges": [[1, 2], [2, 1]]}, "graph.edges[1]"),
        ({"edges": []}, "graph"),
        ({"family": "petersen"}, "graph.family"),
        ({"family": "ring", "n": 2}, "graph.n"),
        ({"family": "ring", "n": 5, "k": 1}, "graph.k"),
        ({"family": "random-regular", "n": 5, "d": 3, "seed": 0}, "graph.d"),
        ({"family": "erdos-renyi", "n": 5, "p": 2, "seed": 0}, "graph.p"),
        ({"family": "watts-strogatz", "n": 9, "k": 2, "p": 0.1}, "graph.seed"),
        ({"edges": [[1, True]]}, "graph.edges[0]"),
        ({"edges": [[1, 2]], "colour": 1}, "graph.colour"),
        ({"edges": [[1, 2]], "nodes": [1, 1]}, "graph.nodes"),
        ("ring", "graph"),
    ],
)
def test_bad_graphs_name_the_field(spec, field):
    with pytest.raises(InvalidInput) as err:
        parse_graph(spec)
    assert err.value.field == field


def test_directed_and_multigraphs_are_refused():
    with pytest.raises(InvalidInput, match="undirected"):
        parse_graph(nx.DiGraph([(0, 1)]))
    with pytest.raises(InvalidInput, match="multigraphs"):
        parse_graph(nx.MultiGraph([(0, 1), (0, 1)]))


def test_files(tmp_path):
    (tmp_path / "g.txt").write_text("# a triangle and a loner\na b\nb c\nc a\nloner\n")
    g = read_graph_file(tmp_path / "g.txt")
    assert g.n == 4 and g.m == 3 and "loner" in g.labels
    nx.write_graphml(nx.cycle_graph(5), tmp_path / "c.graphml")
    nx.write_gml(nx.path_graph(4), tmp_path / "p.gml")
    assert read_graph_file(tmp_path / "c.graphml").m == 5 and read_graph_file(tmp_path / "p.gml").m == 3
    data = nx.node_link_data(nx.star_graph(3), edges="edges")  # what networkx writes now
    (tmp_path / "new.json").write_text(json.dumps(data))
    data["links"] = data.pop("edges")  # what it wrote before 3.4
    (tmp_path / "old.json").write_text(json.dumps(data))
    assert read_graph_file(tmp_path / "new.json").m == read_graph_file(tmp_path / "old.json").m == 3
    (tmp_path / "bad.txt").write_text("a a\n")
    with pytest.raises(InvalidInput, match="self-loop"):
        read_graph_file(tmp_path / "bad.txt")
    with pytest.raises(InvalidInput, match="no such file"):
        read_graph_file(tmp_path / "missing.txt")


@pytest.mark.parametrize(
    "spec, agents",
    [
        ({"edges": [[0, j] for j in range(1, 2000)]}, 2000),  # a star: its agents, not twice its edges
        ({"edges": [["a", "b"], ["b", 3]], "nodes": ["z", "a"]}, 4),
        ({"edges": [[1, 2, "3/2"], ["1", 2]]}, 3),  # 1 and "1" are two labels
        ({"edges": [[1], [2, 3]]}, 4),  # unreadable: the loose bound (the reader refuses it)
    ],
)
def test_an_edge_lists_bound_counts_its_distinct_labels(spec, agents):
    assert size_bound(spec)[0] == agents


@pytest.mark.parametrize(
    "edges, asked, hint",
    [
        ([[7, 8], [8, 9]], ["7"], "(an agent is labelled by the number 7: write 7, not '7')"),
        ([["7", "8"], ["8", "9"]], [8], "(an agent is labelled by the text '8': write '8', not 8)"),
        ([[7, 8]], ["x"], None),
    ],
)
def test_a_missing_label_says_when_the_other_type_names_an_agent(edges, asked, hint):
    g = parse_graph({"edges": edges})
    with pytest.raises(InvalidInput) as err:
        g.indicator(asked, "x_adversaries")
    assert err.value.field == "x_adversaries[0]" and err.value.reason.startswith("no agent labelled")
    assert (hint in err.value.reason) if hint else "(an agent" not in err.value.reason
