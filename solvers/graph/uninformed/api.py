"""``uninformed(model, graph=...)``: the law of η for SU and DU on a graph, input checked."""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

from ...errors import InvalidInput
from ...simulation import check_int
from ...model import parse_alpha
from ...ring.segments import parse_model, parse_ties
from ..api import GraphInfo, graph_budget, with_weight_note
from ..dynamic.policy import MAX_DI_AGENTS
from ..read.graphs import parse_graph
from .dynamic import du_draws, du_label
from .law import EtaLaw
from .static import su_draws, su_label

__all__ = ["MAX_SAMPLES", "MAX_UNINFORMED_SECONDS", "Uninformed", "check_time_limit", "uninformed"]

MAX_SAMPLES = 100_000
MAX_UNINFORMED_SECONDS = 3600.0


@dataclass(frozen=True)
class Uninformed:
    """The law of η over an uninformed adversary's draws on a graph.

    SU: each draw is a static placement of B y-adversaries on uniform agents (``draw.y_adversaries``),
    evaluated by a minimum cut.  DU: each draw is the B − 1 static agents T of the policy that also
    attaches one y-adversary to a random agent at every step, evaluated by resistance trees.
    ``complete`` is False when the time limit stopped the draws early (``law.draws`` were made).
    """

    model: str
    alpha: Fraction
    gamma: Fraction
    budget: int
    ties: str
    method: str  # "min-cut" (SU) or "resistance-trees" (DU)
    samples: int
    seed: int
    complete: bool
    law: EtaLaw
    graph: GraphInfo
    note: str


def _check_confidence(value) -> Fraction:
    try:
        c = Fraction(str(value)) if not isinstance(value, Fraction) else value
    except (ValueError, ZeroDivisionError):
        raise InvalidInput("confidence", f"expected a number in (0, 1), got {value!r}") from None
    if not 0 < c < 1:
        raise InvalidInput("confidence", f"must lie strictly between 0 and 1, got {value!r}")
    return c


def check_time_limit(value) -> float:
    """``time_limit`` in (0, MAX_UNINFORMED_SECONDS] seconds, named when it is not."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value <= MAX_UNINFORMED_SECONDS:
        raise InvalidInput(
            "time_limit", f"must be a number of seconds in (0, {MAX_UNINFORMED_SECONDS:g}], got {value!r}"
        )
    return float(value)


def uninformed(
    model: str,
    *,
    alpha: object,
    graph,
    gamma: object = None,
    budget: int | None = None,
    ties: str = "adversary",
    samples: int = 1000,
    seed: int = 0,
    confidence: object = Fraction(19, 20),
    time_limit: float = 60.0,
    weight: str | None = None,
) -> Uninformed:
    """The law of η when an uninformed adversary (``model`` SU or DU) attacks ``graph`` with
    ``budget`` adversaries (or ``gamma``·|N|): ``samples`` seeded draws, or every placement
    once when there are no more.  DU is evaluated on graphs of up to 16 agents."""
    model = parse_model(model)
    if model not in ("SU", "DU"):
        raise InvalidInput("model", f"the uninformed adversaries are SU and DU; {model} is informed (use worst_case)")
    a, ties = parse_alpha(alpha), parse_ties(ties)
    g = parse_graph(graph, weight=weight)
    gam, b = graph_budget(gamma, budget, g)
    samples = check_int(samples, "samples", 1, MAX_SAMPLES)
    seed = check_int(seed, "seed", 0, 2**32 - 1)
    conf, limit = _check_confidence(confidence), check_time_limit(time_limit)
    if model == "DU" and g.n > MAX_DI_AGENTS:
        raise InvalidInput(
            "graph",
            f"DU is evaluated exactly on graphs of at most {MAX_DI_AGENTS} agents, got {g.n}; on a larger graph run "
            "its policy by simulation: simulate(graph=..., "
            "policy={'y_adversaries': <B − 1 agents>, 'random_adversaries': 1}), which measures learning at its β, "
            "not DU's η (β → ∞): docs/uninformed.md shows the two apart even on the 8-ring",
        )
    deadline = time.perf_counter() + limit
    run, label = (su_draws, su_label) if model == "SU" else (du_draws, du_label)
    tally, exhaustive = run(g, a, b, ties, samples, seed, deadline)
    made = len(tally.values)
    complete = exhaustive or made == samples
    note = "" if complete else f"the time limit stopped the draws after {made} of {samples}"
    return Uninformed(
        model,
        a,
        gam,
        b,
        ties,
        "min-cut" if model == "SU" else "resistance-trees",
        samples,
        seed,
        complete,
        tally.law(label(g), conf, exhaustive),
        GraphInfo(g.name, g.n, g.m, g.labels, g.weighted),
        with_weight_note(note, g),
    )
