"""Figure 1 from exact values (issue 9 item 7): jumps, steps, formats, bad input."""

from fractions import Fraction

import pytest

from solvers import InvalidInput, curve
from solvers.ring.figure import asymptotic_series, finite_series, render_figure

MAGIC = {"png": b"\x89PNG\r\n\x1a\n", "svg": b"<?xml", "pdf": b"%PDF"}


@pytest.mark.parametrize("model, jumps", [("SI", False), ("DI", True), ("SU", False), ("DU", True)])
def test_jumps_at_zero_are_drawn_as_jumps(model, jumps):
    alpha = Fraction(1, 2)
    s = asymptotic_series(model, alpha, "adversary", 1, 11, model)
    if jumps:
        assert s.jump_from == 1 and s.points[0] == (0, Fraction(2, 3))  # η(0) = 1, η(0+) = 1/(1+α)
    else:
        assert s.jump_from is None and s.points[0] == (0, 1)
    for g, e in s.points[1:]:
        assert curve(model, alpha=alpha, gammas=[g]).efficiencies[0] == e


def test_breakpoints_of_the_envelope_are_sampled():
    s = asymptotic_series("SI", Fraction(3, 10), "adversary", 1, 3, "SI")
    assert {Fraction(3, 10), Fraction(6, 13), Fraction(6, 7)} <= {g for g, _ in s.points}  # SI vertices, α = 3/10


def test_finite_curves_are_steps_of_the_budget():
    s = finite_series("DI", Fraction(3, 10), "strict", 20, "DI")
    assert s.steps and len(s.points) == 21
    assert dict(s.points)[Fraction(12, 20)] == Fraction(31, 52)


@pytest.mark.parametrize("fmt", ["png", "svg", "pdf"])
def test_formats(fmt):
    data = render_figure(alpha="1/2", models=["SI", "DI"], n=10, fmt=fmt, width=300, height=200)
    assert data.startswith(MAGIC[fmt])


def test_png_has_the_requested_size():
    data = render_figure(alpha="1/2", width=640, height=400)
    assert int.from_bytes(data[16:20], "big") == 640 and int.from_bytes(data[20:24], "big") == 400


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(models=["SI", "XX"]), "models"),
        (dict(models=[]), "models"),
        (dict(models=["SI", "SI"]), "models"),
        (dict(fmt="gif"), "format"),
        (dict(points=1), "points"),
        (dict(width=10), "width"),
        (dict(alpha="1"), "alpha"),
    ],
)
def test_bad_input(kwargs, field):
    with pytest.raises(InvalidInput, match=f"^{field}: "):
        render_figure(**{"alpha": "1/2", **kwargs})
