"""Named graph families and the classic data sets networkx ships, with checked parameters.

``{"family": "ring", "n": 20}``, ``{"family": "k-ring", "n": 30, "k": 2}`` (circulant: each
agent linked to the k nearest on each side), ``path`` (n), ``grid`` / ``torus`` (rows,
cols), ``random-regular`` (n, d, seed), ``erdos-renyi`` (n, p, seed), ``watts-strogatz``
(n, k, p, seed: k nearest neighbours, rewiring probability p), ``barabasi-albert`` (n, m,
seed), and the data sets ``karate``, ``florentine``, ``davis``, ``les-miserables``,
``tutte``.  Random families need a ``seed`` so that a graph is reproducible.
"""

from __future__ import annotations

from fractions import Fraction

import networkx as nx

from ...errors import InvalidInput
from .graphs import FAMILIES

__all__ = ["family_graph"]

_SIZE = 100_000


def _int(params: dict, key: str, field: str, low: int, high: int, default=None) -> int:
    value = params.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InvalidInput(f"{field}.{key}", f"must be an integer in [{low}, {high}], got {value!r}")
    return value


def _prob(params: dict, key: str, field: str) -> float:
    value = params.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise InvalidInput(f"{field}.{key}", f"must be a probability in [0, 1], got {value!r}")
    try:
        p = Fraction(str(value))
    except (ValueError, ZeroDivisionError):
        raise InvalidInput(f"{field}.{key}", f"must be a probability in [0, 1], got {value!r}") from None
    if not 0 <= p <= 1:
        raise InvalidInput(f"{field}.{key}", f"must be a probability in [0, 1], got {value!r}")
    return float(p)


def _check_keys(params: dict, allowed: set, field: str, family: str) -> None:
    unknown = set(params) - allowed
    if unknown:
        raise InvalidInput(
            f"{field}.{sorted(unknown)[0]}",
            f"not a parameter of {family} (its parameters: {', '.join(sorted(allowed)) or 'none'})",
        )


def _builders(field: str):
    f = field

    def ring(p):
        return nx.cycle_graph(_int(p, "n", f, 3, _SIZE))

    def k_ring(p):
        n = _int(p, "n", f, 3, _SIZE)
        k = _int(p, "k", f, 1, max(1, (n - 1) // 2))
        return nx.circulant_graph(n, list(range(1, k + 1)))

    def grid(p, periodic=False):
        low = 3 if periodic else 1
        return nx.grid_2d_graph(_int(p, "rows", f, low, 1000), _int(p, "cols", f, low, 1000), periodic=periodic)

    def random_regular(p):
        n = _int(p, "n", f, 2, _SIZE)
        d = _int(p, "d", f, 1, n - 1)
        if n * d % 2:
            raise InvalidInput(f"{f}.d", f"n·d must be even, got n = {n}, d = {d}")
        return nx.random_regular_graph(d, n, seed=_int(p, "seed", f, 0, 2**31 - 1))

    def watts_strogatz(p):
        n = _int(p, "n", f, 3, _SIZE)
        return nx.watts_strogatz_graph(
            n, _int(p, "k", f, 2, n - 1), _prob(p, "p", f), seed=_int(p, "seed", f, 0, 2**31 - 1)
        )

    def barabasi_albert(p):
        n = _int(p, "n", f, 2, _SIZE)
        return nx.barabasi_albert_graph(n, _int(p, "m", f, 1, n - 1), seed=_int(p, "seed", f, 0, 2**31 - 1))

    def erdos_renyi(p):
        return nx.gnp_random_graph(_int(p, "n", f, 1, 10_000), _prob(p, "p", f), seed=_int(p, "seed", f, 0, 2**31 - 1))

    return {
        "ring": (ring, {"n"}),
        "k-ring": (k_ring, {"n", "k"}),
        "path": (lambda p: nx.path_graph(_int(p, "n", f, 2, _SIZE)), {"n"}),
        "grid": (grid, {"rows", "cols"}),
        "torus": (lambda p: grid(p, periodic=True), {"rows", "cols"}),
        "random-regular": (random_regular, {"n", "d", "seed"}),
        "erdos-renyi": (erdos_renyi, {"n", "p", "seed"}),
        "watts-strogatz": (watts_strogatz, {"n", "k", "p", "seed"}),
        "barabasi-albert": (barabasi_albert, {"n", "m", "seed"}),
        "karate": (lambda p: nx.karate_club_graph(), set()),
        "florentine": (lambda p: nx.florentine_families_graph(), set()),
        "davis": (lambda p: nx.davis_southern_women_graph(), set()),
        "les-miserables": (lambda p: nx.les_miserables_graph(), set()),
        "tutte": (lambda p: nx.tutte_graph(), set()),
    }


def family_graph(family, params: dict, field: str = "graph") -> tuple[nx.Graph, str]:
    """(networkx graph, name) of a named family with checked parameters."""
    builders = _builders(field)
    if family not in builders:
        raise InvalidInput(f"{field}.family", f"must be one of {', '.join(FAMILIES)}, got {family!r}")
    build, allowed = builders[family]
    _check_keys(params, allowed, field, family)
    g = nx.Graph(build(params))  # the data sets carry edge weights: the game ignores them
    name = family + "".join(f" {k}={params[k]}" for k in sorted(params))
    return g, name


_DATA_SETS = {
    "karate": (34, 78),
    "florentine": (15, 20),
    "davis": (32, 89),
    "les-miserables": (77, 254),
    "tutte": (46, 69),
}


def _listed_agents(nodes, edges) -> int:
    """The distinct labels among ``nodes`` and the edges' two ends (2 per edge, plus the
    nodes, when an entry cannot be read so: the reader will refuse it anyway)."""
    try:
        labels = {repr(v) for v in nodes}
        for e in edges:
            labels.add(repr(e[0]))
            labels.add(repr(e[1]))
        return len(labels)
    except (TypeError, IndexError, KeyError):
        return len(nodes) + 2 * len(edges)


def size_bound(spec: dict) -> tuple[int, int]:
    """Upper bounds on (agents, edges) of a graph specification, without building it (so
    that a service can refuse a graph over its limits before any work)."""
    if "text" in spec:
        lines = str(spec["text"]).count("\n") + 1
        return 2 * lines, lines
    if "family" not in spec:
        edges = spec.get("edges") or []
        return _listed_agents(spec.get("nodes") or [], edges), len(edges)
    fam = spec["family"]
    if fam in _DATA_SETS:
        return _DATA_SETS[fam]

    def num(key, default=0):
        v = spec.get(key, default)
        return v if isinstance(v, int) and not isinstance(v, bool) else default

    n = num("n")
    if fam in ("grid", "torus"):
        n = num("rows") * num("cols")
        return n, 2 * n
    per_agent = {
        "ring": 1,
        "path": 1,
        "k-ring": num("k", 1),
        "random-regular": max(num("d", 1), 1) / 2,
        "watts-strogatz": max(num("k", 2), 2) / 2,
        "barabasi-albert": max(num("m", 1), 1),
    }
    if fam == "erdos-renyi":
        return n, n * (n - 1) // 2
    return n, int(n * per_agent.get(fam, n))
