"""Offline API docs (issue 9 item 5) and what a new user met (item 6)."""

import re

import pytest

from app.main import app as default_app

PROBLEM = "application/problem+json"


def test_root_is_the_web_page_and_links_the_docs(client):
    r = client.get("/", follow_redirects=False)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert "default-src 'self'" in r.headers["content-security-policy"]
    assert 'href="/docs"' in r.text and 'href="/redoc"' in r.text
    assert client.head("/").status_code == 200


@pytest.mark.parametrize("page", ["/", "/docs", "/redoc"])
def test_docs_pages_load_only_local_assets(client, page):
    html = client.get(page).text
    urls = re.findall(r'(?:src|href)="([^"]+)"', html) + re.findall(r"url: '([^']+)'", html)
    assert urls and all(u.startswith("/") for u in urls), urls
    assert "cdn" not in html.lower() and "googleapis" not in html
    for u in urls:
        r = client.get(u)
        assert r.status_code == 200 and len(r.content) > 100, u


def test_every_field_has_a_description_and_an_example():
    spec = default_app.openapi()
    missing = []
    for name, schema in spec["components"]["schemas"].items():
        for field, prop in schema.get("properties", {}).items():
            desc = prop.get("description") or any("description" in alt for alt in prop.get("anyOf", []))
            nested = (
                "$ref" in prop or any("$ref" in alt for alt in prop.get("anyOf", [])) or "$ref" in prop.get("items", {})
            )
            example = "examples" in prop or "example" in prop or any("examples" in a for a in prop.get("anyOf", []))
            if not desc or not (example or nested):
                missing.append(f"{name}.{field}")
    assert missing == []


def test_head_healthz(client):
    assert client.head("/healthz").status_code == 200 and client.head("/readyz").status_code == 200


def test_no_content_type_says_what_is_needed(client):
    r = client.post("/v1/worst-case", content=b'{"model": "SI", "alpha": "0.3", "gamma": "0.5"}')
    assert r.status_code == 415 and r.headers["content-type"].startswith(PROBLEM)
    assert r.json()["detail"] == "body: send a JSON object with the header content-type: application/json"


def test_messages_have_no_pydantic_prefix(client):
    r = client.post("/v1/worst-case", json={"model": "SI", "alpha": True, "gamma": "0.5"})
    assert r.status_code == 422 and "Value error" not in r.text
    assert r.json()["detail"].startswith("alpha: expected a rational")


@pytest.mark.parametrize(
    "policy, field",
    [
        ({"kind": "aggressive", "target": "xxyyyyyyyy", "defend": [True, False, True]}, "policy.defend"),
        ({"kind": "random-uninformed", "y_adversaries": [0], "random_count": 10}, "policy.random_count"),
        ({"kind": "static", "defend": [True]}, "policy.defend"),
        (
            {"kind": "aggressive", "target": "xxyyyyyyyy", "defend": [True, False], "y_adversaries": [3]},
            "policy.x_adversaries",
        ),
    ],
)
def test_validate_refuses_inconsistent_policies(client, policy, field):
    r = client.post("/v1/validate", json={"alpha": "1/2", "profile": "xxyyyyyyyy", "policy": policy})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text


def test_figure_refuses_unknown_parameters_and_offers_three_formats(client):
    r = client.get("/v1/figure.png", params={"alpha": "1/2", "colour": "red"})
    assert r.status_code == 422 and r.json()["detail"].startswith("colour: unknown query parameter")
    for fmt, magic, media in (
        ("png", b"\x89PNG", "image/png"),
        ("svg", b"<?xml", "image/svg+xml"),
        ("pdf", b"%PDF", "application/pdf"),
    ):
        r = client.get(
            f"/v1/figure.{fmt}", params={"alpha": "1/2", "models": "SI,DI", "n": 10, "width": 300, "height": 200}
        )
        assert r.status_code == 200 and r.content.startswith(magic) and r.headers["content-type"] == media
    assert client.get("/v1/figure.gif", params={"alpha": "1/2"}).status_code == 422


def test_lowercase_model_is_refused_as_by_the_cli(client):
    r = client.post("/v1/worst-case", json={"model": "si", "alpha": "0.3", "gamma": "0.5"})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "model"


def test_curve_takes_points_like_the_cli(client):
    r = client.post("/v1/curve", json={"model": "SI", "alpha": "1/2", "points": 3})
    assert [p["gamma"]["exact"] for p in r.json()["points"]] == ["0", "1/2", "1"]
    assert [p["efficiency"]["exact"] for p in r.json()["points"]] == ["1", "2/3", "11/21"]
    both = client.post("/v1/curve", json={"model": "SI", "alpha": "1/2", "points": 3, "gammas": ["0"]})
    assert both.status_code == 422 and both.json()["errors"][0]["field"] == "gammas"


def test_worst_case_reports_counts_and_the_offensive_adversary(client):
    r = client.post(
        "/v1/worst-case", json={"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 30, "ties": "strict"}
    ).json()
    pats = r["patterns"]
    assert sum(p["adversaries"] * p["repetitions"] for p in pats) + r["offensive_adversaries"] == r["adversaries_used"]
    assert r["adversaries_per_agent"]["exact"] == f"{r['adversaries_used']}/30" or r["adversaries_used"] % 30 == 0
    at = client.post(
        "/v1/realize", json={"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 30, "ties": "strict"}
    ).json()
    laid = "".join("x" * p["lx"] + "y" * p["ly"] for p in pats for _ in range(p["repetitions"]))
    assert at["profile"] == laid  # realize lays out the patterns worst-case shows, in its order


def test_not_proven_is_named_in_the_body(client):
    r = client.post(
        "/v1/worst-case",
        json={"model": "SI", "alpha": "1234/9999", "gamma": "5/9", "method": "milp", "time_limit": 1e-6},
    ).json()
    assert r["proven"] is False and r["certificate"]["status"] == "time_limit" and r["note"].startswith("NOT PROVEN")
    auto = client.post(
        "/v1/worst-case", json={"model": "SI", "alpha": "1234/9999", "gamma": "5/9", "time_limit": 1e-6}
    ).json()
    assert auto["proven"] and auto["method"] == "exact" and "answered by the exact method" in auto["note"]
