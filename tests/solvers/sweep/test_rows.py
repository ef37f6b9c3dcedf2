import pytest

from solvers import InvalidInput
from solvers.sweep.rows import flat_row, plot_rows, rows_csv, without_timings

RESULT = {
    "alpha": {"exact": "3/10", "value": 0.3},
    "efficiency": {"exact": "43/65", "value": 43 / 65},
    "certificate": {"status": "optimal", "solve_seconds": 0.02},
    "patterns": [{"lx": 4}],
    "proven": True,
}


def test_a_row_puts_the_exact_value_beside_its_float_and_flattens_nested_fields():
    row = flat_row(2, {"model": "SI", "alpha": "0.3", "attack": {"gamma": "3/5"}}, True, RESULT, "", 0.0123456789)
    assert row == {
        "case": 2,
        "status": "ok",
        "error": "",
        "seconds": 0.012346,
        "model": "SI",
        "alpha": "3/10",
        "attack.gamma": "3/5",
        "alpha_float": 0.3,
        "efficiency": "43/65",
        "efficiency_float": 43 / 65,
        "certificate.status": "optimal",
        "certificate.solve_seconds": 0.02,
        "patterns": '[{"lx":4}]',
        "proven": True,
    }


def test_an_error_row_keeps_its_input_and_message():
    assert flat_row(0, {"alpha": "2"}, False, None, "alpha: too big", 0.0) == {
        "case": 0,
        "status": "error",
        "error": "alpha: too big",
        "seconds": 0.0,
        "alpha": "2",
    }


def test_csv_has_every_column_in_order_of_first_appearance():
    text = rows_csv(
        [
            {"case": 0, "status": "ok", "error": "", "seconds": 0, "a": 1},
            {"case": 1, "status": "error", "error": "x", "seconds": 0, "b": 2},
        ]
    )
    assert text == "case,status,error,seconds,a,b\n0,ok,,0,1,\n1,error,x,0,,2\n"


def test_timings_are_dropped_and_nothing_else():
    assert without_timings([RESULT, {"steps_per_second": 3.0, "mean_efficiency": 0.7}]) == [
        {**RESULT, "certificate": {"status": "optimal"}},
        {"mean_efficiency": 0.7},
    ]


def test_a_figure_names_a_missing_column():
    rows = [flat_row(0, {"gamma": "1/5"}, True, RESULT, "", 0.1)]
    assert plot_rows(rows, x="gamma", fmt="svg").startswith(b"<?xml")
    with pytest.raises(InvalidInput, match="^beta: no such column"):
        plot_rows(rows, x="beta")


def test_unproven_efficiencies_are_intervals_in_the_figure():
    from solvers.sweep.rows import _series

    rows = [
        {"status": "ok", "gamma": "1/5", "efficiency": "9/10", "proven": True, "lower_bound": "9/10"},
        {"status": "ok", "gamma": "2/5", "efficiency": "4/5", "proven": False, "lower_bound": "3/5"},
        {"status": "ok", "gamma": "3/5", "efficiency": "3/4", "proven": "false", "lower_bound": ""},
    ]
    points = _series(rows, "gamma", "efficiency", None)[""]
    assert points == [(0.2, 0.9, None), (0.4, 0.8, 0.6), (0.6, 0.75, 0.0)]
    assert plot_rows(rows, x="gamma", fmt="svg").startswith(b"<?xml")
