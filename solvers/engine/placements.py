"""State-dependent adversary placements, compiled: what the stability checks, the realizer
and the simulation engine run, so that what is proven is what is simulated.

A state is a uint8 array in the ring's convention (0 = x, 1 = y).
``place(state, code, sx, sy, seg_start, seg_len, seg_type, seg_defend, nseg, out_x, out_y)``
writes S_x(a), S_y(a) (0/1 per agent) of the policy ``code`` in state a (the codes are the
indices of :data:`solvers.ring.policies.KINDS`; the policies are defined there).  Every
placement it writes is disjoint (S_x ∩ S_y = ∅): each target segment writes adversaries of
its own type inside itself only, and static placements are checked disjoint.
"""

from __future__ import annotations

import numba as nb

__all__ = ["place"]


@nb.njit(cache=True)
def _longest_run(state, start, length, t, n):
    """(offset, run length) of the first longest run of action t inside the segment."""
    best_off, best_len, cur = 0, 0, 0
    for k in range(length):
        if state[(start + k) % n] == t:
            cur += 1
            if cur > best_len:
                best_len, best_off = cur, k - cur + 1
        else:
            cur = 0
    return best_off, best_len


@nb.njit(cache=True)
def _aggressive(state, seg_start, seg_len, seg_type, seg_defend, nseg, out_x, out_y):
    n = state.size
    offended = False
    for s in range(nseg):
        u, length, t = seg_start[s], seg_len[s], seg_type[s]
        off, run = _longest_run(state, u, length, t, n)
        p, q = (u + off) % n, (u + off + run - 1) % n
        if t == 1 and run >= 2:
            left_x, right_x = state[(p - 1) % n] == 0, state[(q + 1) % n] == 0
            if left_x:
                out_y[p] = 1
            if right_x:
                out_y[q] = 1
        elif t == 0 and seg_defend[s] and run == 2:
            out_x[p] = 1
            out_x[q] = 1
        if offended or run == length:
            continue
        offended = True
        out = out_y if t == 1 else out_x
        if run >= 1:
            out[(p - 1) % n if off >= 1 else (q + 1) % n] = 1
        else:
            v = (u + length - 1) % n
            left, right = state[(u - 1) % n] == t, state[(v + 1) % n] == t
            out[v if (right and not left) else u] = 1


@nb.njit(cache=True)
def _frontier(state, out_y):
    n = state.size
    for i in range(n):
        if state[i] == 0 and (state[(i - 1) % n] == 1 or state[(i + 1) % n] == 1):
            out_y[i] = 1
            return
    out_y[0] = 1


@nb.njit(cache=True)
def _aggressive_all_y(state, out_y):
    n = state.size
    best_start, best_len = -1, 0
    for s in range(n):
        if state[s] == 1 and state[(s - 1) % n] == 0:
            length = 0
            while length < n and state[(s + length) % n] == 1:
                length += 1
            if length > best_len:
                best_start, best_len = s, length
    if best_len == 0:
        if state.sum() == 0:
            out_y[0] = 1
        return
    out_y[(best_start - 1) % n] = 1
    if best_len >= 2:
        out_y[best_start] = 1
        out_y[(best_start + best_len - 1) % n] = 1


@nb.njit(cache=True)
def place(state, code, sx, sy, seg_start, seg_len, seg_type, seg_defend, nseg, out_x, out_y):
    """Write S_x(a), S_y(a) (0/1 per agent) of the policy in state a; random parts excluded."""
    out_x[:] = 0
    out_y[:] = 0
    if code == 0 or code == 4:
        out_x[:] = sx
        out_y[:] = sy
    elif code == 1:
        _aggressive(state, seg_start, seg_len, seg_type, seg_defend, nseg, out_x, out_y)
    elif code == 2:
        _frontier(state, out_y)
    else:
        _aggressive_all_y(state, out_y)
