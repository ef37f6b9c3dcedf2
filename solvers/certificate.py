"""Solver statuses and the evidence that comes with a MILP answer (docs/methods.md).

HiGHS reports a ``HighsModelStatus``; :func:`status_from_highs` maps every member of that
enum to one of four :class:`Status` values, with ``failed`` as the fallback for anything
unexpected (including members a later HiGHS adds).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from fractions import Fraction

__all__ = ["Status", "status_from_highs", "DinkelbachStep", "PricingRound", "Certificate"]


class Status(str, Enum):
    OPTIMAL = "optimal"
    INFEASIBLE = "infeasible"
    TIME_LIMIT = "time_limit"
    FAILED = "failed"


_HIGHS_STATUS = {
    "kOptimal": Status.OPTIMAL,
    "kInfeasible": Status.INFEASIBLE,
    "kTimeLimit": Status.TIME_LIMIT,
}


def status_from_highs(model_status: object) -> Status:
    """The :class:`Status` of a ``highspy.HighsModelStatus`` (or its name); else ``failed``."""
    name = getattr(model_status, "name", model_status)
    return _HIGHS_STATUS.get(str(name), Status.FAILED)


@dataclass(frozen=True)
class DinkelbachStep:
    """One Dinkelbach iteration: λ_k and N − λ_k·D at the point found, in rationals.

    A step with ``value`` 0 ends the loop and is always decided by the exact oracle, so
    0 there is the proven minimum F(λ_k)."""

    lam: Fraction
    value: Fraction
    source: str = "highs"  # who found the point: "highs" (the MILP) or "exact" (pricing_exact)


@dataclass(frozen=True)
class PricingRound:
    """One column-generation round: master duals, then the Dinkelbach pricing MILP.

    The master's supporting line is y = π − μ·c; the pricing finds the least ratio
    λ* = min (g + μ·c)/ℓ over patterns.  A pattern with λ* < π enters the master;
    λ* ≥ π proves that no pattern lies below the line.
    """

    mu: Fraction
    pi: Fraction
    trace: tuple[DinkelbachStep, ...]
    entering: tuple[int, int] | None  # (lx, ly) of the pattern added, None in the last round


@dataclass(frozen=True)
class Certificate:
    """How a MILP answer was obtained, and whether it is proven.

    ``status`` is ``optimal`` only if HiGHS proved every subproblem optimal, the exact
    recomputation from the integer solution agrees (F = 0 at the end of every Dinkelbach
    loop, budget respected) and, for the asymptotic problem, the dual bound π − μγ equals
    the primal value.  ``cross_check`` is the efficiency the independent exact method gives
    when asked for, ``None`` otherwise.  ``lower_bound`` is a proven lower bound on the
    efficiency (equal to it when optimal; on a time limit the best bound proven so far, or
    ``None``).
    """

    method: str
    status: Status
    rounds: tuple[PricingRound, ...]
    mip_gap: float
    nodes: int
    solves: int
    build_seconds: float
    solve_seconds: float
    message: str = ""
    cross_check: Fraction | None = None
    lower_bound: Fraction | None = None  # proven lower bound on the efficiency, if any

    @property
    def dinkelbach_trace(self) -> tuple[DinkelbachStep, ...]:
        """The trace of the last pricing round: the one that proves optimality."""
        return self.rounds[-1].trace if self.rounds else ()
