"""The engine's driver: replicas of log-linear learning under a placement on any graph,
each run in chunks, the result as a :class:`solvers.simulation.SimulationResult`.

Both doors call :func:`run_replicas`: ``simulate(n=...)`` with any ring policy (the ring as
a cycle graph) and ``simulate(graph=...)``.  A replica is one chain (``lanes`` = 1) or
``lanes`` ≤ 64 chains bit-packed (:mod:`.packed`) sharing a revision schedule; replica r
uses seed ``seed + r`` and replicas are independent.  With one lane each chunk runs the
per-step kernel (:mod:`.scalar`) when the mean flip probability at the chunk's start is at
least ``PER_STEP_RATE`` and the jump chain (:mod:`.jump`) otherwise; chunk boundaries depend
only on the state, so the same arguments give the same result.  A weighted graph runs the
weighted jump chain (:mod:`.weighted`); bit-packed lanes always run every revision.
A state-dependent policy (``Setup.placer``: DI, DU and random policies on a ring) runs the
jump chain, which re-places its adversaries after every flip (:mod:`.placed`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

import numpy as np

from ..errors import InvalidInput
from ..simulation import Clock, SimulationResult, trace_windows
from .packed import MAX_PACKED_DEGREE, pack, packed
from .rng import reject_below, seed_state
from .scalar import SMALL_DEGREE, per_step, per_step_small
from .jump import jump
from .placed import Placer, static_placer
from .tables import Tables, prob_tables
from .weighted import jump_weighted

if TYPE_CHECKING:
    from ..graph.read.graphs import Graph

__all__ = ["PER_STEP_RATE", "MAX_LANES", "Setup", "make_setup", "run_replicas"]

PER_STEP_RATE = 0.01
MAX_LANES = 64
_CHUNK_STEPS = 1 << 24
_CHUNK_FLIPS = 1 << 18
_PLACED_WORK = 1 << 24  # agents re-placed per chunk of a state-dependent policy


@dataclass(frozen=True)
class Setup:
    """What every replica shares.  States are uint8, 1 = x, agents in graph order; ``adv``
    is 0 (none), 1 (x-adversary) or 2 (y-adversary) per agent; ``target`` may be empty."""

    graph: Graph
    adv: np.ndarray
    p: int
    q: int
    beta: float
    target: np.ndarray
    occupancy: bool
    lanes: int
    tables: Tables | None  # None on a weighted graph
    placer: Placer | None = None  # a state-dependent policy; ``adv`` is then its start


def _counts(graph, states, target) -> np.ndarray:
    """[Σ r_e over x–x edges, over y–y edges, mismatches with the target], summed over lanes."""
    e, r = graph.edges, graph.edge_weights
    si, sj = states[:, e[:, 0]], states[:, e[:, 1]]
    mism = int(np.sum(states != target)) if target.size else 0
    return np.array([int((r * ((si == 1) & (sj == 1))).sum()), int((r * ((si == 0) & (sj == 0))).sum()), mism])


def _planes(states, target) -> np.ndarray:
    """Each lane's mismatch count with the target as bit planes (plane b, bit l)."""
    planes = np.zeros(64, np.uint64)
    if target.size:
        mism = np.sum(states != target, axis=1).astype(np.uint64)
        for b in range(64):
            planes[b] = pack(((mism >> np.uint64(b)) & np.uint64(1)).astype(np.uint8)[:, None])[0]
    return planes


