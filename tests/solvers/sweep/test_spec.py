import pytest

from solvers import InvalidInput
from solvers.sweep import make_batches
from solvers.sweep.local import prepare_sweep
from solvers.sweep.spec import case_count, case_field, expand, library_case


def test_a_grid_is_the_cartesian_product_first_field_slowest():
    op, cases = expand(
        {
            "operation": "worst-case",
            "base": {"model": "SI"},
            "grid": {"alpha": ["1/10", "1/2"], "gamma": ["0", "1/5", "2/5"]},
        }
    )
    assert op == "worst-case"
    assert [(c.body["alpha"], c.body["gamma"]) for c in cases] == [
        ("1/10", "0"),
        ("1/10", "1/5"),
        ("1/10", "2/5"),
        ("1/2", "0"),
        ("1/2", "1/5"),
        ("1/2", "2/5"),
    ]
    assert all(c.body["model"] == "SI" for c in cases)


def test_a_dotted_grid_field_sets_a_nested_value_without_touching_the_base():
    base = {"alpha": "1/2", "n": 20, "attack": {"model": "SI", "gamma": "1/5"}}
    _, cases = expand({"operation": "simulate", "base": base, "grid": {"attack.gamma": ["2/5", "3/5"], "seed": [1]}})
    assert [c.body["attack"] for c in cases] == [{"model": "SI", "gamma": "2/5"}, {"model": "SI", "gamma": "3/5"}]
    assert base["attack"]["gamma"] == "1/5"


@pytest.mark.parametrize(
    "spec, field",
    [
        ([], "spec"),
        ({"operation": "nope", "cases": [{}]}, "operation"),
        ({"operation": "curve"}, "cases"),
        ({"operation": "curve", "cases": [{}], "grid": {"a": [1]}}, "cases"),
        ({"operation": "curve", "cases": []}, "cases"),
        ({"operation": "curve", "grid": {}}, "grid"),
        ({"operation": "curve", "grid": {"alpha": []}}, "grid.alpha"),
        ({"operation": "curve", "grid": {"alpha": [1]}, "extra": 1}, "extra"),
        ({"operation": "curve", "cases": [3]}, "cases[0]"),
    ],
)
def test_a_bad_spec_names_its_field(spec, field):
    with pytest.raises(InvalidInput) as err:
        expand(spec)
    assert err.value.field == field


def test_too_many_cases_are_refused_before_they_are_built():
    spec = {"operation": "worst-case", "grid": {"alpha": list(range(1000)), "gamma": list(range(1000))}}
    assert case_count(spec) == 10**6
    with pytest.raises(InvalidInput, match="^grid: at most 10 cases, got 1000000"):
        expand(spec, max_cases=10)


def test_fields_are_named_as_the_spec_wrote_them():
    _, listed = expand({"operation": "curve", "cases": [{"a": 1}, {"a": 2}]})
    _, grid = expand({"operation": "simulate", "base": {"n": 3}, "grid": {"attack.gamma": [1]}})
    assert case_field(listed[1], "alpha") == "cases[1].alpha"
    assert case_field(grid[0], "attack.gamma") == "grid.attack.gamma"
    assert case_field(grid[0], "attack") == "grid.attack.gamma"
    assert case_field(grid[0], "n") == "base.n"


@pytest.mark.parametrize(
    "op, body, field",
    [
        ("worst-case", {"model": "SI"}, "alpha"),
        ("worst-case", {"model": "SI", "alpha": "1/2", "colour": 1}, "colour"),
        ("worst-case", {"model": "SI", "alpha": "2"}, "alpha"),
        ("simulate", {"alpha": "1/2", "n": 10}, "attack"),
        ("validate", {"alpha": "1/2", "profile": "xyy", "policy": {}}, "policy.kind"),
    ],
)
def test_library_cases_check_their_fields(op, body, field):
    with pytest.raises(InvalidInput) as err:
        library_case(op, body)
    assert err.value.field == field


def test_a_library_sweep_names_the_case_of_a_bad_field():
    with pytest.raises(InvalidInput, match=r"^cases\[1\]\.alpha: "):
        prepare_sweep(
            {
                "operation": "worst-case",
                "cases": [
                    {"model": "SI", "alpha": "1/2", "gamma": "1/5"},
                    {"model": "SI", "alpha": "7/5", "gamma": "1/5"},
                ],
            }
        )


def test_curve_points_become_the_gammas_of_the_grid():
    job, payload, _ = library_case("curve", {"model": "DI", "alpha": "1/2", "points": 3})
    assert job == "curve" and payload["gammas"] == ["0", "1/2", "1"] and "points" not in payload


CASE = (0, "worst_case", {}, 0.1)


@pytest.mark.parametrize(
    "estimates, workers, sizes",
    [
        ([0.1] * 100, 2, [10] * 10),  # 10 s of work: batches of 1 s
        ([0.001] * 1000, 2, [125] * 8),  # 1 s in all: about four tasks per worker
        ([5.0, 0.01, 0.01, 5.0], 2, [1, 2, 1]),  # a long case runs alone
        ([1e-6] * 3000, 1, [1000, 1000, 1000]),  # never more than 1000 cases
    ],
)
def test_batches_hold_about_a_second_and_keep_every_worker_busy(estimates, workers, sizes):
    cases = [(i, "worst_case", {}, e) for i, e in enumerate(estimates)]
    batches = make_batches(cases, batch_seconds=1.0, workers=workers)
    assert [len(b) for b in batches] == sizes
    assert [c for b in batches for c in b] == cases


def test_batches_grow_when_cases_run_faster_than_estimated():
    from solvers.sweep.runner import _Feed

    feed = _Feed([(i, "worst_case", {}, 0.125) for i in range(1000)], batch_seconds=1.0, workers=2)
    first = feed.next()
    assert len(first) == 8  # 1 s of estimated work
    feed.learn(first, [(c[0], True, {}, "", 0.0078125) for c in first])  # each took 1/16 of its estimate
    second = feed.next()
    assert len(second) == 124  # 992 × 1/128 s = 7.75 s left, over 4 tasks per worker: 0.97 s each
    rest = []
    while batch := feed.next():
        rest += batch
    assert [c[0] for c in first + second + rest] == list(range(1000))
