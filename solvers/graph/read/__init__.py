"""Reading graphs: networkx graphs, edge lists, named families and files become a :class:`Graph`."""

from ...lazy import lazy_exports

_EXPORTS = {
    "FAMILIES": ".graphs",
    "Graph": ".graphs",
    "MAX_GRAPH_EDGES": ".graphs",
    "MAX_GRAPH_NODES": ".graphs",
    "family_graph": ".families",
    "parse_graph": ".graphs",
    "FILE_FORMATS": ".files",
    "graph_from_networkx": ".graphs",
    "read_graph_file": ".files",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
