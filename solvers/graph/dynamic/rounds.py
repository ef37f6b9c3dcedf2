"""One DI master's rounds for a target: column-and-constraint generation (:mod:`.search`).

A round solves the master (:mod:`.options` or :mod:`.master`) for a candidate policy and
tree into t of cost C.  The path cuts it breaks (:mod:`.paths`) enter at once; a
candidate whose moves are no tree into t gets the sets that must be left
(:func:`stray_sets`, and after a few such rounds the flow rows); the pool's cuts it
violates enter next (:mod:`.pool`); a candidate that violates none is checked exactly
(:mod:`solvers.resistance_trees`): t stable (``strict``: uniquely) ends the rounds with
the policy, else a least tree into every class whose potential is below C (``strict``: not
above it) enters the pool and the master (:mod:`.cuts`).  An infeasible master proves
that no policy makes t stable.
"""

from __future__ import annotations

import time

import numpy as np

from ...resistance_trees import potentials
from .cuts import least_tree
from .evaluate import MAX_CLASSES
from .levels import Levels, policy_from_levels
from .options import OptionMaster
from .paths import violated_paths
from .pool import CutPool

__all__ = ["run_master", "stray_sets"]

_POOL_BATCH = 8
_PATH_BATCH = 20  # path cuts added per candidate (:mod:`.paths`)
_SUBTOUR_ROUNDS = 8  # then the master gets the flow rows (Master.add_flow)
# Then the option master gets the game's rows (OptionMaster.add_game): from the start they
# slowed the masters that decide in a few rounds (bench/RESULTS.md, fifteenth session).
_GAME_ROUNDS = 8


def stray_sets(succ: np.ndarray, t: int) -> list[np.ndarray]:
    """The states whose successors never reach t, each cycle among them and (with more than
    one) the states each cycle drains: every such set needs a move out of it."""
    reach = np.zeros(succ.size, bool)
    reach[t] = True
    for _ in range(succ.size):
        step = ~reach & (succ >= 0)
        grown = step & reach[np.where(succ >= 0, succ, t)]
        if not grown.any():
            break
        reach |= grown
    stray = np.flatnonzero(~reach)
    if not stray.size:
        return []
    groups, seen = [stray], np.zeros(succ.size, bool)
    label = np.full(succ.size, -1, np.int64)
    for s0 in stray:
        path, s = [], int(s0)
        while not seen[s]:
            seen[s] = True
            path.append(s)
            s = int(succ[s])
        if s in path:
            label[path[path.index(s) :]] = len(groups) - 1
            groups.append(np.array(path[path.index(s) :], np.int64))
    cycles = len(groups) - 1
    while (label[stray] < 0).any():
        todo = stray[label[stray] < 0]
        label[todo] = label[succ[todo]]
    if cycles > 1:  # each cycle's basin: the states it drains
        groups += [stray[label[stray] == c] for c in range(cycles)]
    return groups


def run_master(master, levels: Levels, t: int, budget: int, strict: bool, deadline: float, pool: CutPool):
    """(a policy making t stable / None: no policy does / False: not decided by
    ``deadline``, the rounds it took) from one master's rounds.

    The pool's cuts enter the master when a candidate violates them (at most
    :data:`_POOL_BATCH` a round); the exact check runs on a candidate that violates none."""
    thr = 1 if strict else 0
    rounds, subtours, used = 0, 0, set[int]()
    while True:
        if rounds == _GAME_ROUNDS and isinstance(master, OptionMaster):
            master.add_game()
        status, defend, attack, succ, cost = master.solve(deadline - time.perf_counter())
        rounds += 1
        if status == "kInfeasible":
            return None, rounds
        if status != "kOptimal":
            return False, rounds
        res = np.where(defend, levels.plus, np.where(attack, levels.minus, levels.zero))
        paths = violated_paths(res, succ, t, thr, _PATH_BATCH)
        if paths:
            master.add_paths(paths)
        stray = [master.add_subtour(group) for group in stray_sets(succ, t)]
        if any(stray):  # the x were no tree into t: C undercounted it
            subtours += 1
            if subtours > _SUBTOUR_ROUNDS:
                master.add_flow()
            continue
        known = pool.violated(t, res, cost + thr - 0.5, used)[:_POOL_BATCH]
        if not known:
            sp = potentials(res, MAX_CLASSES)
            where = [k for k, c in enumerate(sp.classes) if t in c]
            unique = len(sp.stable) == 1 and bool(where) and sp.classes[where[0]].size == 1
            if where and where[0] in sp.stable and (not strict or unique):
                return policy_from_levels(levels, defend, attack, budget), rounds
            for k, cls in enumerate(sp.classes):
                roots = [int(cls[0])] if t not in cls else ([int(s) for s in cls if s != t][:1] if strict else [])
                for r in roots:
                    if sp.potential[k] < cost + thr - 0.5:
                        known += [
                            j for j in pool.add(least_tree(res, k, list(sp.classes), root=r)[1]) if pool.roots[j] != t
                        ]
        if not known and not paths:
            raise RuntimeError("DI search: a candidate failed its exact check but gave no new cut")
        master.add_cuts([pool.allowed[j] for j in known])
        used.update(known)
        if time.perf_counter() > deadline:
            return False, rounds
