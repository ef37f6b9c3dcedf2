"""The exact worst case of the dynamic informed adversary on a small graph.

**Method.**  The static worst case (SI) is a DI policy, so its η bounds the answer; its
exact value comes first (:func:`solvers.graph.solve.solve_si`), then the frontier policy
built for the graph (:mod:`.constructed`), judged exactly, where it does better.  Then the
targets t of lower welfare than the better of the two are taken in increasing welfare.
A first scan (at most :data:`_SCAN_SHARE` of the time) tries each by quick tests and by
policies aimed at it (below) until one of those policies holds its target: the best policy
achieved.  Then for each target the scan left below it, in order, column-and-constraint
generation (:mod:`.rounds`) decides whether some policy makes t stochastically stable
(``strict``: the only stable state):

1. the master proposes a policy and a tree into t of cost C: one column per state's
   option (:mod:`.options`) for a quarter of the target's time, then the compact master
   (:mod:`.master`), both with the path cuts of :mod:`.paths` (a rival's tree rerooted
   from the master's own), the first also, after a few rounds, with all of them at once:
   the game of :mod:`.game` as rows over its options (:meth:`.options.OptionMaster.add_game`);
2. the policy's exact stochastic potentials (:mod:`solvers.resistance_trees`) either show
   t stable (uniquely) — then t is the answer, with the policy as its certificate — or
   name the classes whose potential is below C (``strict``: not above it), and a least
   tree into each (:mod:`.cuts`) enters the master as a cut that stands for every tree
   along a ranking of its states (:mod:`.master`), kept in a pool shared by the targets
   (:mod:`.pool`);
3. an infeasible master proves that no policy makes t stable.

In the scan a target is tried by three quick tests: :func:`.bounds.impossible` (its
class alone), :func:`.bounds.outpriced` (its least tree with every move attacked against a
rival's tree that no policy can raise past a ceiling) and :func:`.game.rerooted` (the path
cuts of every path out of t at once, as a game against every policy, with the free basins
of :mod:`.basins` that a tree into t must climb out of); a target they leave, by policies
aimed at it and judged exactly (:func:`.starts.aimed_policy`: the frontier policy and the
policies on its attacked least trees, their defenders learned from the rivals' trees,
:mod:`.tree_policy`).

The master searches deterministic policies only: randomizing never helps (the reduction
in :mod:`.levels`), so ``randomized`` changes what is claimed, not what is searched.

The first stable target is the worst case: every target of lower welfare was proven
impossible, and η of the returned policy, evaluated again from scratch
(:func:`.evaluate.evaluate_policy`), equals its welfare.  Without one the starting policy
stands.  A run stopped by its time limit returns the best policy found (by the scan, the
masters or the start) and the welfare of the first undecided target as a proven lower
bound.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ...errors import InvalidInput
from ..read.graphs import Graph
from .basins import Basins, free_basins
from .bounds import impossible, outpriced, rival_ceilings
from .evaluate import evaluate_policy, state_welfare
from .game import rerooted
from .levels import Levels, move_levels
from .master import Master
from .options import OptionMaster, option_count
from .paths import short_paths
from .policy import MAX_DI_AGENTS, DIPolicy, state_profile
from .pool import CutPool
from .rounds import run_master
from .starts import aimed_policy, frontier_start, static_start

__all__ = ["MAX_SEARCH_AGENTS", "DISearch", "di_search"]

MAX_SEARCH_AGENTS = 10
_OPTION_LIMIT = 200_000  # option columns; past it the compact master (:mod:`.master`) alone
_OPTION_SHARE = 1 / 4  # of a target's time left, for the option master
_LEARN_ROUNDS = 20  # rounds of learning the defenders of a target's tree policy (:mod:`.tree_policy`)
_SCAN_SHARE = 0.3  # of the time limit, for the first scan of the targets (:func:`di_search`)
_BASIN_SHARE = 0.6  # of the time limit, by when the free basins' floors (:mod:`.basins`) stop


@dataclass(frozen=True, eq=False)
class DISearch:
    """The DI worst case: η of ``policy`` at ``profile`` (exact), the proven lower bound,
    and how the search went."""

    efficiency: Fraction
    lower_bound: Fraction
    proven: bool
    profile: str
    policy: DIPolicy
    static: bool  # the static worst case was not beaten
    si_efficiency: Fraction
    si_proven: bool  # false: SI was not proven in time, si_efficiency is its placement's value
    targets_decided: int
    cut_rounds: int
    seconds: float


def _ruled_out(
    levels: Levels, t: int, budget: int, strict: bool, ceilings: np.ndarray | None, basins: Basins | None
) -> bool:
    """The quick tests of the module docstring, cheapest first; the ceilings' test and the
    game only where ``ceilings`` are given and the game's options number at most
    :data:`_OPTION_LIMIT`."""
    if impossible(levels, t, budget, strict):
        return True
    if ceilings is None:
        return False
    if outpriced(levels, t, ceilings, strict):
        return True
    return option_count(levels, t, budget) <= _OPTION_LIMIT and rerooted(levels, t, budget, strict, basins)


def _masters(levels: Levels, t: int, budget: int, threshold: int, basins: Basins | None):
    """The masters tried for target t, each with the share of the time left it may use:
    one column per state's option (:mod:`.options`, while they number at most
    :data:`_OPTION_LIMIT`) for a quarter of it, then the compact one (:mod:`.master`) — the
    first proves most targets faster, the second finds some policies the first does not
    (bench/RESULTS.md, tenth session); both with the path cuts of one and two moves out
    of t (:mod:`.paths`), the first with the game's rows too after
    :data:`_GAME_ROUNDS` rounds, its walker stopping in the free ``basins``."""
    if option_count(levels, t, budget) <= _OPTION_LIMIT:
        yield OptionMaster(levels, t, budget, threshold, None if basins is None else basins.bonus(t)), _OPTION_SHARE
    yield Master(levels, t, budget, threshold), 1.0


def _decide(
    levels: Levels, t: int, budget: int, strict: bool, deadline: float, pool: CutPool, basins: Basins | None = None
):
    """(policy making t stable, rounds) / (None, rounds) when none does / (False, rounds) on
    time, from the masters of :func:`_masters` in turn."""
    rounds = 0
    for master, share in _masters(levels, t, budget, 1 if strict else 0, basins):
        left = deadline - time.perf_counter()
        master.add_paths(short_paths(t, levels.zero.shape[1]))
        found, r = run_master(master, levels, t, budget, strict, time.perf_counter() + share * left, pool)
        rounds += r
        if found is not False or time.perf_counter() > deadline:
            return found, rounds
    return False, rounds


def di_search(graph: Graph, alpha: Fraction, budget: int, *, ties: str, time_limit: float) -> DISearch:
    """The module docstring's search (arguments checked by the caller).  Past
    :data:`MAX_SEARCH_AGENTS` (up to :data:`~.policy.MAX_DI_AGENTS`) only the quick test
    decides targets: the answer is the better starting policy, proven when no target below
    it survives the test, else an interval whose lower end is the first target it leaves."""
    if graph.n > MAX_DI_AGENTS:
        raise InvalidInput("graph", f"DI policies are evaluated on graphs of at most {MAX_DI_AGENTS} agents")
    exact = graph.n <= MAX_SEARCH_AGENTS
    start = time.perf_counter()
    deadline = start + time_limit
    total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
    si_eta, si_profile, si_policy, si_proven = static_start(graph, alpha, budget, ties, 0.5 * time_limit)
    levels = move_levels(graph, alpha)
    best_eta, best_profile, best_policy = frontier_start(graph, alpha, levels, budget, ties, si_eta) or (
        si_eta,
        si_profile,
        si_policy,
    )
    welfare = state_welfare(graph, alpha, np.arange(1 << graph.n))
    order = [
        int(s) for s in np.lexsort((np.arange(welfare.size), welfare)) if Fraction(int(welfare[s]), total) < best_eta
    ]
    rounds = decided = 0

    def result(eta: Fraction, bound: Fraction, profile: str, policy: DIPolicy) -> DISearch:
        seconds = time.perf_counter() - start
        static = policy is si_policy
        return DISearch(eta, bound, eta == bound, profile, policy, static, si_eta, si_proven, decided, rounds, seconds)

    pool = CutPool(graph) if exact else None
    ceilings = rival_ceilings(levels, budget) if exact else None
    basins: Basins | None = None  # found at the first target the game and the option master take
    done: set[int] = set()
    seen = 0  # targets the scan has passed, in order

    def eta_of(t: int) -> Fraction:
        return Fraction(int(welfare[t]), total)

    def scan(until: float) -> tuple[list[int], tuple[int, DIPolicy] | None]:
        """On from the scan's place: the quick tests, then the aimed policies, until one
        holds its target (returned with it), every target is seen, or ``until``; and the
        targets left between."""
        nonlocal basins, decided, seen
        left: list[int] = []
        while seen < len(order):
            t = order[seen]
            seen += 1
            if t in done:
                continue
            if basins is None and exact and option_count(levels, t, budget) <= _OPTION_LIMIT:
                basins = free_basins(levels, start + _BASIN_SHARE * time_limit)
            if _ruled_out(levels, t, budget, ties == "strict", ceilings, basins):
                decided += 1
                if pool is not None:
                    done.update(int(m[t]) for m in pool.maps)
            else:
                aimed = aimed_policy(graph, alpha, levels, budget, t, eta_of(t), ties, _LEARN_ROUNDS if exact else 0)
                if aimed is not None:
                    return left, (t, aimed)
                left.append(t)
            if time.perf_counter() > until:
                break
        return left, None

    left, hit = scan(start + _SCAN_SHARE * time_limit if exact else deadline)
    while True:
        if hit is not None:  # an achieved policy: the answer, or the interval's upper end
            best_eta, best_profile, best_policy = eta_of(hit[0]), state_profile(hit[0], graph.n), hit[1]
        for t in left:
            if t in done:
                continue
            if pool is None:  # beyond the exact search a target left is not decided
                return result(best_eta, eta_of(t), best_profile, best_policy)
            found, r = _decide(levels, t, budget, ties == "strict", deadline, pool, basins)
            rounds += r
            if found is False:
                return result(best_eta, eta_of(t), best_profile, best_policy)
            decided += 1
            done.update(int(m[t]) for m in pool.maps)  # a target's images under automorphisms share its verdict
            if found is not None:  # every target below t is ruled out
                v = evaluate_policy(graph, alpha, found, state_profile(t, graph.n))
                assert v.target_stable and v.efficiency == eta_of(t) and (ties != "strict" or v.target_unique)
                return result(eta_of(t), eta_of(t), state_profile(t, graph.n), found)
        if hit is not None or seen == len(order):  # every target below ruled out
            return result(best_eta, best_eta, best_profile, best_policy)
        if time.perf_counter() > deadline:  # every target before the scan's place is ruled out
            return result(best_eta, eta_of(order[seen]), best_profile, best_policy)
        left, hit = scan(deadline)
