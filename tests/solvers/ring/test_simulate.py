"""The simulator (issue 4): Gibbs law for static policies, a plain per-step reference for
dynamic ones, stability of realized strict attacks at β = 25, determinism, input checks."""

import importlib
import math
import random
from fractions import Fraction

import numpy as np
import pytest

from solvers import InvalidInput
from solvers.model import efficiency, potential
from solvers.ring.policies import Policy, place, policy_arrays
from solvers.ring.realize import realize
from solvers.ring.simulate import MAX_SIM_N, MAX_STEPS, simulate


def test_static_policy_visits_states_by_the_gibbs_law():
    n, alpha, beta = 6, Fraction(3, 10), 0.8
    xs, ys = (0,), (2, 3)
    res = simulate(
        alpha=alpha,
        beta=beta,
        n=n,
        policy=Policy("static", n, xs, ys),
        steps=4_000_000,
        initial="random",
        seed=3,
        occupancy=True,
    )
    profiles = ["".join("y" if (s >> i) & 1 else "x" for i in range(n)) for s in range(1 << n)]
    weights = np.array(
        [math.exp(beta * float(potential(a, alpha, x_adversaries=xs, y_adversaries=ys))) for a in profiles]
    )
    gibbs = weights / weights.sum()
    occ = np.array(res.occupancy)
    assert 0.5 * np.abs(occ - gibbs).sum() < 0.01  # total variation
    tau = 50  # conservative autocorrelation time: counts / τ are treated as independent
    counts, expected = occ * 4_000_000 / tau, gibbs * 4_000_000 / tau
    chi2 = float(((counts - expected) ** 2 / expected).sum())
    assert chi2 < 120  # 63 degrees of freedom: p ≈ 1e-5
    mean = float(sum(g * float(efficiency(a, alpha)) for g, a in zip(gibbs, profiles)))
    assert abs(res.mean_efficiency - mean) < 0.01


def _reference_loop(alpha, beta, policy, state, steps, rng):
    """Per-step log-linear learning in plain Python (u < p), the kernel's independent twin."""
    n = policy.n
    arrays = policy_arrays(policy)
    ox, oy = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    total = 0.0
    for _ in range(steps):
        place(state, *arrays, ox, oy)
        i = rng.randrange(n)
        u = [0.0, 0.0]
        for c in (0, 1):
            u[c] = sum((1 + float(alpha) if c == 0 else 1.0) for j in ((i - 1) % n, (i + 1) % n) if state[j] == c)
            u[c] += (1 + float(alpha)) * (c == 0 and ox[i]) + (c == 1 and oy[i])
        p_y = 1.0 / (1.0 + math.exp(beta * (u[0] - u[1])))
        state[i] = 1 if rng.random() < p_y else 0
        total += float(efficiency("".join("xy"[s] for s in state), alpha))
    return total / steps


def test_dynamic_policy_matches_plain_per_step_loop():
    alpha, beta, n = Fraction(1, 2), 1.5, 8
    at = realize("DI", alpha=alpha, gamma="0.6", n=n, ties="strict")
    rng = random.Random(1)
    ref = [_reference_loop(alpha, beta, at.policy, np.zeros(n, np.uint8), 10_000, rng) for _ in range(10)]
    res = simulate(alpha=alpha, beta=beta, n=n, policy=at, steps=10_000, replicas=10, initial="all-x")
    spread = math.hypot(np.std(ref) / math.sqrt(len(ref)), res.stderr)
    assert abs(res.mean_efficiency - np.mean(ref)) < 4 * spread + 1e-3


@pytest.mark.parametrize("model, n", [("SI", 20), ("SI", 30), ("DI", 10), ("DI", 30), ("SU", 20)])
def test_realized_strict_attack_stays_at_its_target(model, n):
    at = realize(model, alpha="0.5", gamma="0.6", n=n, ties="strict")
    res = simulate(alpha="0.5", beta=25, n=n, policy=at, steps=200_000, replicas=3)
    assert res.time_at_target > 0.999
    assert abs(res.mean_efficiency - float(at.efficiency)) < 1e-3


