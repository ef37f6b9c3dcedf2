"""The defender's endpoints (issue 11): /v1/protect, /v1/protection-curve, the figure."""

import pytest

RING12 = {"alpha": "1/2", "budget": 5, "graph": {"family": "ring", "n": 12}}


def test_protect(client):
    r = client.post("/v1/protect", json={**RING12, "protect": 3})
    body = r.json()
    assert r.status_code == 200, r.text
    assert body["efficiency"]["exact"] == "1" and body["unprotected"]["exact"] == "13/18" and body["proven"]
    assert len(body["protected"]) == 3 and body["rounds"] and body["attack"]["efficiency"]["exact"] == "1"
    pic = client.post(
        "/v1/attack-figure.svg",
        json={"graph": RING12["graph"], "profile": body["attack"]["profile"], "protected": body["protected"]},
    )
    assert pic.status_code == 200 and b"protected agent" in pic.content


def test_protection_curve_and_figure(client):
    r = client.post("/v1/protection-curve", json={**RING12, "max_protect": 3}).json()
    assert [s["efficiency"]["exact"] for s in r["steps"]] == ["13/18", "13/18", "13/18", "1"]
    assert r["csv"].splitlines()[4].startswith("3,1,")
    pic = client.post("/v1/protection-figure.svg", json={**RING12, "max_protect": 3})
    assert pic.status_code == 200 and pic.headers["content-type"].startswith("image/svg")


def test_time_limit_gives_bounds_not_an_error(client):
    r = client.post(
        "/v1/protect",
        json={"alpha": "1/2", "budget": 18, "graph": {"family": "ring", "n": 30}, "protect": 5, "time_limit": 0.1},
    ).json()
    assert r["proven"] is False and r["status"] == "time_limit" and "NOT PROVEN" in r["note"]


@pytest.mark.parametrize(
    "body, field",
    [
        ({**RING12, "protect": 13}, "protect"),
        ({**RING12, "protect": -1}, "protect"),
        ({**RING12, "gamma": "1/2"}, "budget"),
        ({"alpha": "1/2", "budget": 2, "protect": 1}, "graph"),
        ({**RING12, "time_limit": 100}, "time_limit"),
        ({**RING12, "graph": {"family": "ring", "n": 10**6}}, "graph"),
    ],
)
def test_bad_requests_name_the_field(client, body, field):
    r = client.post("/v1/protect", json=body)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text
