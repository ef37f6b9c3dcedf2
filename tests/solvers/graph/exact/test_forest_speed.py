"""The machine's speed on the forest DP: measured once, clamped, or fixed by the environment."""

from fractions import Fraction

import networkx as nx
import pytest

from solvers.graph.exact import forest_speed
from solvers.graph.exact.forest_speed import MAX_FACTOR, MIN_FACTOR, REFERENCE_SECONDS, SPEED_ENV, speed_factor
from solvers.graph.read.graphs import parse_graph
from solvers.graph.structure import MEASURE_ABOVE, forest_seconds


@pytest.fixture
def measuring(monkeypatch):
    """Measure (no fixed factor); the calibration's time is the one the test sets."""
    monkeypatch.delenv(SPEED_ENV, raising=False)
    monkeypatch.setattr(forest_speed, "_measured", None)
    times: list[float] = []

    def calibration_seconds() -> float:
        times.append(seconds[0])
        return seconds[0]

    seconds = [REFERENCE_SECONDS]
    monkeypatch.setattr(forest_speed, "calibration_seconds", calibration_seconds)
    return seconds, times


@pytest.mark.parametrize(
    ("ratio", "factor"),
    [(1, 1), (1.9, 1), (0.7, 1), (2.5, 1.25), (0.5, 0.75), (100, MAX_FACTOR), (0.01, MIN_FACTOR)],
)
def test_the_factor_is_the_calibration_time_over_the_reference_beyond_the_noise_clamped(measuring, ratio, factor):
    """Inside DEAD_BAND (2/3, 2) a reading is noise (1); outside, it counts beyond the edge."""
    seconds, times = measuring
    seconds[0] = REFERENCE_SECONDS * ratio
    assert speed_factor() == pytest.approx(factor)
    seconds[0] = REFERENCE_SECONDS * 3
    assert speed_factor() == pytest.approx(factor) and len(times) == 1  # measured once


def test_the_environment_fixes_the_factor(monkeypatch, measuring):
    _, times = measuring
    monkeypatch.setenv(SPEED_ENV, "2")
    assert speed_factor() == 2 and times == []


@pytest.mark.parametrize("text", ["fast", "0", "-1", "nan"])
def test_a_bad_factor_in_the_environment_is_refused_naming_it(monkeypatch, text):
    monkeypatch.setenv(SPEED_ENV, text)
    with pytest.raises(ValueError, match=SPEED_ENV):
        speed_factor()


def test_a_large_forest_is_budgeted_at_the_measured_speed_a_small_one_is_not(measuring):
    seconds, times = measuring
    small = parse_graph(nx.random_labeled_tree(30, seed=2))
    large = parse_graph(nx.random_labeled_tree(3000, seed=2))
    alpha = Fraction(3, 10)
    seconds[0] = REFERENCE_SECONDS
    base_small, base_large = forest_seconds(small, alpha, 18), forest_seconds(large, alpha, 1800)
    assert base_small is not None and base_large is not None
    assert base_small < MEASURE_ABOVE < base_large
    forest_speed._measured = None
    seconds[0] = 6 * REFERENCE_SECONDS  # 3× beyond the noise band's upper edge, 2
    assert forest_seconds(large, alpha, 1800) == pytest.approx(3 * base_large)
    assert forest_seconds(small, alpha, 18) == base_small
    assert forest_seconds(large, alpha, 1800, measure=False) == pytest.approx(base_large)


def test_the_calibration_runs_the_dp():
    """The real calibration: a positive time (not asserted against any speed)."""
    assert forest_speed.calibration_seconds() > 0
