"""What the ring and graph simulations share: their limits, results and traces, argument
checks, and the clock that stops a run projected past its time limit."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from .errors import InvalidInput
from .model import to_rational

__all__ = [
    "MAX_STEPS",
    "MAX_REPLICAS",
    "MAX_TOTAL_STEPS",
    "MAX_BETA",
    "MAX_TRACE",
    "TraceWindow",
    "SimulationResult",
    "SimulationTooLong",
    "Clock",
    "trace_ends",
    "trace_windows",
    "check_int",
    "check_beta",
]

MAX_STEPS = 10**18  # skipped steps cost nothing; the work grows with the number of flips
MAX_REPLICAS = 1000
MAX_TOTAL_STEPS = 10**19  # steps × replicas
MAX_BETA = 10**6
MAX_TRACE = 1000


@dataclass(frozen=True)
class TraceWindow:
    """Steps ``start`` < t ≤ ``end`` of every replica: their mean W_t/W_opt, averaged over replicas."""

    start: int
    end: int
    efficiency: float


@dataclass(frozen=True)
class SimulationResult:
    mean_efficiency: float  # over time and replicas
    stderr: float | None  # standard error over replicas (None for one replica)
    time_at_target: float | None  # fraction of steps in the target profile
    steps_per_second: float  # revision steps (all lanes) per wall-clock second, skipped ones included
    flips_per_second: float  # action changes (the kernel's real work) per wall-clock second
    replica_means: tuple[float, ...]
    flips: int  # action changes, all replicas
    steps: int
    replicas: int
    beta: float
    seed: int
    occupancy: tuple[float, ...] | None = None  # time share of every state (n ≤ 16, on request)
    trace: tuple[TraceWindow, ...] | None = None  # efficiency over time (on request)
    lanes: int = 1  # chains per replica (bit-packed, sharing a revision schedule; steps_per_second counts them all)


def trace_ends(trace, steps: int) -> list[int]:
    """The last step of each of ``min(trace, steps)`` equal windows (``[steps]`` for no trace)."""
    trace = check_int(trace, "trace", 0, MAX_TRACE)
    windows = min(trace, steps) or 1
    return [steps * (w + 1) // windows for w in range(windows)]


def trace_windows(ends: list[int], sums: list[list[float]], traced: bool) -> tuple[TraceWindow, ...] | None:
    """Windows from each replica's running sums of W_t/W_opt at ``ends``."""
    if not traced:
        return None
    starts = [0] + ends[:-1]
    per_replica = [[(b - a) / (e - s) for a, b, s, e in zip([0.0] + r[:-1], r, starts, ends)] for r in sums]
    return tuple(TraceWindow(s, e, float(np.mean(col))) for s, e, col in zip(starts, ends, zip(*per_replica)))


def check_int(value, field, low, high):
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InvalidInput(field, f"must be an integer in [{low}, {high}], got {value!r}")
    return value


def check_beta(beta) -> float:
    if isinstance(beta, bool) or not isinstance(beta, (int, float, str, Fraction)):
        raise InvalidInput("beta", f"expected a positive number, got {beta!r}")
    b = float(to_rational(beta, field="beta"))
    if not 0 < b <= MAX_BETA or math.isnan(b):
        raise InvalidInput("beta", f"must satisfy 0 < beta <= {MAX_BETA}, got {beta!r}")
    return b


class SimulationTooLong(InvalidInput):
    """The projected run time exceeds ``time_limit`` (raised early, naming ``steps``)."""


class Clock:
    """Progress and the projected time of a run, checked between kernel chunks."""

    def __init__(self, total_steps: int, time_limit: float | None, progress):
        self.total, self.limit, self.progress = total_steps, time_limit, progress
        self.start = time.perf_counter()
        self.done = 0

    def advance(self, steps: int) -> None:
        self.done += steps
        elapsed = time.perf_counter() - self.start
        if self.progress is not None:
            self.progress(self.done, self.total)
        if self.limit is None or self.done >= self.total or elapsed < 0.05 * self.limit:
            return
        projected = elapsed * self.total / max(self.done, 1)
        if projected > self.limit:
            raise SimulationTooLong(
                "steps",
                f"estimated {projected:.3g} s for {self.total} steps × replicas "
                f"(measured {self.done / elapsed:.3g} steps/s), over the {self.limit:g} s "
                "limit; lower steps or replicas, or submit it as a long job",
            )
