"""The HTTP service (issue 5): exact happy paths, problem+json errors, limits, time-outs."""

import struct
import threading
import time

import pytest
from openapi_spec_validator import validate

from app.export_openapi import SPEC_PATH, render
from app.main import app as default_app

PROBLEM = "application/problem+json"


def _problem(r, status, field=None):
    assert r.status_code == status, r.text
    assert r.headers["content-type"].startswith(PROBLEM)
    body = r.json()
    assert body["status"] == status and body["title"] and body["detail"]
    if field is not None:
        assert body["detail"].startswith(f"{field}: ")
        assert body["errors"][0]["field"] == field
    return body


def test_worst_case_exact_values(client):
    r = client.post("/v1/worst-case", json={"model": "SI", "alpha": "3/10", "gamma": "3/5", "cross_check": True})
    body = r.json()
    assert r.status_code == 200 and body["efficiency"] == {"exact": "43/65", "value": 43 / 65}
    assert body["certificate"]["status"] == "optimal" and body["certificate"]["cross_check"]["exact"] == "43/65"
    r = client.post("/v1/worst-case", json={"model": "DI", "alpha": 0.5, "gamma": 0.6, "n": 10, "ties": "strict"})
    assert r.json()["efficiency"]["exact"] == "17/30" and r.json()["budget"] == 6
    r = client.post("/v1/worst-case", json={"model": "SU", "alpha": "1/2", "gamma": "3/4"})
    assert r.json()["efficiency"]["exact"] == "5/6" and r.json()["method"] == "closed-form"  # Thm 2.1


def test_saturation_and_curve(client):
    r = client.get("/v1/saturation", params={"alpha": "1/2"})
    assert r.status_code == 200 and r.json()["ell_star"] == 5 and r.json()["gamma_sat_di"]["exact"] == "4/7"
    r = client.post("/v1/curve", json={"model": "SI", "alpha": "1/2", "gammas": ["0", "1/2", "1"]})
    points = r.json()["points"]
    assert [p["efficiency"]["exact"] for p in points] == ["1", "2/3", "11/21"]


