"""The forest DP's compiled merge (solvers.graph.exact.forest_kernel) against a plain (min, +)
product over every pair of entries, on random tables shaped like the DP's: nonincreasing in
the number of adversaries, INF before each column's first finite row, long runs of equal
differences (the convolution's linear runs) and irregular stretches."""

import numpy as np
import pytest

from solvers.graph.exact.forest_kernel import INF, INF32, add_own, find_split, merge


def _table(rng, rows: int, cols: int) -> np.ndarray:
    T = np.full((rows, cols), INF, dtype=np.int64)
    for c in range(cols):
        first = int(rng.integers(0, min(rows, 5)))
        v = int(rng.integers(60, 400))
        regular = int(rng.integers(0, rows + 1) if rng.random() < 0.5 else rng.integers(0, 8))  # then mostly one step
        step = int(rng.integers(0, 12))
        for k in range(first, rows):
            T[k, c] = v
            v = max(0, v - (step if k >= regular and rng.random() < 0.95 else int(rng.integers(0, 30))))
    return np.minimum.accumulate(T, axis=0)


def _plain_merge(P, plo, G, glo, kcap, nlo, nhi):
    """Every pair: out[k1 + k2, clip(d1 + c)] = min P + G, then at most k adversaries."""
    kn = min(P.shape[0] + G.shape[0] - 1, kcap + 1)
    out = np.full((kn, nhi - nlo + 1), INF, dtype=np.int64)
    rows = np.add.outer(np.arange(P.shape[0]), np.arange(G.shape[0]))
    for i1 in range(P.shape[1]):
        for i2 in range(G.shape[1]):
            s = i1 + plo + i2 + glo
            if s < nlo:
                continue
            sums = np.add.outer(P[:, i1], G[:, i2])
            ok = np.logical_and.outer(P[:, i1] < INF, G[:, i2] < INF) & (rows < kn)
            np.minimum.at(out[:, min(s, nhi) - nlo], rows[ok], sums[ok])
    return np.minimum.accumulate(out, axis=0)


def _at_least(T: np.ndarray) -> np.ndarray:
    """T[k, d] → the least over margins ≥ d: what every use of a table reads."""
    return np.minimum.accumulate(T[:, ::-1], axis=1)[:, ::-1]


def _cases(count: int, seed: int, most_rows: int = 120):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        rows = rng.integers(1, most_rows, size=2)
        P, G = _table(rng, int(rows[0]), int(rng.integers(1, 7))), _table(rng, int(rows[1]), int(rng.integers(1, 7)))
        if rng.random() < 0.15:
            P = np.zeros((1, 1), dtype=np.int64)  # a node's first child
        nlo = int(rng.integers(-8, 4))
        kcap = int(rng.integers(0, 2 * most_rows + 10))
        olo = int(rng.integers(0, 3)) if rng.random() < 0.5 else int(rng.integers(0, 2 * most_rows))
        nhi = nlo + int(rng.integers(0, 10))
        out.append((P, int(rng.integers(-5, 5)), G, int(rng.integers(-5, 5)), kcap, nlo, nhi, olo))
    return out


@pytest.mark.parametrize("P, plo, G, glo, kcap, nlo, nhi, olo", _cases(300, 5) + _cases(100, 7, most_rows=600))
def test_merge_equals_every_pair_from_the_first_needed_row(P, plo, G, glo, kcap, nlo, nhi, olo):
    got = merge(P, plo, G, glo, kcap, nlo, nhi, olo)
    want = _plain_merge(P, plo, G, glo, kcap, nlo, nhi)
    first = min(olo, want.shape[0] - 1)
    assert got.shape == want.shape
    assert np.array_equal(_at_least(got[first:]), _at_least(want[first:]))
    assert np.all(got[first:] >= want[first:])  # what it holds is a real pair's sum
    assert np.all(got[:first] == INF)


def _narrow(T: np.ndarray) -> np.ndarray:
    """An int64 table as the DP's int32 tables hold it (INF32 for INF)."""
    return np.where(T >= INF, INF32, T).astype(np.int32)


@pytest.mark.parametrize("P, plo, G, glo, kcap, nlo, nhi, olo", _cases(150, 8) + _cases(30, 9, most_rows=600))
def test_merge_on_int32_tables_is_the_merge_on_int64_tables(P, plo, G, glo, kcap, nlo, nhi, olo):
    """Entry for entry, INF32 where int64 has INF (the same code, compiled for each)."""
    wide = merge(P, plo, G, glo, kcap, nlo, nhi, olo)
    narrow = merge(_narrow(P), plo, _narrow(G), glo, kcap, nlo, nhi, olo)
    assert narrow.dtype == np.int32 and np.array_equal(narrow, _narrow(wide))
    k1, d1, k2, c = find_split(_narrow(P), plo, _narrow(G), glo, narrow.shape[0] - 1, nlo, int(narrow.min()), nlo, nhi)
    assert (k1 >= 0) == (int(narrow.min()) < INF32)


@pytest.mark.parametrize("P, plo, G, glo, kcap, nlo, nhi, olo", _cases(60, 6))
def test_find_split_reads_back_each_least_entry(P, plo, G, glo, kcap, nlo, nhi, olo):
    got = merge(P, plo, G, glo, kcap, nlo, nhi, olo)
    least = _at_least(got)
    for k in range(min(olo, got.shape[0] - 1), got.shape[0]):
        for i in range(got.shape[1]):
            if least[k, i] >= INF:
                continue
            k1, d1, k2, c = find_split(P, plo, G, glo, k, i + nlo, int(least[k, i]), nlo, nhi)
            assert k1 >= 0 and k1 + k2 <= k and min(d1 + c, nhi) >= i + nlo
            assert P[k1, d1 - plo] + G[k2, c - glo] == least[k, i]


@pytest.mark.parametrize("seed", range(40))
@pytest.mark.parametrize("allowed", [True, False])
def test_add_own_from_its_first_row_equals_every_choice(seed, allowed):
    rng = np.random.default_rng(seed)
    P = _table(rng, int(rng.integers(1, 30)), int(rng.integers(1, 8)))
    plo, shift, kcap = int(rng.integers(-6, 3)), int(rng.integers(1, 9)), int(rng.integers(0, 40))
    lo = int(rng.integers(-6, 2))
    hi = lo + int(rng.integers(0, 8))
    first = int(rng.integers(0, 35))
    got = add_own(P, plo, shift, allowed, kcap, lo, hi, first)
    rows = min(P.shape[0] + (1 if allowed else 0), kcap + 1)
    want = np.full((rows, hi - lo + 1), INF, dtype=np.int64)
    for k in range(rows):
        for own in (0, 1) if allowed else (0,):
            if k - own < 0:
                continue
            for i in range(P.shape[1]):
                v, d = P[min(k - own, P.shape[0] - 1), i], i + plo + own * shift
                if v < INF and d >= lo:
                    want[k, min(d, hi) - lo] = min(want[k, min(d, hi) - lo], v)
    want = np.minimum.accumulate(want, axis=0)
    first = min(first, rows - 1)
    assert np.array_equal(got[first:], want[first:]) and np.all(got[:first] == INF)
    narrow = add_own(_narrow(P), plo, shift, allowed, kcap, lo, hi, first)
    assert narrow.dtype == np.int32 and np.array_equal(narrow, _narrow(got))  # int32 tables alike
