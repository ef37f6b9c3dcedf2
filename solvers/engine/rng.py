"""Random bits for the engine's kernels (compiled).

- xoshiro256** (``one_draw``), seeded by splitmix64 (``seed_state``), its state in registers.
- ``index``: an agent uniform on 0..n−1 exactly, by Lemire's multiply-shift on 32 bits with
  rejection: with x uniform on [0, 2³²) and m = x·n, i = ⌊m / 2³²⌋ is accepted unless
  m mod 2³² < 2³² mod n; the accepted values give every i exactly ⌊2³²/n⌋ times.
- ``bernoulli_tail``: 1 with probability f exactly, f a double in [0, 1]: a uniform real u
  is compared with f's binary expansion 32 bits at a time (u < f iff the first block where
  they differ has u's smaller); every step of the expansion is exact in double precision.
- ``popcount``: the number of set bits of a 64-bit word (LLVM's ctpop).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np
from llvmlite import ir  # type: ignore[import-untyped]
from numba import types
from numba.extending import intrinsic

__all__ = ["seed_state", "one_draw", "index", "reject_below", "bernoulli_tail", "popcount"]

_M32 = np.uint64(0xFFFFFFFF)


@intrinsic
def popcount(typingctx, x):
    """Set bits of a uint64 word."""
    if x != types.uint64:
        return None
    sig = types.uint64(types.uint64)

    def codegen(context, builder, signature, args):
        fn = builder.module.declare_intrinsic("llvm.ctpop", [ir.IntType(64)])
        return builder.call(fn, args)

    return sig, codegen


def seed_state(seed: int) -> np.ndarray:
    """xoshiro256** state from a seed by splitmix64."""
    out = np.zeros(4, dtype=np.uint64)
    x = seed & (2**64 - 1)
    for i in range(4):
        x = (x + 0x9E3779B97F4A7C15) & (2**64 - 1)
        z = x
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & (2**64 - 1)
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & (2**64 - 1)
        out[i] = z ^ (z >> 31)
    return out


def reject_below(n: int) -> np.uint64:
    """2³² mod n: ``index`` rejects the products whose low 32 bits fall below it."""
    return np.uint64((1 << 32) % n)


@nb.njit(cache=True, inline="always")
def _rotl(x, k):
    return (x << np.uint64(k)) | (x >> np.uint64(64 - k))


@nb.njit(cache=True, inline="always")
def one_draw(s0, s1, s2, s3):
    """One xoshiro256** output and the next state."""
    result = _rotl(s1 * np.uint64(5), 7) * np.uint64(9)
    t = s1 << np.uint64(17)
    s2 ^= s0
    s3 ^= s1
    s1 ^= s2
    s0 ^= s3
    s2 ^= t
    return result, s0, s1, s2, _rotl(s3, 45)


@nb.njit(cache=True, inline="always")
def index(r, nn, reject):
    """(agent, accepted) from the high 32 bits of r (module docstring); nn = n as uint64."""
    m = (r >> np.uint64(32)) * nn
    return np.int64(m >> np.uint64(32)), (m & _M32) >= reject


@nb.njit(cache=True)
def bernoulli_tail(f, s0, s1, s2, s3):
    """(1 with probability f, the next state): u < f decided on the first differing block."""
    while True:
        if f >= 1.0:
            return True, s0, s1, s2, s3
        if f <= 0.0:
            return False, s0, s1, s2, s3
        r, s0, s1, s2, s3 = one_draw(s0, s1, s2, s3)
        w = np.int64(r >> np.uint64(32))
        v = math.ldexp(f, 32)
        block = math.floor(v)
        if w != np.int64(block):
            return w < np.int64(block), s0, s1, s2, s3
        f = v - block