def test_exit_far_below_double_precision_happens_at_the_right_rate():
    """All-x with a y-adversary on every agent, α = 0, β = 40: each revision flips with
    p = e^-40/(1+e^-40) ≈ 4.2e-18, below the 2^-53 ≈ 1.1e-16 a 53-bit u < p resolves.  The
    exit time is Exp(p): over S steps the expected time share at all-x is (1−e^{−pS})/(pS)."""
    n, steps, reps = 12, 2 * 10**17, 40
    pol = Policy("static", n, y_adversaries=tuple(range(n)), target="x" * n)
    res = simulate(alpha=0, beta=40, n=n, policy=pol, steps=steps, replicas=reps, initial="all-x")
    p = math.exp(-40) / (1 + math.exp(-40))
    expected = (1 - math.exp(-p * steps)) / (p * steps)
    assert 0 < res.flips and abs(res.time_at_target - expected) < 0.15


def test_seeds_reproduce_and_differ():
    at = realize("SI", alpha="0.3", gamma="0.6", n=20)
    kw = dict(alpha="0.3", beta=2, n=20, policy=at, steps=50_000, replicas=2, initial="random")
    one, two = simulate(**kw, seed=5), simulate(**kw, seed=5)
    assert one.replica_means == two.replica_means and one.flips == two.flips
    assert simulate(**kw, seed=6).replica_means != one.replica_means


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(beta=0), "beta"),
        (dict(beta=-1), "beta"),
        (dict(beta="abc"), "beta"),
        (dict(beta=True), "beta"),
        (dict(steps=0), "steps"),
        (dict(steps=MAX_STEPS + 1), "steps"),
        (dict(replicas=0), "replicas"),
        (dict(n=2), "n"),
        (dict(n=MAX_SIM_N + 1), "n"),
        (dict(initial="xyz"), "initial"),
        (dict(initial="xy" * 3), "initial"),
        (dict(initial="sideways"), "initial"),
        (dict(policy="static"), "policy"),
        (dict(policy=Policy("static", 10, y_adversaries=(10,))), "y_adversaries"),
        (dict(policy=Policy("static", 10, x_adversaries=(1,), y_adversaries=(1,))), "y_adversaries"),
        (dict(policy=Policy("static", 9)), "policy"),
        (dict(occupancy=True, n=17, policy=Policy("static", 17)), "occupancy"),
        (dict(steps=10**18, replicas=100), "steps"),
    ],
)
def test_bad_input(kwargs, field):
    base = dict(alpha="0.3", beta=1, n=10, policy=Policy("static", 10, target="x" * 10), steps=10)
    with pytest.raises(InvalidInput, match=f"^{field}: "):
        simulate(**{**base, **kwargs})


# --- issue 9 item 2: chunked runs, progress, projected time ----------------------------------------


def test_a_run_cut_into_tiny_chunks_is_the_same_run(monkeypatch):
    engine = importlib.import_module("solvers.engine.run")

    at = realize("DI", alpha="1/2", gamma="3/5", n=12, ties="strict")
    kwargs = dict(alpha="1/2", beta=2, n=12, policy=at, steps=200_000, replicas=3, seed=7, initial="random")
    whole = simulate(**kwargs)
    monkeypatch.setattr(engine, "_PLACED_WORK", 12 * 3)  # every chunk three flips long
    cut = simulate(**kwargs)
    assert cut.replica_means == whole.replica_means and cut.flips == whole.flips


def test_progress_reaches_the_total_and_never_goes_back():
    at = realize("SI", alpha="1/2", gamma="3/5", n=30)
    seen = []
    simulate(alpha="1/2", beta=1, n=30, policy=at, steps=300_000, replicas=2, progress=lambda d, t: seen.append((d, t)))
    done = [d for d, _ in seen]
    assert done == sorted(done) and seen[-1] == (600_000, 600_000)


def test_a_run_projected_past_its_time_limit_stops_early_naming_steps():
    from solvers.ring.simulate import SimulationTooLong

    at = realize("SI", alpha="1/2", gamma="3/5", n=30)
    with pytest.raises(SimulationTooLong, match=r"^steps: estimated .* s for .* over the 2 s limit"):
        simulate(alpha="1/2", beta=1, n=30, policy=at, steps=10**14, time_limit=2)