def test_realize_validate_simulate_round_trip(client):
    at = client.post(
        "/v1/realize", json={"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 10, "ties": "strict"}
    ).json()
    assert at["efficiency"]["exact"] == "17/30" and at["policy"]["kind"] == "aggressive"
    assert at["placement_at_target"] == {"x_adversaries": [0, 1], "y_adversaries": [2, 9]}
    pol = {k: at["policy"][k] for k in ("kind", "target", "defend")}
    v = client.post("/v1/validate", json={"alpha": "1/2", "profile": at["profile"], "policy": pol}).json()
    assert v["target_unique"] and v["efficiency"]["exact"] == "17/30"
    s = client.post(
        "/v1/simulate",
        json={
            "alpha": "1/2",
            "n": 10,
            "steps": 100_000,
            "replicas": 4,
            "attack": {"model": "DI", "gamma": "3/5", "ties": "strict"},
        },
    ).json()
    assert abs(s["simulation"]["mean_efficiency"] - 17 / 30) < 1e-3 and s["attack"]["profile"] == at["profile"]
    s = client.post(
        "/v1/simulate", json={"alpha": "1/2", "n": 10, "steps": 1000, "policy": {"kind": "static"}, "initial": "all-x"}
    ).json()
    assert s["attack"] is None and s["simulation"]["steps"] == 1000


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_figure_is_a_png_of_the_requested_size(client):
    r = client.get("/v1/figure.png", params={"alpha": "1/2", "width": 640, "height": 400, "models": "SI,DU"})
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    assert _png_size(r.content) == (640, 400)
    _problem(client.get("/v1/figure.png", params={"alpha": "1/2", "models": "SI,XX"}), 422, "models")


@pytest.mark.parametrize(
    "body, field",
    [
        ({"model": "SI", "alpha": 1, "gamma": "0.5"}, "alpha"),
        ({"model": "SI", "alpha": "0.3", "gamma": "abc"}, "gamma"),
        ({"model": "SI", "alpha": "0.3", "gamma": "0.5", "colour": "red"}, "colour"),
        ({"model": "SI", "alpha": "0.3", "gamma": "0.5", "n": 10**9}, "n"),
        ({"model": "SI", "alpha": True, "gamma": "0.5"}, "alpha"),
        ({"model": "SI", "alpha": "0.3", "gamma": "0.5", "k": 2}, "k"),
        ({"model": "SI", "alpha": "1/1000003", "gamma": "0.5"}, "alpha"),
        ({"model": "SI", "alpha": "0.3", "gamma": "0.5", "time_limit": 100}, "time_limit"),
        ({"model": "XX", "alpha": "0.3", "gamma": "0.5"}, "model"),
    ],
)
def test_bad_worst_case_input_is_a_422_naming_the_field(client, body, field):
    _problem(client.post("/v1/worst-case", json=body), 422, field)


def test_nan_malformed_oversized_and_unknown(client):
    raw = b'{"model": "SI", "alpha": NaN, "gamma": 0.5}'
    _problem(client.post("/v1/worst-case", content=raw, headers={"content-type": "application/json"}), 422)
    bad = client.post(
        "/v1/worst-case", content=b'{\n  "model": "SI",\n  oops}', headers={"content-type": "application/json"}
    )
    body = _problem(bad, 400)
    assert body["errors"][0]["field"] == "body" and body["detail"].startswith("body: invalid JSON at line 3, column 3")
    big = b'{"model": "SI", "alpha": "0.3", "gamma": "' + b"1" * 2_000_000 + b'"}'
    _problem(client.post("/v1/worst-case", content=big, headers={"content-type": "application/json"}), 413)
    _problem(client.get("/v1/nothing"), 404)
    _problem(client.get("/v1/worst-case"), 405)


def test_simulation_limits(client):
    base = {"alpha": "1/2", "n": 10, "attack": {"model": "SI", "gamma": "3/5"}}
    _problem(client.post("/v1/simulate", json=base | {"beta": 0}), 422, "beta")
    _problem(client.post("/v1/simulate", json={"alpha": "1/2", "n": 10}), 422, "attack")
    _problem(client.post("/v1/simulate", json=base | {"n": 6000}), 422, "n")
    _problem(client.post("/v1/simulate", json=base | {"initial": "xyz"}), 422, "initial")


def test_a_simulation_projected_past_the_limit_is_a_422_with_the_estimate_not_a_504(client):
    body = {
        "alpha": "1/2",
        "beta": 0.5,
        "n": 2000,
        "steps": 10**15,
        "initial": "random",
        "policy": {"kind": "static", "y_adversaries": [1, 5, 9]},
    }
    start = time.perf_counter()
    r = client.post("/v1/simulate", json=body)
    assert time.perf_counter() - start < 3 / 2  # TEST_SETTINGS.request_timeout_s = 3
    detail = _problem(r, 422, "steps")["detail"]
    assert detail.startswith("steps: estimated ") and "over the 2 s limit" in detail


def _long_curve(client, monkeypatch, alpha="499991/999983"):
    """A request the estimate would refuse (201 MILPs at q ≈ 10^6), let through."""
    import app.routes.solve as solve_routes

    monkeypatch.setattr(solve_routes, "curve_seconds", lambda *a, **k: 0.0)
    return client.post("/v1/curve", json={"model": "DI", "alpha": alpha, "points": 201, "method": "milp"})


def test_long_curves_are_refused_up_front(client):
    # a large denominator makes the MILP slow; a small numerator keeps the exact envelope fast (about
    # 0.03 s; at 499991/999983 it takes about 3 s, the whole test limit, and flaked under load)
    r = client.post("/v1/curve", json={"model": "DI", "alpha": "1001/999983", "points": 201, "method": "milp"})
    detail = _problem(r, 422, "points")["detail"]
    assert detail.startswith("points: estimated ") and "over the 3 s limit; use method exact" in detail
    ok = client.post("/v1/curve", json={"model": "DI", "alpha": "1001/999983", "points": 201})
    assert ok.status_code == 200 and len(ok.json()["points"]) == 201


def test_over_time_is_a_504_within_limit_plus_one_second_then_service_recovers(client, monkeypatch):
    start = time.perf_counter()
    r = _long_curve(client, monkeypatch)
    elapsed = time.perf_counter() - start
    _problem(r, 504)
    assert elapsed < 3 + 1  # TEST_SETTINGS.request_timeout_s = 3
    ok = client.post("/v1/worst-case", json={"model": "DI", "alpha": "2/7", "gamma": "4/9"})
    assert ok.status_code == 200


def test_busy_workers_queue_then_give_503_while_healthz_answers(client, monkeypatch):
    _wait_for_workers(client, 2)
    alphas = ["499991/999983", "499990/999983"]  # distinct: identical requests would share one solve
    threads = [threading.Thread(target=_long_curve, args=(client, monkeypatch, a)) for a in alphas]
    for t in threads:
        t.start()
    time.sleep(0.5)
    start = time.perf_counter()
    r = client.post("/v1/worst-case", json={"model": "SI", "alpha": "2/11", "gamma": "5/13"})
    waited = time.perf_counter() - start
    body = _problem(r, 503)
    assert r.headers["retry-after"] == "1" and "within 0.5 s" in body["detail"] and waited >= 0.5
    assert client.get("/healthz").json() == {"status": "ok"}
    for t in threads:
        t.join()
    _wait_for_workers(client, 2)


def _wait_for_workers(client, count, timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        if client.get("/readyz").json().get("workers") == count:
            return
        time.sleep(0.2)
    raise AssertionError("workers did not come back")


def test_results_are_cached(client):
    body = {"model": "SI", "alpha": "5/17", "gamma": "7/19"}
    cache = client.app.state.cache
    first = client.post("/v1/worst-case", json=body).json()
    hits = cache.hits
    again = client.post("/v1/worst-case", json={**body, "gamma": "0.368421052631578947368421052631578947"}).json()
    assert cache.hits == hits  # a different gamma is a different key
    assert client.post("/v1/worst-case", json=body).json() == first and cache.hits == hits + 1
    assert again["gamma"]["exact"] != first["gamma"]["exact"]


def test_readiness(client):
    assert client.get("/readyz").json()["status"] == "ready"


def test_committed_openapi_is_current_and_valid():
    assert SPEC_PATH.read_text() == render(), "run `make openapi` and commit openapi/openapi.json"
    validate(default_app.openapi())
    ops = [op["operationId"] for path in default_app.openapi()["paths"].values() for op in path.values()]
    assert len(ops) == len(set(ops)) == 24
    for path in default_app.openapi()["paths"].values():
        for op in path.values():
            assert op["summary"] and op["summary"] != op["operationId"]
