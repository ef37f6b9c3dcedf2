from fractions import Fraction

import pytest

from solvers import InvalidInput, curve, worst_case
from solvers.api import MAX_CURVE_POINTS
from solvers.ring.finite import MAX_FINITE_N


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(model="SI", alpha=1, gamma="0.5"), "alpha"),
        (dict(model="SI", alpha=-0.1, gamma="0.5"), "alpha"),
        (dict(model="SI", alpha="0.3", gamma=1.5), "gamma"),
        (dict(model="SI", alpha="abc", gamma="0.5"), "alpha"),
        (dict(model="SI", alpha="0.1234567", gamma="0.5"), "alpha"),
        (dict(model="SI", alpha="0.3", gamma="0.5", n=2), "n"),
        (dict(model="SI", alpha="0.3", gamma="0.5", n=MAX_FINITE_N + 1), "n"),
        (dict(model="SU", alpha="0.3", gamma="0.5", k=0), "k"),
        (dict(model="XX", alpha="0.3", gamma="0.5"), "model"),
        (dict(model="DI", alpha="0.3", gamma="0.5", k=2), "k"),
        (dict(model="SU", alpha="0.1", gamma="0.5", k=3, n=5), "n"),
        (dict(model="SI", alpha="0.3", gamma="0.5", ties="loose"), "ties"),
        (dict(model="SI", alpha="0.3", gamma="0.5", method="simplex"), "method"),
        (dict(model="SI", alpha="0.3", gamma="0.5", time_limit=0), "time_limit"),
        (dict(model="SI", alpha="0.3", gamma="0.5", time_limit=True), "time_limit"),
        (dict(model="SI", alpha="0.3", gamma="0.5", time_limit=601), "time_limit"),
        (dict(model="SI", alpha="0.3", gamma="0.5", cross_check="yes"), "cross_check"),
    ],
)
def test_invalid_input_names_the_argument(kwargs, field):
    model = kwargs.pop("model")
    with pytest.raises(InvalidInput, match=f"^{field}: ") as info:
        worst_case(model, **kwargs)
    assert info.value.field == field and isinstance(info.value, ValueError)


def test_gamma_zero_is_harmless_for_every_model():
    for model in ("SI", "DI", "SU", "DU"):
        wc = worst_case(model, alpha="0.3", gamma=0)
        assert wc.efficiency == 1 and wc.policy == "none"


def test_inputs_are_echoed_exactly():
    wc = worst_case("si", alpha=0.3, gamma="3/5", n=20, ties="strict")
    assert (wc.model, wc.alpha, wc.gamma, wc.n, wc.ties, wc.k, wc.method) == (
        "SI",
        Fraction(3, 10),
        Fraction(3, 5),
        20,
        "strict",
        1,
        "milp",
    )
    assert worst_case("SU", alpha=0.3, gamma="3/5").method == "closed-form"


def test_curve_matches_pointwise_and_checks_grid():
    grid = [Fraction(i, 10) for i in range(11)]
    c = curve("DI", alpha="1/3", gammas=grid)
    assert c.efficiencies == tuple(worst_case("DI", alpha="1/3", gamma=g).efficiency for g in grid)
    with pytest.raises(InvalidInput, match=r"^gammas\[1\]: "):
        curve("SI", alpha="0.3", gammas=["0.1", "2"])
    with pytest.raises(InvalidInput, match=r"^gammas: "):
        curve("SI", alpha="0.3", gammas=[])
    with pytest.raises(InvalidInput, match=r"^gammas: "):
        curve("SI", alpha="0.3", gammas=[0] * (MAX_CURVE_POINTS + 1))
