"""The drawing data endpoints the web page uses: GET /v1/figure-data equals the curve
endpoint and the library exactly; POST /v1/layout gives a position per agent; bad input."""

from fractions import Fraction

import pytest

from solvers.graph.draw.layout import layout
from solvers.graph.read.graphs import parse_graph
from solvers.ring.figure import figure_series


@pytest.mark.parametrize(
    "query",
    [
        {"alpha": "1/2"},
        {"alpha": "3/10", "n": "20", "ties": "strict"},
        {"alpha": "0.3", "models": "SI,DU", "k": "2", "points": "11"},
    ],
)
def test_figure_data_equals_the_library(client, query):
    r = client.get("/v1/figure-data", params=query)
    assert r.status_code == 200, r.text
    body = r.json()
    expected = figure_series(
        alpha=query["alpha"],
        models=query.get("models", "SI,DI,SU,DU").split(","),
        n=int(query["n"]) if "n" in query else None,
        k=int(query.get("k", 1)),
        ties=query.get("ties", "adversary"),
        points=int(query.get("points", 201)),
    )
    assert [s["model"] for s in body["series"]] == [s.model for s in expected]
    for got, want in zip(body["series"], expected):
        assert [(p["gamma"]["exact"], p["efficiency"]["exact"]) for p in got["points"]] == [
            (str(g), str(e)) for g, e in want.points
        ]
        assert got["steps"] == want.steps
        assert (got["jump"] and got["jump"]["value"]["exact"]) == (want.jump_from and str(want.jump_from))
    assert (body["saturation"] is None) == (query.get("ties") == "strict")


def test_figure_data_points_equal_the_curve_endpoint(client):
    data = client.get("/v1/figure-data", params={"alpha": "1/2", "models": "SI,DI"}).json()
    for series in data["series"]:
        pts = series["points"][1:] if series["jump"] else series["points"]
        gammas = [p["gamma"]["exact"] for p in pts]
        curve = client.post("/v1/curve", json={"model": series["model"], "alpha": "1/2", "gammas": gammas}).json()
        assert [p["efficiency"]["exact"] for p in curve["points"]] == [p["efficiency"]["exact"] for p in pts]
    di = data["series"][1]
    assert di["jump"] == {
        "gamma": "0",
        "value": {"exact": "1", "value": 1.0},
        "limit": {"exact": "2/3", "value": float(Fraction(2, 3))},
    }
    assert data["saturation"]["gamma_sat_si"]["exact"] == "6/7"


@pytest.mark.parametrize(
    "query, field",
    [
        ({"alpha": "1"}, "alpha"),
        ({"alpha": "1/2", "models": "SI,XX"}, "models"),
        ({"alpha": "1/2", "width": "300"}, "width"),
        ({}, "alpha"),
    ],
)
def test_figure_data_bad_input(client, query, field):
    r = client.get("/v1/figure-data", params=query)
    assert r.status_code == 422
    assert r.headers["content-type"] == "application/problem+json"
    assert r.json()["detail"].startswith(f"{field}: ")


@pytest.mark.parametrize(
    "graph",
    [{"family": "karate"}, {"family": "ring", "n": 12}, {"edges": [["a", "b"], ["b", "c"], ["c", "a"], ["c", "d"]]}],
)
def test_layout_is_the_pictures_layout(client, graph):
    r = client.post("/v1/layout", json={"graph": graph})
    assert r.status_code == 200, r.text
    body = r.json()
    g = parse_graph(graph)
    assert body["graph"]["labels"] == list(g.labels)
    assert body["edges"] == g.edges.tolist()
    assert sum(body["positions"], []) == pytest.approx(layout(g).ravel().tolist(), abs=1e-6)


def test_layout_refuses_a_graph_too_big_to_draw(client):
    r = client.post("/v1/layout", json={"graph": {"family": "grid", "rows": 80, "cols": 80}})
    assert r.status_code == 422
    assert r.json()["detail"].startswith("graph: pictures are drawn for at most 5000 agents")


def test_simulate_trace_over_http(client):
    r = client.post(
        "/v1/simulate",
        json={
            "alpha": "1/2",
            "beta": 3,
            "n": 10,
            "steps": 10000,
            "replicas": 2,
            "trace": 4,
            "attack": {"model": "DI", "gamma": "3/5", "ties": "strict"},
        },
    )
    assert r.status_code == 200, r.text
    trace = r.json()["simulation"]["trace"]
    assert [(w["start"], w["end"]) for w in trace] == [(0, 2500), (2500, 5000), (5000, 7500), (7500, 10000)]
    assert sum(w["efficiency"] for w in trace) / 4 == pytest.approx(r.json()["simulation"]["mean_efficiency"])
    bad = client.post(
        "/v1/simulate", json={"alpha": "1/2", "n": 10, "trace": 1001, "attack": {"model": "DI", "gamma": "3/5"}}
    )
    assert bad.status_code == 422 and bad.json()["detail"].startswith("trace: ")
