from fastapi.testclient import TestClient

from app.main import create_app


def test_healthz_needs_no_worker():
    app = create_app(start_workers=False)
    c = TestClient(app)
    assert c.get("/healthz").json() == {"status": "ok"}
    r = c.get("/readyz")
    assert r.status_code == 503 and r.headers["content-type"].startswith("application/problem+json")
