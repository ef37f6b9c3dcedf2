"""Any graph: the informed static adversary's worst case, its validation, protection,
simulation and pictures, by stage:

- ``read``: networkx graphs, edge lists, families and files become a :class:`Graph`;
- ``exact``: the forest dynamic program and the bilevel MILP (proven answers);
- ``portfolio``: constructed attacks (tilings, held regions) for what the exact solvers do not finish;
- ``validate``: a placement's stochastically stable states by one minimum cut;
- ``protect``: which agents to protect (column-and-constraint generation);
- ``simulate``: log-linear learning on the graph (compiled kernels);
- ``draw``: layouts and pictures.

The entry points the library exposes are in :mod:`solvers.graph.api`.
"""

from ..lazy import lazy_exports

_EXPORTS = {
    "FAMILIES": ".read",
    "Graph": ".read",
    "parse_graph": ".read",
    "read_graph_file": ".read",
    "GraphInfo": ".api",
    "GraphValidation": ".api",
    "LabelledAttack": ".api",
    "graph_budget": ".api",
    "graph_worst_case": ".api",
    "labelled_attack": ".api",
    "validate_on_graph": ".api",
    "Protection": ".protect",
    "ProtectionCurve": ".protect",
    "protection_curve": ".protect",
    "simulate_on_graph": ".simulate",
    "layout": ".draw",
    "render_attack": ".draw",
    "render_protection_curve": ".draw",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
