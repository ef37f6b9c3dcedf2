"""Graphs as input: a networkx graph, an edge list with labels, a named family, or a file.

Every form becomes a :class:`Graph`: agents 0..n−1 with their labels kept, and the edges
as an (m, 2) integer array with i < j.  Self-loops, multi-edges, an empty edge set and
unknown families are refused with :class:`InvalidInput` naming the field; isolated agents
are allowed (they play alone: any action is stable for them unless an adversary decides).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import networkx as nx
import numpy as np

from ...errors import InvalidInput

__all__ = ["MAX_GRAPH_NODES", "MAX_GRAPH_EDGES", "FAMILIES", "Graph", "parse_graph", "read_graph_file"]

MAX_GRAPH_NODES = 1_000_000
MAX_GRAPH_EDGES = 5_000_000


@dataclass(frozen=True, eq=False)
class Graph:
    """An undirected simple graph on agents 0..n−1 (``labels[i]`` is agent i's name)."""

    labels: tuple
    edges: np.ndarray  # (m, 2) int64, each row i < j, no repeats
    name: str = "graph"
    transitive: bool = False  # vertex-transitive by construction (ring, k-ring, torus families)

    @property
    def n(self) -> int:
        return len(self.labels)

    @property
    def m(self) -> int:
        return int(self.edges.shape[0])

    @cached_property
    def degrees(self) -> np.ndarray:
        return np.bincount(self.edges.ravel(), minlength=self.n).astype(np.int64)

    @cached_property
    def csr(self) -> tuple[np.ndarray, np.ndarray]:
        """(indptr, indices): the neighbours of i are indices[indptr[i]:indptr[i+1]]."""
        both = np.concatenate([self.edges, self.edges[:, ::-1]])
        order = np.lexsort((both[:, 1], both[:, 0]))
        both = both[order]
        indptr = np.zeros(self.n + 1, dtype=np.int64)
        np.cumsum(np.bincount(both[:, 0], minlength=self.n), out=indptr[1:])
        return indptr, both[:, 1].astype(np.int64)

    @cached_property
    def adjacency(self):
        """The symmetric 0/1 adjacency matrix (a scipy CSR array), for graph searches."""
        import scipy.sparse as sp

        indptr, nbrs = self.csr
        return sp.csr_array((np.ones(nbrs.size), nbrs, indptr), shape=(self.n, self.n))

    def index(self, label) -> int:
        try:
            return self._index[label]
        except KeyError:
            raise InvalidInput("graph", f"no agent labelled {label!r}") from None

    @cached_property
    def _index(self) -> dict:
        return {lab: i for i, lab in enumerate(self.labels)}

    def indicator(self, labels, field: str) -> np.ndarray:
        """A 0/1 array marking the agents of ``labels`` (for placements); ``field[k]``
        names a label the graph does not have."""
        out = np.zeros(self.n, dtype=np.int64)
        for k, lab in enumerate(labels):
            if lab not in self._index:
                raise InvalidInput(f"{field}[{k}]", f"no agent labelled {lab!r} in the graph")
            out[self._index[lab]] = 1
        return out

    def to_networkx(self) -> nx.Graph:
        g = nx.Graph()
        g.add_nodes_from(range(self.n))
        g.add_edges_from(self.edges.tolist())
        return g


def _label(node):
    """A JSON-friendly label: ints and strings as they are, anything else as its text."""
    if isinstance(node, (bool, np.bool_)):
        return str(node)
    if isinstance(node, (int, np.integer)):
        return int(node)
    if isinstance(node, str):
        return node
    if isinstance(node, tuple):
        return ",".join(str(x) for x in node)
    return str(node)


def _from_pairs(labels: list, pairs: list, name: str, field: str) -> Graph:
    if len(labels) > MAX_GRAPH_NODES:
        raise InvalidInput(field, f"at most {MAX_GRAPH_NODES} agents, got {len(labels)}")
    if len(pairs) > MAX_GRAPH_EDGES:
        raise InvalidInput(field, f"at most {MAX_GRAPH_EDGES} edges, got {len(pairs)}")
    if not pairs:
        raise InvalidInput(field, "the graph has no edges")
    index = {}
    for lab in labels:
        if lab in index:
            raise InvalidInput(f"{field}.nodes", f"agent {lab!r} is listed twice")
        index[lab] = len(index)
    rows, seen = [], set()
    for k, (u, v) in enumerate(pairs):
        for end in (u, v):
            if end not in index:
                index[end] = len(index)
                labels.append(end)
        i, j = index[u], index[v]
        if i == j:
            raise InvalidInput(f"{field}.edges[{k}]", f"self-loop at {u!r}")
        key = (min(i, j), max(i, j))
        if key in seen:
            raise InvalidInput(f"{field}.edges[{k}]", f"edge {u!r}–{v!r} appears twice (multi-edges are refused)")
        seen.add(key)
        rows.append(key)
    return Graph(tuple(labels), np.array(rows, dtype=np.int64).reshape(-1, 2), name)


def _from_networkx(g, name: str = "networkx graph", field: str = "graph") -> Graph:
    if g.is_directed():
        raise InvalidInput(field, "expected an undirected graph")
    if g.is_multigraph():
        raise InvalidInput(field, "multigraphs are refused: give each edge once")
    labels = [_label(v) for v in g.nodes]
    if len(set(labels)) != len(labels):
        raise InvalidInput(field, "two agents have the same label once written as text")
    relabel = dict(zip(g.nodes, labels))
    return _from_pairs(labels, [(relabel[u], relabel[v]) for u, v in g.edges], name, field)


def _from_edge_list(spec: dict, field: str) -> Graph:
    unknown = set(spec) - {"edges", "nodes", "name"}
    if unknown:
        raise InvalidInput(f"{field}.{sorted(unknown)[0]}", "unknown field (expected edges, nodes, name)")
    edges = spec.get("edges")
    if not isinstance(edges, (list, tuple)):
        raise InvalidInput(f"{field}.edges", "expected a list of [u, v] pairs")
    pairs = []
    for k, e in enumerate(edges):
        if not isinstance(e, (list, tuple)) or len(e) != 2 or not all(_is_label(x) for x in e):
            raise InvalidInput(f"{field}.edges[{k}]", f"expected a pair of agent labels (integers or strings), got {e!r}")
        pairs.append((e[0], e[1]))
    nodes = spec.get("nodes", [])
    if not isinstance(nodes, (list, tuple)) or not all(_is_label(x) for x in nodes):
        raise InvalidInput(f"{field}.nodes", "expected a list of agent labels (integers or strings)")
    return _from_pairs(list(nodes), pairs, str(spec.get("name", "edge list")), field)


def _is_label(x) -> bool:
    return (isinstance(x, int) and not isinstance(x, bool)) or (isinstance(x, str) and 0 < len(x) <= 200)


def parse_graph(graph, *, field: str = "graph") -> Graph:
    """A :class:`Graph` from a networkx graph, ``{"edges": [[u, v], ...], "nodes": [...]}``,
    ``{"family": name, ...parameters}`` (see :data:`FAMILIES`) or a :class:`Graph`."""
    if isinstance(graph, Graph):
        return graph
    if isinstance(graph, nx.Graph):
        return _from_networkx(graph, field=field)
    if isinstance(graph, dict):
        if "family" in graph:
            from .families import family_graph

            from dataclasses import replace

            params = {k: v for k, v in graph.items() if k != "family"}
            built = _from_networkx(*family_graph(graph["family"], params, field), field=field)
            return replace(built, transitive=graph["family"] in ("ring", "k-ring", "torus"))
        return _from_edge_list(graph, field)
    raise InvalidInput(field, "expected a networkx Graph, {'edges': [...]} or {'family': ..., ...}")


def read_graph_file(path: str | Path, *, field: str = "graph") -> Graph:
    """An edge-list (.txt, .edges, .edgelist: one "u v" per line, # comments), GraphML
    (.graphml) or GML (.gml) file; labels are kept as text."""
    p = Path(path)
    if not p.is_file():
        raise InvalidInput(field, f"no such file: {path}")
    suffix = p.suffix.lower()
    try:
        if suffix == ".graphml":
            g = nx.read_graphml(p)
        elif suffix == ".gml":
            g = nx.read_gml(p)
        else:
            g = _read_edge_list(p, field)
    except InvalidInput:
        raise
    except Exception as err:  # noqa: BLE001 - a parser's error is bad input here
        raise InvalidInput(field, f"cannot read {p.name}: {err}") from None
    return _from_networkx(g, name=p.stem, field=field)


def _read_edge_list(p: Path, field: str) -> nx.Graph:
    g = nx.Graph()
    for lineno, line in enumerate(p.read_text().splitlines(), start=1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        parts = text.split()
        if len(parts) == 1:
            g.add_node(parts[0])
            continue
        u, v = parts[0], parts[1]
        if u == v:
            raise InvalidInput(f"{field}", f"{p.name} line {lineno}: self-loop at {u}")
        if g.has_edge(u, v):
            raise InvalidInput(f"{field}", f"{p.name} line {lineno}: edge {u}–{v} appears twice")
        g.add_edge(u, v)
    return g


FAMILIES = ("ring", "k-ring", "path", "grid", "torus", "random-regular", "erdos-renyi", "watts-strogatz",
            "barabasi-albert", "karate", "florentine", "davis", "les-miserables", "tutte")
