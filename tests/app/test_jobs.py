"""Durable jobs over HTTP: equality with the synchronous endpoints, progress, cancel, errors."""

import itertools
import os
import time

import psutil
import pytest

from app.main import create_app
from solvers.sweep import without_timings

from .conftest import TEST_SETTINGS, started

FINAL = ("done", "failed", "cancelled")


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    """An app of its own, so that its Dask cluster stops with this module (an idle cluster
    still takes some CPU, which timed checks elsewhere would feel)."""
    store = tmp_path_factory.mktemp("jobs") / "jobs.sqlite3"
    with started(create_app(TEST_SETTINGS.model_copy(update={"job_store": str(store)}))) as c:
        yield c


_SYNC = {
    "worst-case": "/v1/worst-case",
    "realize": "/v1/realize",
    "simulate": "/v1/simulate",
    "validate": "/v1/validate",
    "curve": "/v1/curve",
    "uninformed": "/v1/uninformed",
}


def wait(client, job_id, timeout=240, seen=None):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/v1/jobs/{job_id}").json()
        if seen is not None:
            seen.append(job["progress"]["done"])
        if job["state"] in FINAL:
            return job
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} still {job['state']} after {timeout} s")


def all_results(client, job_id):
    page = client.get(f"/v1/jobs/{job_id}/results?limit=1000").json()
    return page["results"]


def mixed_specs():
    worst = {
        "operation": "worst-case",
        "base": {},
        "grid": {
            "model": ["SI", "DI", "SU", "DU"],
            "alpha": ["1/10", "3/10", "1/2", "7/10"],
            "gamma": ["0", "1/5", "2/5", "3/5", "4/5"],
            "n": [None, 12],
        },
    }
    realize = {
        "operation": "realize",
        "cases": [
            {"model": m, "alpha": a, "gamma": "3/5", "n": 10}
            for m, a in itertools.product(["SI", "DI", "SU", "DU"], ["1/10", "3/10", "1/2", "7/10", "0"])
        ],
    }
    simulate = {
        "operation": "simulate",
        "base": {"alpha": "1/2", "n": 20, "steps": 20000, "beta": 5, "attack": {"model": "SI", "gamma": "3/5"}},
        "grid": {"seed": [0, 1, 2, 3, 4], "attack.model": ["SI", "DI"]},
    }
    graph = {
        "operation": "worst-case",
        "cases": [
            {"model": "SI", "alpha": a, "budget": b, "graph": {"family": "florentine"}}
            for a in ("3/10", "1/2")
            for b in (1, 2, 3, 4, 6)
        ],
    }
    validate = {
        "operation": "validate",
        "cases": [
            {"alpha": "1/2", "profile": p, "policy": {"kind": "static", "y_adversaries": [2]}}
            for p in ("xxyyy", "yyyyy", "xxxxx", "xyxyx", "yyxxy")
        ],
    }
    uninformed = {
        "operation": "uninformed",
        "base": {"alpha": "3/10", "graph": {"family": "ring", "n": 10}, "samples": 20},
        "grid": {"model": ["SU", "DU"], "gamma": ["1/5", "3/5"], "seed": [0, 1]},
    }
    return [worst, realize, simulate, graph, validate, uninformed]


def test_a_sweep_of_200_mixed_cases_equals_the_cases_solved_one_by_one(client):
    jobs, seen = [], {}
    for spec in mixed_specs():
        r = client.post("/v1/jobs", json=spec)
        assert r.status_code == 202, r.text
        assert r.headers["location"] == f"/v1/jobs/{r.json()['id']}"
        jobs.append((spec, r.json()["id"]))
    total = 0
    for spec, job_id in jobs:
        seen[job_id] = []
        job = wait(client, job_id, seen=seen[job_id])
        assert job["state"] == "done" and job["progress"]["done"] == job["progress"]["total"]
        assert seen[job_id] == sorted(seen[job_id]), "progress decreased"
        results = all_results(client, job_id)
        assert [r["case"] for r in results] == list(range(job["progress"]["total"]))
        for res in results:
            sync = client.post(_SYNC[spec["operation"]], json=res["input"])
            if sync.status_code == 200:
                assert res["status"] == "ok", res["error"]
                assert without_timings(res["result"]) == without_timings(sync.json())
            else:
                assert sync.status_code == 422 and res["status"] == "error"
                assert res["error"] == sync.json()["detail"]
        total += len(results)
    assert total >= 200
    errors = [r for _, j in jobs for r in all_results(client, j) if r["status"] == "error"]
    assert errors and all(e["error"].startswith("n: finite-n worst cases are solved for SI and DI") for e in errors)


