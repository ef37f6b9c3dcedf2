"""The answers' types: a worst case, the patterns of its profile, a curve along γ."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

from .certificate import Certificate

if TYPE_CHECKING:  # solvers.graph loads only for a graph
    from .graph.api import GraphInfo, LabelledAttack
    from .graph.dynamic.api import DynamicAttack

__all__ = ["Curve", "Pattern", "WorstCase"]


@dataclass(frozen=True)
class Pattern:
    """One ingredient of a worst-case profile.

    ``kind`` is "pattern" (an x-segment of ``lx`` then a y-segment of ``ly`` agents) or a
    limit: "long-x" / "long-y" (asymptotic: arbitrarily long segments; finite n: the
    all-x / all-y ring).  ``adversaries`` is the count one occurrence needs (None for an
    asymptotic limit), ``cost_per_agent`` the adversaries per agent it spends.
    Asymptotic results give ``share`` (fraction of agents), finite ones ``repetitions``.
    """

    kind: str
    lx: int | None
    ly: int | None
    adversaries: int | None
    x_adversaries: int | None
    y_adversaries: int | None
    cost_per_agent: Fraction
    share: Fraction | None = None
    repetitions: int | None = None


@dataclass(frozen=True)
class WorstCase:
    """The least efficiency an adversary of ``model`` can force, and how."""

    model: str
    alpha: Fraction
    gamma: Fraction
    k: int
    n: int | None
    ties: str
    method: str  # the method that gave the answer: "milp", "exact" or, for SU and DU, "closed-form"
    efficiency: Fraction
    patterns: tuple[Pattern, ...]
    policy: str
    budget: int | None  # ⌊γn⌋ for finite n
    adversaries_per_agent: Fraction  # adversaries spent per agent (finite n: adversaries_used / n)
    adversaries_used: int | None  # finite n: the count, offensive included; None for n → ∞
    certificate: Certificate | None = None  # whenever the MILP ran
    proven: bool = True  # False only for an explicit method="milp" that did not prove optimality
    offensive: str = "counted"  # DI on a ring: "free" when the offensive adversary is not counted
    offensive_adversaries: int = 0  # finite DI aggressive: Definition 3's offensive one (not in patterns)
    graph: GraphInfo | None = None  # on a graph: its GraphInfo (name, agents, edges)
    attack: LabelledAttack | None = None  # on a graph: the LabelledAttack (target, adversaries by label)
    protected: tuple | None = None  # on a graph: the agents no adversary could take (labels), if any
    dynamic: DynamicAttack | None = None  # DI on a graph: the policy found, state by state
    note: str = ""  # why the method differs from the one asked for, or why it is not proven

    @property
    def lower_bound(self) -> Fraction | None:
        """A proven lower bound on the worst-case efficiency: the efficiency itself when
        proven, else the MILP's bound (None when it has none)."""
        if self.proven:
            return self.efficiency
        return None if self.certificate is None else self.certificate.lower_bound


@dataclass(frozen=True)
class Curve:
    """Worst-case efficiency along γ (Figure 1's data for one model)."""

    model: str
    alpha: Fraction
    k: int
    n: int | None
    ties: str
    method: str
    gammas: tuple[Fraction, ...]
    efficiencies: tuple[Fraction, ...]
    unproven: tuple[int, ...] = ()  # indices of points an explicit method="milp" did not prove
