"""POST /v1/uninformed (issue 22, item 5): the same law as the library, and bad input named."""

import tempfile
from pathlib import Path

import networkx as nx
import pytest

from app.main import create_app
from solvers import uninformed
from solvers.graph.uninformed.report import uninformed_json
from tests.app.conftest import TEST_SETTINGS, started


@pytest.fixture(scope="module")
def roomy_client():
    """A service whose limit on one solve (60 s) none of these draws comes near: its answers
    make every draw asked for, as the library's do, however loaded the machine (the shared
    client's 3 s limit leaves a comparison's 36 classes a few hundredths of a second each)."""
    store = str(Path(tempfile.mkdtemp(prefix="advcoord-test-")) / "jobs.sqlite3")
    with started(create_app(TEST_SETTINGS.model_copy(update={"request_timeout_s": 60, "job_store": store}))) as c:
        yield c


KARATE = {"model": "SU", "alpha": "3/10", "gamma": "1/5", "graph": {"family": "karate"}, "samples": 40, "seed": 7}


def test_su_over_http_is_the_library_law(roomy_client):
    r = roomy_client.post("/v1/uninformed", json=KARATE)
    assert r.status_code == 200, r.text
    lib = uninformed_json(uninformed("SU", alpha="3/10", gamma="1/5", graph=nx.karate_club_graph(), samples=40, seed=7))
    body = r.json()
    for key in ("mean", "quantiles", "worst", "best", "draws", "unique_share", "exhaustive", "budget"):
        assert body[key] == lib[key], key
    assert body["complete"] and body["method"] == "min-cut" and body["graph"]["agents"] == 34


def test_du_over_http_enumerates_a_small_ring(client):
    body = {"model": "DU", "alpha": "1/5", "budget": 2, "graph": {"family": "ring", "n": 8}}
    r = client.post("/v1/uninformed", json=body).json()
    assert r["exhaustive"] and r["draws"] == 8 and r["method"] == "resistance-trees"
    assert r["mean"]["exact"] == "5/6" and r["worst"]["profile"] == "y" * 8


@pytest.mark.parametrize(
    "body, field",
    [
        ({**KARATE, "model": "SI"}, "model"),
        ({**KARATE, "samples": 0}, "samples"),
        ({**KARATE, "confidence": "1"}, "confidence"),
        ({**KARATE, "model": "DU"}, "graph"),
        ({**KARATE, "gamma": None}, "budget"),
        ({**KARATE, "time_limit": 100}, "time_limit"),
    ],
)
def test_bad_requests_name_the_field(client, body, field):
    r = client.post("/v1/uninformed", json=body)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text


RING8 = {"alpha": "3/10", "graph": {"family": "ring", "n": 8}, "points": 9, "samples": 30, "models": ["SI", "SU", "DU"]}


def test_compare_over_http_is_the_library_comparison(roomy_client):
    from solvers import compare
    from solvers.graph.comparison_report import comparison_json

    r = roomy_client.post("/v1/compare", json={**RING8, "time_limit": 40})
    assert r.status_code == 200, r.text
    lib = comparison_json(
        compare(alpha="3/10", graph=nx.cycle_graph(8), points=9, samples=30, models=["SI", "SU", "DU"], time_limit=40)
    )
    body = r.json()
    notes = [p[m]["note"] for p in body["points"] for m in ("su", "du") if p[m]["efficiency"] is not None]
    assert all(n in ("mean of 30 draws", "the exact expectation (every placement drawn)") for n in notes), notes
    assert body["points"] == lib["points"] and body["crossings"] == lib["crossings"]
    assert [p["order"] for p in body["points"]][1:3] == ["sophistication"] * 2
    pic = roomy_client.post("/v1/compare-figure.svg", json=RING8)
    assert (
        pic.status_code == 200
        and pic.headers["content-type"].startswith("image/svg")
        and b"SI and DU cross" in pic.content
    )


@pytest.mark.parametrize(
    "body, field",
    [
        ({**RING8, "points": 101}, "points"),
        ({**RING8, "models": ["XI"]}, "models[0]"),
        ({**RING8, "gammas": ["1/2"]}, "points"),
    ],
)
def test_bad_compare_requests_name_the_field(client, body, field):
    r = client.post("/v1/compare", json=body)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text


def test_du_by_simulation_over_http_is_the_library_run(client):
    from solvers import simulate

    policy = {"kind": "random-uninformed", "y_adversaries": [0, 5], "random_count": 1}
    body = {"alpha": "1/5", "beta": 2, "steps": 20000, "replicas": 2, "seed": 3, "initial": "all-x"}
    r = client.post("/v1/simulate", json={**body, "graph": {"family": "ring", "n": 12}, "policy": policy})
    assert r.status_code == 200, r.text
    lib = simulate(
        alpha="1/5",
        beta=2,
        graph=nx.cycle_graph(12),
        policy={"y_adversaries": [0, 5], "random_adversaries": 1},
        steps=20000,
        replicas=2,
        seed=3,
        initial="all-x",
    )
    sim = r.json()["simulation"]
    assert sim["flips"] == lib.flips and sim["mean_efficiency"] == lib.mean_efficiency
