"""This machine's speed on the forest DP, measured once per process.

The forest DP's time is budgeted before it runs (:func:`solvers.graph.structure.forest_seconds`)
from rates fitted on one machine; another machine runs the same DP faster or slower (the
project's two development VMs differ by 2.7× on the same trees: one has the vector minimum
of int64 and masked stores, the other not).  :func:`speed_factor` times a fixed DP here, a
random tree of ``CALIBRATION_AGENTS`` agents at α = 3/10 and γ = 3/5 (the least of
``CALIBRATION_RUNS`` runs, after one that loads the compiled kernels), and divides by its time
on the machine the rates were fitted on (``REFERENCE_SECONDS``); the budget is multiplied by
it, clamped to [``MIN_FACTOR``, ``MAX_FACTOR``].  A busy machine measures slower and budgets
more, which is what a time limit needs.

A shared VM is noisy at the scale of a process: on the AMD VM five processes in a row read
0.97–2.06 while the same 10⁴-agent DP took 10.6–14.0 s in them, uncorrelated (its readings
are consistent within a process).  So a reading inside ``DEAD_BAND`` counts as 1, and one
outside it only by how far it lies beyond the band's edge: the factor follows machines
that differ (2.7× between the two VMs), not the noise.  An underestimate costs no time
limit (the DP stops at its deadline and the search takes the rest), only the share of the
limit it used.

``ADVCOORD_FOREST_SPEED`` (a positive number) fixes the factor instead of measuring it: the
test suite sets it to 1 so that which method answers does not depend on the machine.
"""

from __future__ import annotations

import os
import time
from fractions import Fraction

import networkx as nx

from ..read.graphs import graph_from_networkx
from .forest import solve_forest_dp

__all__ = [
    "CALIBRATION_AGENTS",
    "CALIBRATION_RUNS",
    "DEAD_BAND",
    "MAX_FACTOR",
    "MIN_FACTOR",
    "REFERENCE_SECONDS",
    "SPEED_ENV",
    "speed_factor",
]

CALIBRATION_AGENTS = 400
CALIBRATION_RUNS = 3
REFERENCE_SECONDS = 0.055
MIN_FACTOR, MAX_FACTOR = 0.25, 4.0
DEAD_BAND = (2 / 3, 2.0)
SPEED_ENV = "ADVCOORD_FOREST_SPEED"

_measured: float | None = None


def speed_factor() -> float:
    """How much slower than the reference machine this one runs the forest DP (< 1: faster);
    measured on the first call (about 0.3 s), or ``ADVCOORD_FOREST_SPEED``."""
    global _measured
    fixed = os.environ.get(SPEED_ENV)
    if fixed:
        return _fixed_factor(fixed)
    if _measured is None:
        _measured = min(max(_beyond_band(calibration_seconds() / REFERENCE_SECONDS), MIN_FACTOR), MAX_FACTOR)
    return _measured


def _beyond_band(ratio: float) -> float:
    """1 inside ``DEAD_BAND``; outside, the ratio over the band's nearer edge."""
    low, high = DEAD_BAND
    return ratio / high if ratio > high else ratio / low if ratio < low else 1.0


def _fixed_factor(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = 0.0
    if not value > 0:
        raise ValueError(f"{SPEED_ENV} must be a positive number, not {text!r}")
    return value


def calibration_seconds() -> float:
    """The least time of the calibration DP over ``CALIBRATION_RUNS`` runs (after a first)."""
    tree = graph_from_networkx(nx.random_labeled_tree(CALIBRATION_AGENTS, seed=1))
    alpha, budget = Fraction(3, 10), 3 * CALIBRATION_AGENTS // 5
    solve_forest_dp(tree, alpha, budget, "adversary")
    best = float("inf")
    for _ in range(CALIBRATION_RUNS):
        start = time.perf_counter()
        solve_forest_dp(tree, alpha, budget, "adversary")
        best = min(best, time.perf_counter() - start)
    return best
