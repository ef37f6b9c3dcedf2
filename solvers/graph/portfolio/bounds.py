"""A proven lower bound on the worst case of any graph, free of any search.

**The all-x comparison.**  Let a be a stochastically stable state under a placement S
(without loss of generality S_x on x-agents and S_y on y-agents).  a maximizes the
potential, so φ(a;S) ≥ φ(all-x;S) = (1+α)Σ_E w_e + (1+α)|S_x|, while φ(a;S) = W½(a) +
(1+α)|S_x| + |S_y| (W½ the half-welfare Σ_E w_e·payoff).  Hence

    W½(a) ≥ (1+α)Σ_E w_e − |S_y| ≥ (1+α)Σ_E w_e − B,

and with ``strict`` (a the unique maximizer, so a ≠ all-x gives a strict inequality, on
the lattice of 1/(qs), s the weights' common denominator) one more step.  Dividing by
(1+α)Σ_E w_e: η ≥ 1 − B/((1+α)Σ_E w_e).
It is tight for the all-y hold of a graph whose all-y needs exactly αΣ_E w_e adversaries.
"""

from __future__ import annotations

from fractions import Fraction

from ..read.graphs import Graph

__all__ = ["all_x_bound"]


def all_x_bound(graph: Graph, alpha: Fraction, budget: int, ties: str) -> Fraction:
    """max(0, 1 − B/((1+α)Σ_E w_e)) (``strict``: B − 1/(qs) in place of B), a proven lower bound."""
    total = (1 + alpha) * graph.total_weight
    step = Fraction(1, alpha.denominator * graph.weight_scale)  # the lattice of φ
    spent = Fraction(budget) - (step if ties == "strict" and budget > 0 else 0)
    return max(Fraction(0), 1 - spent / total)
