"""Graph files: edge lists, GraphML, GML and node-link JSON, the format chosen by suffix."""

from __future__ import annotations

import json
import shlex
from pathlib import Path

import networkx as nx

from ...errors import InvalidInput
from .graphs import Graph, graph_from_networkx

__all__ = ["EDGE_LIST_SUFFIXES", "FILE_FORMATS", "parse_edge_list", "read_graph_file"]


EDGE_LIST_SUFFIXES = (".txt", ".edges", ".edgelist", ".el")
FILE_FORMATS = "edge list (.txt, .edges, .edgelist, .el), GraphML (.graphml), GML (.gml) or node-link JSON (.json)"


def read_graph_file(path: str | Path, *, field: str = "graph", weight: str | None = None) -> Graph:
    """A graph file, its format chosen by suffix (:data:`FILE_FORMATS`); labels are kept as
    text.  An edge list has one ``u v`` per line (``u v w`` with ``weight``: the third column
    is the weight), a lone label per line for an agent without edges, ``#`` comments and
    quotes for labels with spaces; any other line is refused with its number.  GraphML, GML
    and JSON read ``weight`` as the edge attribute of that name."""
    p = Path(path)
    if not p.is_file():
        raise InvalidInput(field, f"no such file: {path}")
    suffix = p.suffix.lower()
    if suffix not in EDGE_LIST_SUFFIXES + (".graphml", ".gml", ".json"):
        raise InvalidInput(
            field, f"{p.name}: unknown graph file format {suffix or '(no suffix)'!r}; expected {FILE_FORMATS}"
        )
    try:
        if suffix == ".graphml":
            g = nx.read_graphml(p)
        elif suffix == ".gml":
            g = nx.read_gml(p)
        elif suffix == ".json":
            data = json.loads(p.read_text())
            # networkx ≥ 3.4 writes node-link data with "edges", older releases with "links"
            key = "links" if isinstance(data, dict) and "links" in data and "edges" not in data else "edges"
            g = nx.node_link_graph(data, edges=key)
        else:
            g = _read_edge_list(p, field, weight is not None)
            weight = "weight" if weight is not None else None
    except InvalidInput:
        raise
    except Exception as err:  # noqa: BLE001 - a parser's error is bad input here
        raise InvalidInput(field, f"cannot read {p.name}: {err}") from None
    return graph_from_networkx(g, name=p.stem, field=field, weight=weight)


def parse_edge_list(
    text: str,
    *,
    name: str = "edge list",
    field: str = "graph",
    weighted: bool = False,
    how_to_weigh: str = 'with "weight" set',
) -> Graph:
    """An edge list's text, read as an edge-list file is (:func:`read_graph_file`): one
    ``u v`` per line (``u v w`` when ``weighted``), a lone label for an agent without edges,
    ``#`` comments, quotes for labels with spaces; labels are text.  The command line's
    files, HTTP's ``{"text": ...}`` and the web page all read edge lists here, so they
    accept and refuse the same lines with the same messages (``line 3: ...``);
    ``how_to_weigh`` says in them how to read a third column as weights."""
    g = _edge_list_graph(text, "line", field, weighted, how_to_weigh)
    return graph_from_networkx(g, name=name, field=field, weight="weight" if weighted else None)


def _read_edge_list(p: Path, field: str, weighted: bool) -> nx.Graph:
    return _edge_list_graph(p.read_text(), f"{p.name} line", field, weighted, "with --weight")


def _edge_list_graph(text: str, where_prefix: str, field: str, weighted: bool, how_to_weigh: str) -> nx.Graph:
    g = nx.Graph()
    for lineno, line in enumerate(text.splitlines(), start=1):
        where = f"{where_prefix} {lineno}"
        try:
            parts = shlex.split(line, comments=True)
        except ValueError as err:
            raise InvalidInput(field, f"{where}: {err}") from None
        if not parts:
            continue
        if len(parts) == 1:
            g.add_node(parts[0])
            continue
        if len(parts) != (3 if weighted else 2):
            hint = (
                "u v w (the file is read with weights)"
                if weighted
                else f"u v (a third column is a weight only {how_to_weigh})"
                if len(parts) == 3
                else "u v"
            )
            raise InvalidInput(field, f"{where}: expected {hint}, got {len(parts)} entries")
        u, v = parts[0], parts[1]
        if u == v:
            raise InvalidInput(field, f"{where}: self-loop at {u}")
        if g.has_edge(u, v):
            raise InvalidInput(field, f"{where}: edge {u}–{v} appears twice")
        if weighted:
            g.add_edge(u, v, weight=parts[2])
        else:
            g.add_edge(u, v)
    return g
