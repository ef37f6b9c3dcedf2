"""The law of η over an uninformed adversary's draws, as the answer reports it.

An uninformed adversary (SU, DU) does not know the graph, so where its adversaries land is
random; each draw's η is exact (a minimum cut, or resistance trees), and the answer is the
empirical law of those exact values: the mean with a confidence interval, quantiles and the
extreme draws.  When every placement is enumerated once (``exhaustive``) the law is exact:
the mean is the expectation over uniform placements and the interval is that point.

The interval is the normal one, mean ± z·s/√N (s the sample standard deviation, z the
two-sided normal quantile of ``confidence``): the draws are independent and η ∈ [0, 1], so
the central limit theorem applies; it is an estimate with that coverage, not a proof.
Quantile u is the inverse empirical distribution, the ⌈u·N⌉-th smallest draw.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from statistics import NormalDist

__all__ = ["QUANTILES", "Draw", "EtaLaw", "Tally", "eta_law"]

QUANTILES = (
    Fraction(0),
    Fraction(1, 20),
    Fraction(1, 4),
    Fraction(1, 2),
    Fraction(3, 4),
    Fraction(19, 20),
    Fraction(1),
)


@dataclass(frozen=True)
class Draw:
    """One draw: where the adversaries landed (labels), its η and stable state(s)."""

    y_adversaries: tuple
    efficiency: Fraction
    profile: str  # the stable state η was read from (x/y per agent, in agent order)
    unique: bool  # that state is the only stochastically stable one


@dataclass(frozen=True)
class EtaLaw:
    """The law of η over ``draws`` draws (module docstring)."""

    draws: int
    exhaustive: bool
    mean: Fraction  # the draws' mean, exact
    stderr: float  # s/√N (0 when exhaustive)
    confidence: Fraction
    interval: tuple[float, float]  # the mean's confidence interval (the mean itself when exhaustive)
    quantiles: tuple[tuple[Fraction, Fraction], ...]  # (u, quantile u of η)
    unique_share: Fraction  # the share of draws whose stable state is unique
    worst: Draw  # a draw of least η
    best: Draw  # a draw of greatest η


def eta_law(
    values: list[Fraction], uniques: list[bool], worst: Draw, best: Draw, confidence: Fraction, exhaustive: bool
) -> EtaLaw:
    """The :class:`EtaLaw` of the draws' η ``values`` (at least one) and whether each
    draw's stable state is unique; ``worst`` and ``best`` are draws of least and greatest η."""
    n = len(values)
    values = sorted(values)
    mean = sum(values, Fraction(0)) / n
    if exhaustive or n == 1:
        stderr, interval = 0.0, (float(mean), float(mean))
    else:
        var = float(sum((v - mean) ** 2 for v in values) / (n - 1))
        stderr = math.sqrt(var / n)
        z = NormalDist().inv_cdf((1 + float(confidence)) / 2)
        interval = (max(0.0, float(mean) - z * stderr), min(1.0, float(mean) + z * stderr))
    quantiles = tuple((u, values[max(0, math.ceil(u * n) - 1)]) for u in QUANTILES)
    return EtaLaw(n, exhaustive, mean, stderr, confidence, interval, quantiles, Fraction(sum(uniques), n), worst, best)


class Tally:
    """The draws as they come: every η and uniqueness, and the extreme draws' raw data
    (labelled only at the end: building a label tuple and a profile per draw costs more
    than some draws)."""

    def __init__(self) -> None:
        self.values: list[Fraction] = []
        self.uniques: list[bool] = []
        self.low: tuple | None = None
        self.high: tuple | None = None

    def add(self, efficiency: Fraction, unique: bool, raw) -> None:
        self.values.append(efficiency)
        self.uniques.append(unique)
        if self.low is None or efficiency < self.low[0]:
            self.low = (efficiency, unique, raw)
        if self.high is None or efficiency > self.high[0]:
            self.high = (efficiency, unique, raw)

    def law(self, label, confidence: Fraction, exhaustive: bool) -> EtaLaw:
        """The law, ``label(efficiency, unique, raw)`` making the extreme draws' :class:`Draw`."""
        assert self.low is not None and self.high is not None
        return eta_law(self.values, self.uniques, label(*self.low), label(*self.high), confidence, exhaustive)
