from fastapi.testclient import TestClient

from app.main import create_app


def test_healthz_needs_no_worker():
    app = create_app(start_workers=False)
    c = TestClient(app)
    assert c.get("/healthz").json() == {"status": "ok"}
    r = c.get("/readyz")
    assert r.status_code == 503 and r.headers["content-type"].startswith("application/problem+json")


def test_healthz_answers_during_the_warm_up_and_a_request_waits_for_it(monkeypatch, tmp_path):
    """The workers start in the background: liveness at once, readiness and solves after
    the warm-up (held here until the test lets it finish)."""
    import threading

    from app.config import Settings
    from app.pool import WorkerPool

    gate, adopt = threading.Event(), WorkerPool._adopt
    monkeypatch.setattr(WorkerPool, "_adopt", lambda self, w, gen: (gate.wait(120), adopt(self, w, gen)))
    app = create_app(Settings(workers=1, job_store=str(tmp_path / "jobs.sqlite3")))
    with TestClient(app) as c:
        assert c.get("/healthz").json() == {"status": "ok"}
        r = c.get("/readyz")
        assert r.status_code == 503 and "warming up" in r.json()["detail"]
        answer = {}
        query = {"model": "SI", "alpha": "3/10", "gamma": "3/5", "n": 10}
        solve = threading.Thread(target=lambda: answer.update(r=c.post("/v1/worst-case", json=query)))
        solve.start()
        solve.join(1.0)
        assert solve.is_alive() and "r" not in answer  # waiting, not refused
        gate.set()
        solve.join(120)
        assert answer["r"].status_code == 200 and answer["r"].json()["proven"]
        assert c.get("/readyz").json()["status"] == "ready"
