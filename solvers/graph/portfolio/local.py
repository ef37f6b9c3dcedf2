"""Local search on the portfolio's best attack, every move judged by a minimum cut.

- **shrink**: drop an adversary whenever the efficiency does not rise without it (frees
  budget);
- **grow**: spend what is left on y-adversaries at x-agents next to the y-region of the
  least-welfare stable state (most y-neighbours first), kept when the efficiency falls;
- **move**: shift a y-adversary from inside the y-region to such a frontier agent, kept
  when the efficiency falls.
Rounds repeat while a round improves, until the judge's time or evaluations run out.
"""

from __future__ import annotations

import numpy as np

from .judge import Judge

__all__ = ["improve"]


def _frontier(judge: Judge, profile: np.ndarray, sy: np.ndarray) -> np.ndarray:
    """x-agents with a y-neighbour, most y-neighbours first."""
    indptr, nbrs = judge.graph.csr
    owner = np.repeat(np.arange(judge.graph.n), np.diff(indptr))
    y_nbrs = np.bincount(owner, weights=(profile[nbrs] == 0), minlength=judge.graph.n)
    cand = np.flatnonzero((profile == 1) & (y_nbrs > 0) & (sy == 0) & judge.free)
    return cand[np.lexsort((cand, -y_nbrs[cand]))]


def _shrink(judge: Judge, sx, sy, eta, st):
    """Drop adversaries that do not help; (η, stability) of the result, st None when out of time."""
    for arr in (sx, sy):
        for i in np.flatnonzero(arr):
            arr[i] = 0
            got = judge.judge(sx, sy)
            if got is None:
                arr[i] = 1
                return eta, None
            if got[0] <= eta:
                eta, st = got
            else:
                arr[i] = 1
    return eta, st


def _grow(judge: Judge, sx, sy, eta, st, tries: int):
    improved = False
    for i in _frontier(judge, st.worst_profile, sy)[:tries]:
        if int(sx.sum() + sy.sum()) >= judge.budget:
            break
        sy[i] = 1
        got = judge.judge(sx, sy)
        if got is None:
            sy[i] = 0
            break
        if got[0] < eta:
            (eta, st), improved = got, True
        else:
            sy[i] = 0
    return eta, st, improved


def _move(judge: Judge, sx, sy, eta, st, tries: int):
    improved = False
    frontier = _frontier(judge, st.worst_profile, sy)[:tries]
    for i in np.flatnonzero(sy)[:tries]:
        for j in frontier[:4]:
            if sy[j]:
                continue
            sy[i], sy[j] = 0, 1
            got = judge.judge(sx, sy)
            if got is None:
                sy[i], sy[j] = 1, 0
                return eta, st, improved
            if got[0] < eta:
                (eta, st), improved = got, True
                break
            sy[i], sy[j] = 1, 0
    return eta, st, improved


def improve(judge: Judge, sx: np.ndarray, sy: np.ndarray, *, tries: int = 24, rounds: int = 4) -> None:
    """Local search from the placement (sx, sy); the judge keeps the best seen."""
    sx, sy = sx.copy(), sy.copy()
    got = judge.judge(sx, sy)
    if got is None:
        return
    eta, st = got
    for _ in range(rounds):
        eta, st = _shrink(judge, sx, sy, eta, st)
        if st is None:
            return
        eta, st, grown = _grow(judge, sx, sy, eta, st, tries)
        eta, st, moved = _move(judge, sx, sy, eta, st, tries)
        if not (grown or moved) or judge.done():
            return
