"""Graphs as input: a networkx graph, an edge list with labels, a named family, or a file.

Every form becomes a :class:`Graph`: agents 0..n−1 with their labels kept, and the edges
as an (m, 2) integer array with i < j.  Self-loops, multi-edges, an empty edge set and
unknown families are refused with :class:`InvalidInput` naming the field; isolated agents
are allowed (they play alone: any action is stable for them unless an adversary decides).

**Weights** (optional): a weighted edge pays w·(1+α) at x–x and w at y–y, w a positive
rational.  They are read the networkx way, from the edge attribute named by ``weight``
(``None``, the default, is the paper's unweighted game; an edge without the attribute
weighs 1, but an attribute no edge carries is refused), or from an edge list's third
entry.  They are kept exactly as integers ``weights`` over one common ``weight_scale``.
An unweighted call on a graph whose edges carry a ``weight`` attribute records it in
``unused_weight``, so that results can say the weights were not used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from typing import Literal, get_args

import networkx as nx
import numpy as np

from ...errors import InvalidInput
from ...model import to_rational

__all__ = [
    "MAX_GRAPH_NODES",
    "MAX_GRAPH_EDGES",
    "FAMILIES",
    "Family",
    "Graph",
    "graph_from_networkx",
    "label_text",
    "parse_graph",
]

MAX_GRAPH_NODES = 1_000_000
MAX_GRAPH_EDGES = 5_000_000
MAX_WEIGHT_SCALE = 10**9  # the weights' common denominator and largest scaled weight


@dataclass(frozen=True, eq=False)
class Graph:
    """An undirected simple graph on agents 0..n−1 (``labels[i]`` is agent i's name)."""

    labels: tuple
    edges: np.ndarray  # (m, 2) int64, each row i < j, no repeats
    name: str = "graph"
    transitive: bool = False  # vertex-transitive by construction (ring, k-ring, torus families)
    weights: np.ndarray | None = None  # int64 per edge, w_e = weights[e] / weight_scale; None: all 1
    weight_scale: int = 1
    unused_weight: str | None = None  # an edge attribute carrying weights that the call did not use

    @property
    def weighted(self) -> bool:
        return self.weights is not None

    @cached_property
    def edge_weights(self) -> np.ndarray:
        """The scaled weights r_e (int64; all 1 when unweighted): w_e = r_e / weight_scale."""
        return np.ones(self.m, dtype=np.int64) if self.weights is None else self.weights

    @cached_property
    def weighted_degrees(self) -> np.ndarray:
        """Σ r_e over the edges at each agent (the degree when unweighted)."""
        out = np.zeros(self.n, dtype=np.int64)
        np.add.at(out, self.edges[:, 0], self.edge_weights)
        np.add.at(out, self.edges[:, 1], self.edge_weights)
        return out

    @property
    def total_weight(self) -> Fraction:
        """Σ_E w_e (|E| when unweighted)."""
        return Fraction(int(self.edge_weights.sum()), self.weight_scale)

    def weight(self, e: int) -> Fraction:
        return Fraction(int(self.edge_weights[e]), self.weight_scale)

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
    def csr_weights(self) -> np.ndarray:
        """r_e aligned with :attr:`csr`'s neighbour list (all 1 when unweighted)."""
        both = np.concatenate([self.edges, self.edges[:, ::-1]])
        r = np.concatenate([self.edge_weights, self.edge_weights])
        return r[np.lexsort((both[:, 1], both[:, 0]))]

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
        """Label → agent, by the label itself and by its text (``"0,2"`` finds ``(0, 2)``)."""
        index = {label_text(lab): i for i, lab in enumerate(self.labels)}
        index.update({lab: i for i, lab in enumerate(self.labels)})
        return index

    @property
    def label_texts(self) -> tuple:
        """:func:`label_text` of every agent's label, in agent order."""
        return tuple(label_text(lab) for lab in self.labels)

    def indicator(self, labels, field: str) -> np.ndarray:
        """A 0/1 array marking the agents of ``labels`` (for placements); ``field[k]``
        names a label the graph does not have."""
        out = np.zeros(self.n, dtype=np.int64)
        for k, lab in enumerate(labels):
            if lab not in self._index:
                raise InvalidInput(f"{field}[{k}]", f"no agent labelled {lab!r} in the graph{self._other_type(lab)}")
            out[self._index[lab]] = 1
        return out

    def _other_type(self, lab) -> str:
        """A hint when ``lab`` names an agent as text that the graph labels by a number, or back."""
        other = str(lab) if isinstance(lab, int) else int(lab) if isinstance(lab, str) and lab.isdigit() else None
        if other is None or other not in self._index:
            return ""
        kind = "number" if isinstance(other, int) else "text"
        return f" (an agent is labelled by the {kind} {other!r}: write {other!r}, not {lab!r})"

    def to_networkx(self) -> nx.Graph:
        g = nx.Graph()
        g.add_nodes_from(range(self.n))
        g.add_edges_from(self.edges.tolist())
        return g


def label_text(node):
    """An agent's label as JSON and the command line write it: integers and strings as they
    are, a tuple (networkx's grids: ``(0, 2)``) as its entries joined by commas (``"0,2"``),
    anything else as ``str``.  Python keeps the node itself (:attr:`Graph.labels`)."""
    if isinstance(node, (bool, np.bool_)):
        return str(node)
    if isinstance(node, (int, np.integer)):
        return int(node)
    if isinstance(node, str):
        return node
    if isinstance(node, tuple):
        return ",".join(str(x) for x in node)
    return str(node)


def _short(number: int) -> str:
    """``number`` in full up to 15 digits, else as about 10^k (k its digits less one)."""
    text = str(number)
    return text if len(text) <= 15 else f"about 10^{len(text) - 1}"


def _scaled_weights(values: list, field: str) -> tuple[np.ndarray, int]:
    """(integer weights, common scale) of positive rationals; ``field[k]`` names a bad one."""
    exact = []
    for k, value in enumerate(values):
        try:
            w = to_rational(value, field=f"{field}[{k}]")
        except InvalidInput:
            raise InvalidInput(
                f"{field}[{k}]", f"weight must be a positive rational (3/2, 0.5, 2), got {value!r}"
            ) from None
        if w <= 0:
            raise InvalidInput(f"{field}[{k}]", f"weight must be positive, got {value!r}")
        exact.append(w)
    scale = math.lcm(*(w.denominator for w in exact)) if exact else 1
    scaled = [int(w * scale) for w in exact]
    if scale > MAX_WEIGHT_SCALE or max(scaled, default=0) > MAX_WEIGHT_SCALE:
        raise InvalidInput(
            field,
            f"the weights need a common denominator of {_short(scale)} (scaled weights up to "
            f"{_short(max(scaled))}), over the {MAX_WEIGHT_SCALE} exact arithmetic keeps fast; "
            "round them to fewer digits",
        )
    return np.array(scaled, dtype=np.int64), scale


def _from_pairs(
    labels: list, pairs: list, name: str, field: str, weights: list | None = None, unused: str | None = None
) -> Graph:
    if len(labels) > MAX_GRAPH_NODES:
        raise InvalidInput(field, f"at most {MAX_GRAPH_NODES} agents, got {len(labels)}")
    if len(pairs) > MAX_GRAPH_EDGES:
        raise InvalidInput(field, f"at most {MAX_GRAPH_EDGES} edges, got {len(pairs)}")
    if not pairs:
        raise InvalidInput(field, "the graph has no edges")
    index: dict[object, int] = {}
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
    edges = np.array(rows, dtype=np.int64).reshape(-1, 2)
    if weights is None:
        return Graph(tuple(labels), edges, name, unused_weight=unused)
    r, scale = _scaled_weights(weights, f"{field}.edges")
    return Graph(tuple(labels), edges, name, weights=r, weight_scale=scale)


def graph_from_networkx(
    g, name: str = "networkx graph", field: str = "graph", weight: str | None = None, weight_field: str = "weight"
) -> Graph:
    if g.is_directed():
        raise InvalidInput(field, "expected an undirected graph")
    if g.is_multigraph():
        raise InvalidInput(field, "multigraphs are refused: give each edge once")
    labels = [v.item() if isinstance(v, np.generic) else v for v in g.nodes]
    if len({label_text(v) for v in labels}) != len(labels):
        raise InvalidInput(field, "two agents have the same label once written as text")
    relabel = dict(zip(g.nodes, labels))
    edges = list(g.edges(data=True))
    pairs = [(relabel[u], relabel[v]) for u, v, _ in edges]
    if weight is None:
        unused = "weight" if any("weight" in d for _, _, d in edges) else None
        return _from_pairs(labels, pairs, name, field, unused=unused)
    if not any(weight in d for _, _, d in edges):
        raise InvalidInput(weight_field, f"no edge has the attribute {weight!r}")
    return _from_pairs(labels, pairs, name, field, weights=[d.get(weight, 1) for _, _, d in edges])


def _from_text(spec: dict, field: str, weight: str | None) -> Graph:
    """``{"text": "a b\\nb c", "weight": ATTR, "name": ...}``: an edge list's text, read as an
    edge-list file is (a third column is the weight when ``weight`` is given)."""
    from .files import parse_edge_list

    unknown = set(spec) - {"text", "weight", "name"}
    if unknown:
        raise InvalidInput(f"{field}.{sorted(unknown)[0]}", "does not go with text (an edge list's text)")
    text, attr = spec["text"], spec.get("weight", weight)
    if not isinstance(text, str):
        raise InvalidInput(f"{field}.text", f"expected an edge list's text, got {type(text).__name__}")
    if attr is not None and (not isinstance(attr, str) or not attr):
        raise InvalidInput(f"{field}.weight", f"expected the name of an edge attribute, got {attr!r}")
    name = spec.get("name", "edge list")
    return parse_edge_list(text, name=str(name), field=f"{field}.text", weighted=attr is not None)


def _from_edge_list(spec: dict, field: str) -> Graph:
    unknown = set(spec) - {"edges", "nodes", "name"}
    if unknown:
        key = sorted(unknown)[0]
        why = (
            "an edge list gives its weights as each edge's third entry, [u, v, w]"
            if key == "weight"
            else "unknown field (expected edges, nodes, name)"
        )
        raise InvalidInput(f"{field}.{key}", why)
    edges = spec.get("edges")
    if not isinstance(edges, (list, tuple)):
        raise InvalidInput(f"{field}.edges", "expected a list of [u, v] pairs (or [u, v, weight] triples)")
    weighted = any(isinstance(e, (list, tuple)) and len(e) == 3 for e in edges)
    pairs, weights = [], []
    for k, e in enumerate(edges):
        size = 3 if weighted else 2
        if not isinstance(e, (list, tuple)) or len(e) != size or not all(_is_label(x) for x in e[:2]):
            shape = "[u, v, weight] (the list is weighted: every edge needs its weight)" if weighted else "[u, v]"
            raise InvalidInput(
                f"{field}.edges[{k}]", f"expected {shape} with agent labels (integers or strings), got {e!r}"
            )
        pairs.append((e[0], e[1]))
        if weighted:
            weights.append(e[2])
    nodes = spec.get("nodes", [])
    if not isinstance(nodes, (list, tuple)) or not all(_is_label(x) for x in nodes):
        raise InvalidInput(f"{field}.nodes", "expected a list of agent labels (integers or strings)")
    return _from_pairs(
        list(nodes), pairs, str(spec.get("name", "edge list")), field, weights=weights if weighted else None
    )


def _is_label(x) -> bool:
    return (isinstance(x, int) and not isinstance(x, bool)) or (isinstance(x, str) and 0 < len(x) <= 200)


def parse_graph(graph, *, field: str = "graph", weight: str | None = None) -> Graph:
    """A :class:`Graph` from a networkx graph, ``{"edges": [[u, v], ...] or [[u, v, w], ...],
    "nodes": [...]}``, ``{"family": name, ...parameters, "weight": attribute}`` (see
    :data:`FAMILIES`) or a :class:`Graph`.  ``weight`` names the networkx edge attribute to
    read as weights (module docstring)."""
    if isinstance(graph, Graph):
        return graph
    if weight is not None and (not isinstance(weight, str) or not weight):
        raise InvalidInput("weight", f"expected the name of an edge attribute, got {weight!r}")
    if isinstance(graph, nx.Graph):
        return graph_from_networkx(graph, field=field, weight=weight)
    if isinstance(graph, dict):
        if "family" in graph:
            from dataclasses import replace

            from .families import family_graph

            params = {k: v for k, v in graph.items() if k not in ("family", "weight")}
            attr = graph.get("weight", weight)
            if attr is not None and (not isinstance(attr, str) or not attr):
                raise InvalidInput(f"{field}.weight", f"expected the name of an edge attribute, got {attr!r}")
            built = graph_from_networkx(
                *family_graph(graph["family"], params, field),
                field=field,
                weight=attr,
                weight_field=f"{field}.weight" if "weight" in graph else "weight",
            )
            return replace(built, transitive=graph["family"] in ("ring", "k-ring", "torus") and not built.weighted)
        if "text" in graph:
            return _from_text(graph, field, weight)
        if weight is not None:
            raise InvalidInput("weight", "an edge list gives its weights as each edge's third entry, [u, v, w]")
        return _from_edge_list(graph, field)
    raise InvalidInput(field, "expected a networkx Graph, {'edges': [...]} or {'family': ..., ...}")


Family = Literal[
    "ring",
    "k-ring",
    "path",
    "grid",
    "torus",
    "random-regular",
    "erdos-renyi",
    "watts-strogatz",
    "barabasi-albert",
    "karate",
    "florentine",
    "davis",
    "les-miserables",
    "tutte",
]
FAMILIES: tuple[str, ...] = get_args(Family)
