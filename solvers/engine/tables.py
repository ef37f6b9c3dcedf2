"""Switching probabilities of log-linear learning on an unweighted graph, per class.

An agent i with d neighbours, k of them at x, and adversary t (0 none, 1 x, 2 y) revises to
x with probability P = 1/(1 + e^z), z = β(U_y − U_x), U_x = (1+α)(k + [t=1]),
U_y = (d − k) + [t=2].  With α = p/q, z = β·[q(d − k + [t=2]) − (q+p)(k + [t=1])]/q: the
bracket is an exact integer, so the only roundings are those of double precision.  P and
1 − P are each computed as e^{−|z|}/(1 + e^{−|z|}) or 1/(1 + e^{|z|}), so that a switching
probability of 1e-22 is not lost to 1 − P rounding to 0.

Entry ``offset[i] + 3k + t``:
- ``to_x`` = P and ``to_y`` = 1 − P (the jump chain's flip rates from y and from x);
- ``thr`` = ⌊P·2⁶⁴⌋ (uint64) and ``frac`` = P·2⁶⁴ − thr, exact: a 64-bit uniform u gives x
  when u < thr, and when u = thr with probability ``frac`` (:func:`.rng.bernoulli_tail`),
  so a step's law is Bernoulli(P) exactly (P the double);
- ``sure`` = 1 where P = 1, 2 where P = 0 (the packed kernel decides those lanes at once).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import NamedTuple

import numpy as np

__all__ = ["Tables", "prob_tables", "logistic"]

_TWO64 = 1 << 64


class Tables(NamedTuple):
    offset: np.ndarray
    to_x: np.ndarray
    to_y: np.ndarray
    thr: np.ndarray
    frac: np.ndarray
    sure: np.ndarray


def logistic(z: float) -> float:
    """1/(1 + e^z), accurate in relative terms at both ends."""
    if z > 0:
        e = math.exp(-z)
        return e / (1.0 + e)
    return 1.0 / (1.0 + math.exp(z))


def prob_tables(degrees: np.ndarray, p: int, q: int, beta: float) -> Tables:
    """The tables of the module docstring for the degree classes of ``degrees``."""
    classes = np.unique(degrees).tolist()
    start, size = {}, 0
    for d in classes:
        start[d] = size
        size += 3 * (d + 1)
    to_x, to_y = np.zeros(size), np.zeros(size)
    thr, frac, sure = np.zeros(size, np.uint64), np.zeros(size), np.zeros(size, np.uint8)
    for d in classes:
        for k in range(d + 1):
            for t in range(3):
                j = start[d] + 3 * k + t
                z = beta * (q * (d - k + (t == 2)) - (q + p) * (k + (t == 1))) / q
                to_x[j], to_y[j] = logistic(z), logistic(-z)
                v = Fraction(to_x[j]) * _TWO64
                whole = min(math.floor(v), _TWO64 - 1)
                thr[j], frac[j] = whole, float(v - whole)  # v − whole: the low bits of a double, exact
                sure[j] = 1 if to_x[j] == 1.0 else 2 if to_x[j] == 0.0 else 0
    return Tables(np.array([start[d] for d in degrees.tolist()], dtype=np.int64), to_x, to_y, thr, frac, sure)
