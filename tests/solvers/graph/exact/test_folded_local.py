"""The interior agents' undominated options (solvers.graph.exact.folded._undominated_local)."""

import random

import pytest

from solvers.graph.exact.folded import _undominated_local


def _pairwise(opts):
    """Every pair compared: kept unless another has no more adversaries, no less margin and
    no more welfare (of equal ones the first)."""
    out = []
    for i, (k, g, f, tag) in enumerate(opts):
        beaten = any(
            ((k2, g2, f2) != (k, g, f) and k2 <= k and g2 >= g and f2 <= f) or ((k2, g2, f2) == (k, g, f) and j < i)
            for j, (k2, g2, f2, _) in enumerate(opts)
        )
        if not beaten:
            out.append((k, g, f, tag))
    return out


@pytest.mark.parametrize("seed", range(5))
def test_the_sweep_keeps_what_the_pairwise_comparison_keeps(seed):
    rng = random.Random(seed)
    for _ in range(400):
        m = rng.randint(0, 40)
        opts = [(rng.randint(0, 5), rng.randint(-4, 4), rng.randint(0, 6), j) for j in range(m)]
        assert _undominated_local(opts) == _pairwise(opts)
