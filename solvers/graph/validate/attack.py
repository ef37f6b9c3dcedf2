"""Attacks on a graph as the solvers pass them around, each validated by a minimum cut.

:func:`attack_from` turns a placement into a :class:`GraphAttack` whose efficiency is the
placement's own η (:mod:`solvers.graph.validate.mincut`): the least welfare over its
stochastically stable states, an upper bound on the worst case whatever produced it.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import overload

import numpy as np

from ..read.graphs import Graph
from .mincut import graph_static_stability

__all__ = ["GraphAttack", "attack_from", "no_attack", "better"]


@dataclass(frozen=True)
class GraphAttack:
    """A static attack on a graph: who plays what at the target, and who is influenced."""

    profile: tuple[str, ...]  # "x" / "y" per agent, in agent order
    x_adversaries: tuple[int, ...]  # agent indices
    y_adversaries: tuple[int, ...]
    efficiency: Fraction  # η of this placement (min-cut), ≥ the worst case
    unique: bool  # the target is the unique maximizer


def attack_from(graph: Graph, alpha: Fraction, sx: np.ndarray, sy: np.ndarray, ties: str) -> GraphAttack | None:
    st = graph_static_stability(graph, alpha, sx, sy)
    if ties == "strict" and not st.unique:
        return None
    profile = tuple("x" if v else "y" for v in st.worst_profile.tolist())
    return GraphAttack(
        profile, tuple(np.flatnonzero(sx).tolist()), tuple(np.flatnonzero(sy).tolist()), st.efficiency, st.unique
    )


def no_attack(graph: Graph, alpha: Fraction, ties: str) -> GraphAttack:
    """The empty placement; under ``strict`` without a unique maximizer it counts as η = 1."""
    zero = np.zeros(graph.n, dtype=np.int64)
    att = attack_from(graph, alpha, zero, zero, "adversary")
    assert att is not None  # None only under strict ties
    if ties == "strict" and not att.unique:
        return GraphAttack(att.profile, (), (), Fraction(1), False)
    return att


@overload
def better(a: GraphAttack, b: GraphAttack | None) -> GraphAttack: ...
@overload
def better(a: GraphAttack | None, b: GraphAttack) -> GraphAttack: ...
@overload
def better(a: GraphAttack | None, b: GraphAttack | None) -> GraphAttack | None: ...
def better(a: GraphAttack | None, b: GraphAttack | None) -> GraphAttack | None:
    """The attack of lower efficiency (``a`` on a tie; None counts as no attack)."""
    if a is None or (b is not None and b.efficiency < a.efficiency):
        return b
    return a
