"""Dynamic informed (DI) policies on a graph, as data.

A DI policy with budget B is stationary: in state a ∈ {x, y}^N it draws disjoint sets
(S_x, S_y), |S_x| + |S_y| ≤ B, from a distribution π(a).  Only π(a)'s *support* matters as
the noise vanishes (its probabilities do not depend on β), so a policy is stored as the
support of every state: ``adv[s, j, i]`` ∈ {0 none, 1 x-adversary, 2 y-adversary} for the
j-th placement of state s (padded by repeating the first; a repeat changes nothing).  A
deterministic policy has one placement per state.

State codes: bit i of s is set iff agent i plays y; a profile string has one letter per
agent in the graph's agent order.  As a table (the library's and HTTP's form) a policy is
``{profile: [{"x_adversaries": [...], "y_adversaries": [...]}, ...]}`` by label; a state
the table leaves out has the empty placement (no adversary).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import InvalidInput
from ..read.graphs import Graph

__all__ = ["MAX_DI_AGENTS", "MAX_SUPPORT", "DIPolicy", "state_profile", "profile_code"]

MAX_DI_AGENTS = 16
MAX_SUPPORT = 64


def state_profile(code: int, n: int) -> str:
    return "".join("y" if (code >> i) & 1 else "x" for i in range(n))


def profile_code(profile: str) -> int:
    return sum(1 << i for i, c in enumerate(profile) if c == "y")


@dataclass(frozen=True, eq=False)
class DIPolicy:
    """A stationary policy's supports (module docstring); ``budget`` bounds every placement."""

    adv: np.ndarray  # uint8 (2ⁿ, J, n)
    budget: int

    @property
    def n(self) -> int:
        return int(self.adv.shape[2])

    @property
    def deterministic(self) -> bool:
        return bool((self.adv == self.adv[:, :1, :]).all())

    @classmethod
    def static(cls, n: int, sx, sy) -> DIPolicy:
        """The static placement S_x, S_y (0/1 per agent) in every state."""
        row = np.asarray(sx, np.uint8) + 2 * np.asarray(sy, np.uint8)
        return cls(np.broadcast_to(row, (1 << n, 1, n)).copy(), int(row.astype(bool).sum()))

    def placements(self, code: int) -> list[tuple[tuple[int, ...], tuple[int, ...]]]:
        """The distinct placements of state ``code`` as (x agents, y agents), in order."""
        out: list[tuple[tuple[int, ...], tuple[int, ...]]] = []
        for row in self.adv[code]:
            pl = (tuple(np.flatnonzero(row == 1).tolist()), tuple(np.flatnonzero(row == 2).tolist()))
            if pl not in out:
                out.append(pl)
        return out

    def table(self, graph: Graph) -> dict[str, list[dict[str, list]]]:
        """The policy as a table by label, every state listed."""
        lab = graph.labels
        return {
            state_profile(s, self.n): [
                {"x_adversaries": [lab[i] for i in xs], "y_adversaries": [lab[i] for i in ys]}
                for xs, ys in self.placements(s)
            ]
            for s in range(1 << self.n)
        }

    @classmethod
    def from_table(cls, graph: Graph, table, budget: int | None = None, field: str = "policy.table") -> DIPolicy:
        """Read a table (module docstring); ``budget`` (default: the largest placement)
        bounds every placement.  Errors name the entry: ``policy.table.<profile>[j]``."""
        n = graph.n
        if n > MAX_DI_AGENTS:
            raise InvalidInput(field, f"DI policies are evaluated on graphs of at most {MAX_DI_AGENTS} agents, got {n}")
        if not isinstance(table, dict):
            raise InvalidInput(field, "expected a mapping profile → list of placements")
        rows: dict[int, list[np.ndarray]] = {}
        for profile, support in table.items():
            where = f"{field}.{profile}"
            if not isinstance(profile, str) or len(profile) != n or set(profile) - {"x", "y"}:
                raise InvalidInput(where, f"a state is {n} letters x or y (one per agent, in agent order)")
            if not isinstance(support, list) or not 1 <= len(support) <= MAX_SUPPORT:
                raise InvalidInput(where, f"expected a list of 1 to {MAX_SUPPORT} placements")
            rows[profile_code(profile)] = [_placement(graph, pl, f"{where}[{j}]") for j, pl in enumerate(support)]
        width = max((len(r) for r in rows.values()), default=1)
        adv = np.zeros((1 << n, width, n), np.uint8)
        for code, support in rows.items():
            adv[code] = np.stack([support[j % len(support)] for j in range(width)])
        used = int(adv.astype(bool).sum(axis=2).max(initial=0))
        if budget is not None and used > budget:
            code, j = np.argwhere(adv.astype(bool).sum(axis=2) > budget)[0]
            raise InvalidInput(
                f"{field}.{state_profile(int(code), n)}[{int(j) % len(rows[int(code)])}]",
                f"places more than the budget of {budget} adversaries",
            )
        return cls(adv, used if budget is None else budget)


def _placement(graph: Graph, pl, where: str) -> np.ndarray:
    if not isinstance(pl, dict) or set(pl) - {"x_adversaries", "y_adversaries"}:
        raise InvalidInput(where, "a placement is {'x_adversaries': [...], 'y_adversaries': [...]}")
    for side in ("x_adversaries", "y_adversaries"):
        labels = list(pl.get(side, ()))
        twice = next((k for k, lab in enumerate(labels) if lab in labels[:k]), None)
        if twice is not None:
            raise InvalidInput(f"{where}.{side}[{twice}]", f"agent {labels[twice]!r} is named twice (one per agent)")
    sx = graph.indicator(pl.get("x_adversaries", ()), f"{where}.x_adversaries")
    sy = graph.indicator(pl.get("y_adversaries", ()), f"{where}.y_adversaries")
    if (sx & sy).any():
        both = graph.labels[int(np.flatnonzero(sx & sy)[0])]
        raise InvalidInput(f"{where}.y_adversaries", f"agent {both!r} has an x- and a y-adversary (one per agent)")
    return (sx + 2 * sy).astype(np.uint8)
