"""Attacks remembered across calls in this process, so that a larger budget never answers
worse than an attack already found with a smaller one (an attack valid with B adversaries
is valid with more), and a curve, sweep or job on one graph reuses its attacks.

Keyed by the graph's edges (and weights), α and the tie convention; for each number of adversaries the
attack of least efficiency is kept (each validated by a minimum cut when it was found).
"""

from __future__ import annotations

import hashlib
import threading
from collections import OrderedDict
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from ..validate.attack import GraphAttack

__all__ = ["AttackMemory", "MEMORY"]


class AttackMemory:
    """An LRU of ``graphs`` keys, each with at most ``per_graph`` attack sizes."""

    def __init__(self, graphs: int = 32, per_graph: int = 128):
        self.graphs, self.per_graph = graphs, per_graph
        self._store: OrderedDict[tuple, dict[int, GraphAttack]] = OrderedDict()
        self._lock = threading.Lock()

    @staticmethod
    def key(graph: Graph, alpha: Fraction, ties: str) -> tuple:
        h = hashlib.blake2b(np.ascontiguousarray(graph.edges).tobytes(), digest_size=16)
        if graph.weighted:
            h.update(np.ascontiguousarray(graph.edge_weights).tobytes() + str(graph.weight_scale).encode())
        return graph.n, h.hexdigest(), alpha, ties

    def remember(self, graph: Graph, alpha: Fraction, ties: str, attack: GraphAttack) -> None:
        size = len(attack.x_adversaries) + len(attack.y_adversaries)
        if size == 0:
            return
        k = self.key(graph, alpha, ties)
        with self._lock:
            sizes = self._store.setdefault(k, {})
            self._store.move_to_end(k)
            old = sizes.get(size)
            if old is None or attack.efficiency < old.efficiency:
                sizes[size] = attack
            while len(sizes) > self.per_graph:
                del sizes[max(sizes, key=lambda s: sizes[s].efficiency)]
            while len(self._store) > self.graphs:
                self._store.popitem(last=False)

    def recall(
        self, graph: Graph, alpha: Fraction, ties: str, budget: int, protected: np.ndarray | None = None, most: int = 8
    ) -> list[GraphAttack]:
        """The best ``most`` remembered attacks with at most ``budget`` adversaries, none on
        a ``protected`` agent."""
        with self._lock:
            sizes = dict(self._store.get(self.key(graph, alpha, ties), {}))
        blocked = set() if protected is None else set(np.flatnonzero(protected).tolist())
        fit = [
            a for s, a in sizes.items() if s <= budget and not blocked.intersection(a.x_adversaries + a.y_adversaries)
        ]
        return sorted(fit, key=lambda a: a.efficiency)[:most]

    def clear(self) -> None:
        with self._lock:
            self._store.clear()


MEMORY = AttackMemory()