class _Replica:
    """One replica's run: its state(s), counts and random streams, advanced in chunks."""

    def __init__(self, setup: Setup, states: np.ndarray, seed: int):
        g, self.setup, self.seed = setup.graph, setup, seed
        self.indptr, self.indices = g.csr
        self.counts = _counts(g, states, setup.target)
        self.sums, self.rng = np.zeros(2), seed_state(seed)
        self.flips, self.first_jump, self.done = 0, True, 0
        self.adv = setup.adv.copy()  # a state-dependent policy's current placement
        self.static = static_placer(g.n)
        self.occ = np.zeros(1 << g.n if setup.occupancy else 0)
        self.reject = reject_below(g.n)
        span = (setup.q + setup.p) * int(g.edge_weights.sum()) * setup.lanes
        self.chunk = max(1, min(_CHUNK_STEPS, (1 << 62) // max(span, 1)))  # integer sums cannot overflow
        if setup.lanes > 1:
            self.words, self.planes = pack(states), _planes(states, setup.target)
        else:
            self.state = states[0].copy()
            r = g.edge_weights
            self.kx = np.zeros(g.n, np.int64)
            np.add.at(self.kx, g.edges[:, 0], r * self.state[g.edges[:, 1]])
            np.add.at(self.kx, g.edges[:, 1], r * self.state[g.edges[:, 0]])

    def advance_to(self, end: int, clock: Clock) -> None:
        while self.done < end:
            if self.setup.placer is not None:
                k, done = self._jump(end - self.done)
            elif self.setup.lanes > 1:
                k, done = self._packed(end - self.done)
            elif self.setup.tables is None:
                k, done = self._weighted(end - self.done)
            elif self._rate() >= PER_STEP_RATE:
                k, done = self._per_step(end - self.done)
            else:
                k, done = self._jump(end - self.done)
            self.done += done
            self.flips += k
            clock.advance(done * self.setup.lanes)

    def _rate(self) -> float:
        t = self.setup.tables
        assert t is not None
        j = t.offset + 3 * self.kx + self.setup.adv
        return float(np.mean(np.where(self.state == 1, t.to_y[j], t.to_x[j])))

    def _per_step(self, remaining: int) -> tuple[int, int]:
        s, t = self.setup, self.setup.tables
        assert t is not None
        small = int(s.graph.degrees.max(initial=0)) <= SMALL_DEGREE and not s.occupancy
        kernel = per_step_small if small else per_step
        args = (self.state, self.kx, self.indptr, self.indices, s.adv, t.offset, t.thr, t.frac)
        return kernel(
            *args,
            min(remaining, self.chunk),
            _CHUNK_FLIPS,
            self.rng,
            self.counts,
            s.target,
            s.p,
            s.q,
            self.sums,
            self.occ,
            self.reject,
        )

    def _jump(self, remaining: int) -> tuple[int, int]:
        """The jump chain; a state-dependent policy re-places after each flip, which costs
        O(n) a flip, so its chunks hold fewer flips."""
        s, t = self.setup, self.setup.tables
        assert t is not None
        placer = s.placer or self.static
        max_flips = _CHUNK_FLIPS if s.placer is None else max(1, min(_CHUNK_FLIPS, _PLACED_WORK // self.state.size))
        args = (self.state, self.kx, self.indptr, self.indices, self.adv, t.offset, t.to_x, t.to_y)
        rest = (self.seed, self.first_jump, self.counts, s.target, s.p, s.q, self.sums, self.occ)
        out = jump(*args, remaining, max_flips, *rest, *placer.arrays)
        self.first_jump = False
        return out

    def _weighted(self, remaining: int) -> tuple[int, int]:
        s, g = self.setup, self.setup.graph
        out = jump_weighted(
            self.state,
            self.kx,
            g.weighted_degrees,
            self.indptr,
            self.indices,
            g.csr_weights,
            s.adv,
            s.p,
            s.q,
            g.weight_scale,
            s.beta,
            remaining,
            _CHUNK_FLIPS,
            self.seed,
            self.first_jump,
            self.counts,
            s.target,
            self.sums,
        )
        self.first_jump = False
        return out

    def _packed(self, remaining: int) -> tuple[int, int]:
        s, t = self.setup, self.setup.tables
        assert t is not None
        args = (self.words, self.indptr, self.indices, s.adv, t.offset, t.thr, t.frac, t.sure)
        return packed(
            *args,
            min(remaining, self.chunk),
            _CHUNK_FLIPS * s.lanes,
            self.rng,
            self.counts,
            self.planes,
            s.target,
            s.lanes,
            s.p,
            s.q,
            self.sums,
            self.occ,
            self.reject,
        )


def make_setup(
    graph, adv, p: int, q: int, beta: float, target: np.ndarray, occupancy: bool, lanes: int, placer=None
) -> Setup:
    """Check ``lanes`` against the graph and build the tables."""
    if isinstance(lanes, bool) or not isinstance(lanes, int) or not 1 <= lanes <= MAX_LANES:
        raise InvalidInput("lanes", f"must be an integer in [1, {MAX_LANES}], got {lanes!r}")
    if lanes > 1 and (graph.weighted or int(graph.degrees.max(initial=0)) > MAX_PACKED_DEGREE):
        raise InvalidInput("lanes", f"bit-packed lanes need an unweighted graph of degree ≤ {MAX_PACKED_DEGREE}")
    if occupancy and graph.weighted:
        raise InvalidInput("occupancy", "state occupancy is not recorded on weighted graphs")
    if placer is not None and (lanes > 1 or graph.weighted):
        raise InvalidInput("lanes", "a state-dependent policy runs one lane on an unweighted graph")
    tables = None if graph.weighted else prob_tables(graph.degrees, p, q, beta)
    return Setup(graph, adv, p, q, beta, target, occupancy, lanes, tables, placer)


def run_replicas(
    setup: Setup,
    steps: int,
    replicas: int,
    seed: int,
    initial: Callable[[np.random.Generator], np.ndarray],
    ends: list[int],
    clock: Clock,
    traced: bool,
) -> SimulationResult:
    """Replicas r = 0..replicas−1 from ``initial(default_rng(seed + r))`` ((lanes, n) uint8);
    the running Σ W_t/W_opt is read at each of ``ends`` for the trace.  A replica's mean is
    the mean over its lanes and steps; the standard error is over replicas."""
    g, lanes = setup.graph, setup.lanes
    full = (setup.q + setup.p) * int(g.edge_weights.sum()) * lanes
    means, hits, flips, running, occ = [], 0, 0, [], np.zeros(1 << g.n if setup.occupancy else 0)
    for r in range(replicas):
        run = _Replica(setup, initial(np.random.default_rng(seed + r)), seed + r)
        at_ends = []
        for end in ends:
            run.advance_to(end, clock)
            at_ends.append(float(run.sums[0]) / full)
        running.append(at_ends)
        means.append(float(run.sums[0]) / steps / full)
        hits, flips, occ = hits + int(run.sums[1]), flips + run.flips, occ + run.occ
    wall = max(time.perf_counter() - clock.start, 1e-9)
    stderr = float(np.std(means, ddof=1) / math.sqrt(replicas)) if replicas > 1 else None
    total = steps * replicas * lanes
    return SimulationResult(
        float(np.mean(means)),
        stderr,
        hits / total if setup.target.size else None,
        total / wall,
        flips / wall,
        tuple(means),
        flips,
        steps,
        replicas,
        setup.beta,
        seed,
        tuple(occ / occ.sum()) if setup.occupancy else None,
        trace_windows(ends, running, traced),
        lanes,
    )
