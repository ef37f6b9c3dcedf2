from fastapi.testclient import TestClient

from app.export_openapi import SPEC_PATH, render
from app.main import app

client = TestClient(app)


def test_healthz():
    r = client.get("/healthz")
    assert r.status_code == 200 and r.json() == {"status": "ok"}


def test_committed_openapi_matches_live_app():
    assert SPEC_PATH.read_text() == render(), "run `make openapi` and commit openapi/openapi.json"