def test_results_come_as_pages_csv_and_json_lines(client):
    spec = {
        "operation": "worst-case",
        "base": {"model": "SI"},
        "grid": {"alpha": ["1/2"], "gamma": ["0", "1/5", "2/5", "3/5"]},
    }
    job_id = client.post("/v1/jobs", json=spec).json()["id"]
    job = wait(client, job_id)
    assert job["best"] == {"case": 3, "efficiency": {"exact": "47/75", "value": 47 / 75}}
    page = client.get(f"/v1/jobs/{job_id}/results?offset=1&limit=2").json()
    assert [r["case"] for r in page["results"]] == [1, 2] and page["total"] == 4
    assert page["next"] == f"/v1/jobs/{job_id}/results?offset=3&limit=2"
    csv = client.get(f"/v1/jobs/{job_id}/results?format=csv")
    assert csv.headers["content-type"].startswith("text/csv")
    header, *rows = csv.text.strip().split("\n")
    columns = header.split(",")
    last = dict(zip(columns, rows[3].split(",")))
    assert (last["gamma"], last["efficiency"], float(last["efficiency_float"])) == ("3/5", "47/75", 47 / 75)
    lines = client.get(f"/v1/jobs/{job_id}/results?format=jsonl").text.strip().split("\n")
    assert len(lines) == 4
    png = client.get(f"/v1/jobs/{job_id}/figure.png?x=gamma")
    assert png.status_code == 200 and png.content[:8] == b"\x89PNG\r\n\x1a\n"
    bad = client.get(f"/v1/jobs/{job_id}/figure.png?x=colour")
    assert bad.status_code == 422 and bad.json()["detail"].startswith("colour: no such column")
    listed = client.get("/v1/jobs").json()
    assert listed["jobs"][0]["id"] == job_id and listed["total"] >= 1


@pytest.mark.parametrize(
    "spec, detail",
    [
        (
            {
                "operation": "worst-case",
                "cases": [
                    {"model": "SI", "alpha": "1/2", "gamma": "1/5"},
                    {"model": "SI", "alpha": "3/2", "gamma": "1/5"},
                ],
            },
            "cases[1].alpha: must satisfy 0 <= alpha < 1, got 3/2",
        ),
        (
            {"operation": "worst-case", "base": {"model": "SI", "alpha": "1/2"}, "grid": {"gamma": ["1/5", "7"]}},
            "grid.gamma: ",
        ),
        (
            {"operation": "worst-case", "base": {"model": "XX", "alpha": "1/2"}, "grid": {"gamma": ["1/5"]}},
            "base.model: ",
        ),
        (
            {"operation": "realize", "cases": [{"model": "SI", "alpha": "1/2", "gamma": "1/5", "n": 10, "hue": 1}]},
            "cases[0].hue: ",
        ),
        ({"operation": "fly", "cases": [{}]}, "operation: "),
        ({"operation": "curve", "cases": [{}], "grid": {"alpha": [1]}}, "cases: give either cases, or base and grid"),
        (
            {"operation": "worst-case", "cases": [{"model": "SI", "alpha": "1/2", "gamma": "1/5", "time_limit": 601}]},
            "cases[0].time_limit: ",
        ),
    ],
)
def test_a_bad_spec_is_refused_with_422_naming_the_field(client, spec, detail):
    before = client.get("/v1/jobs").json()["total"]
    r = client.post("/v1/jobs", json=spec)
    assert r.status_code == 422 and r.headers["content-type"] == "application/problem+json"
    assert r.json()["detail"].startswith(detail), r.json()["detail"]
    assert client.get("/v1/jobs").json()["total"] == before


def test_an_unknown_job_is_404_problem_json(client):
    for method, path in (("GET", ""), ("GET", "/results"), ("DELETE", "")):
        r = client.request(method, f"/v1/jobs/0123456789abcdef{path}")
        assert r.status_code == 404 and r.headers["content-type"] == "application/problem+json"
        assert r.json()["detail"] == "id: no job 0123456789abcdef in this service's store"


