"""The cuts of the DI search, shared across its targets (:mod:`.master` for the cut)."""

from __future__ import annotations

import numpy as np

from ..exact.automorphisms import automorphisms
from ..read.graphs import Graph
from .master import cut_values, ranked_moves

__all__ = ["CutPool"]


class CutPool:
    """Cuts from trees into states: a tree into s ≠ t gives a valid cut for every target t,
    whatever the policy, so the cuts found for one target serve every later one, each with
    its images under the graph's automorphisms.  Stored as (root, A) of
    :func:`.master.ranked_moves`."""

    def __init__(self, graph: Graph):
        n, codes = graph.n, np.arange(1 << graph.n, dtype=np.int64)
        self.maps = []
        for pi in automorphisms(graph, limit=8 * n, seconds=0.5):
            image = np.zeros(codes.size, np.int64)
            for i in range(n):
                image |= ((codes >> i) & 1) << int(pi[i])
            self.maps.append(image)
        self.roots: list[int] = []
        self.allowed: list[np.ndarray] = []
        self.seen: set[bytes] = set()

    def add(self, succ: np.ndarray) -> list[int]:
        """Store the cuts of ``succ`` and its images; the indices of the new ones."""
        new = []
        for image in self.maps:
            mapped = np.full(succ.size, -1, np.int64)
            has = succ >= 0
            mapped[image[has]] = image[succ[has]]
            key = mapped.tobytes()
            if key not in self.seen:
                self.seen.add(key)
                new.append(len(self.roots))
                self.roots.append(int(np.flatnonzero(mapped < 0)[0]))
                self.allowed.append(ranked_moves(mapped))
        return new

    def violated(self, t: int, res: np.ndarray, bound: float, skip: set[int]) -> list[int]:
        """The stored cuts (into states ≠ t, not in ``skip``) whose trees weigh less than
        ``bound`` under ``res``, most violated first."""
        if not self.roots:
            return []
        values = cut_values(np.stack(self.allowed), res)
        order = np.argsort(values, kind="stable")
        return [int(k) for k in order if values[k] < bound and self.roots[k] != t and int(k) not in skip]