def _tree_plus_edges() -> list[list[int]]:
    """bench_sparse.py's "tree 120 + 4 edges"."""
    import random

    import networkx as nx

    g = nx.random_labeled_tree(120, seed=5)
    rng = random.Random(5)
    while g.number_of_edges() < 123:
        g.add_edge(*rng.sample(range(120), 2))
    return [[int(u), int(v)] for u, v in g.edges]


def test_a_running_milp_reports_its_incumbent_and_bound_and_cancel_stops_it_within_2_seconds(client):
    runner = client.app.state.runner
    # a 120-agent tree with 4 extra edges at α = 3/10, γ = 3/5: the folded MILP does not prove
    # it in a minute (bench/RESULTS.md); a ladder would go to the frontier DP, a ring to the ring DP
    spec = {
        "operation": "worst-case",
        "cases": [
            {"model": "SI", "alpha": "3/10", "budget": 72, "time_limit": 600, "graph": {"edges": _tree_plus_edges()}}
        ],
    }
    job_id = client.post("/v1/jobs", json=spec).json()["id"]
    pid = None
    deadline = time.monotonic() + 60
    while pid is None and time.monotonic() < deadline:
        busy = [w for w, keys in runner.client.processing().items() if any(job_id in k for k in keys)]
        if busy and client.get(f"/v1/jobs/{job_id}").json()["state"] == "running":
            pid = runner.client.run(os.getpid, workers=busy)[busy[0]]
        time.sleep(0.05)
    assert pid is not None, "the MILP never started"
    live = None
    while (live is None or live["incumbent"] is None or live["bound"] is None) and time.monotonic() < deadline:
        live = client.get(f"/v1/jobs/{job_id}").json()["live"]
        time.sleep(0.1)
    # HiGHS reports as it searches: its incumbent is an attack's η (at worst the portfolio's,
    # which it starts below), its bound below it
    assert live is not None and live["case"] == 0 and live["seconds"] > 0
    assert 0 <= live["bound"] <= live["incumbent"] <= 1
    start = time.monotonic()
    r = client.delete(f"/v1/jobs/{job_id}")
    assert r.status_code == 200 and r.json()["state"] == "cancelled"
    while psutil.pid_exists(pid) and psutil.Process(pid).status() != psutil.STATUS_ZOMBIE:
        assert time.monotonic() - start < 2.0, "the worker running the MILP was not stopped within 2 s"
        time.sleep(0.02)
    time.sleep(0.5)
    job = client.get(f"/v1/jobs/{job_id}").json()
    assert job["state"] == "cancelled" and job["progress"]["done"] == 0
    again = client.delete(f"/v1/jobs/{job_id}")
    assert again.status_code == 409 and again.json()["detail"].startswith(f"id: job {job_id} has already ended")


def test_a_compare_jobs_figure_is_its_cases_comparison(client):
    """GET /v1/jobs/{id}/figure.png of a compare job draws one case as /v1/compare-figure.png
    draws the same body (the same bytes), from the stored result."""
    body = {"alpha": "3/10", "graph": {"family": "ring", "n": 8}, "points": 5, "samples": 50}
    body["models"] = ["SI", "SU", "DU"]
    spec = {"operation": "compare", "cases": [body, {**body, "alpha": "1/2"}]}
    job_id = client.post("/v1/jobs", json=spec).json()["id"]
    assert wait(client, job_id)["state"] == "done"
    for case, alpha in ((0, "3/10"), (1, "1/2")):
        png = client.get(f"/v1/jobs/{job_id}/figure.png?case={case}")
        direct = client.post("/v1/compare-figure.png", json={**body, "alpha": alpha})
        assert png.status_code == 200 and png.content[:8] == b"\x89PNG\r\n\x1a\n"
        assert png.content == direct.content
    bad = client.get(f"/v1/jobs/{job_id}/figure.png?case=2")
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "case"


def test_a_jobs_figure_needs_its_column_but_for_a_compare_job(client):
    spec = {"operation": "worst-case", "cases": [{"model": "SI", "alpha": "1/2", "gamma": "1/5", "n": 10}]}
    job_id = client.post("/v1/jobs", json=spec).json()["id"]
    wait(client, job_id)
    r = client.get(f"/v1/jobs/{job_id}/figure.png")
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "x"
