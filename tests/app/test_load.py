"""Load (issue 9 item 3): a bounded queue before 503, and identical in-flight requests
merged into one solve."""

import threading

import pytest

from app.config import Settings
from app.main import create_app

from .conftest import started


@pytest.fixture(scope="module")
def queued():
    app = create_app(Settings(workers=2, request_timeout_s=30, queue_length=32, queue_wait_s=30, cache_size=0))
    with started(app) as c:
        yield c


def _concurrently(client, bodies, path="/v1/worst-case"):
    results = [None] * len(bodies)

    def post(i):
        results[i] = client.post(path, json=bodies[i])

    threads = [threading.Thread(target=post, args=(i,)) for i in range(len(bodies))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def test_twenty_distinct_requests_on_two_workers_all_succeed(queued):
    bodies = [{"model": "DI", "alpha": f"{i}/{i + 17}", "gamma": "3/5", "n": 400 + i} for i in range(1, 21)]
    results = _concurrently(queued, bodies)
    assert [r.status_code for r in results] == [200] * 20
    assert [r.json()["n"] for r in results] == [400 + i for i in range(1, 21)]


def test_twenty_identical_uncached_requests_cost_one_solve(queued):
    pool = queued.app.state.pool
    before = pool.solves
    body = {"model": "DI", "alpha": "499989/999983", "points": 11}  # about a second of work
    results = _concurrently(queued, [body] * 20, "/v1/curve")
    assert [r.status_code for r in results] == [200] * 20
    assert all(r.json() == results[0].json() for r in results)
    assert pool.solves - before == 1


def test_a_full_queue_is_refused_at_once():
    app = create_app(Settings(workers=1, request_timeout_s=30, queue_length=0, cache_size=0))
    with started(app) as c:
        slow = {"model": "DI", "alpha": "499987/999983", "points": 11}
        fast = {"model": "SI", "alpha": "1/3", "gamma": "1/2"}
        results = [None, None]

        def first():
            results[0] = c.post("/v1/curve", json=slow)

        t = threading.Thread(target=first)
        t.start()
        while app.state.pool.solves == 0:
            pass
        results[1] = c.post("/v1/worst-case", json=fast)
        t.join()
    assert results[0].status_code == 200
    assert results[1].status_code == 503 and "0 requests are waiting (at most 0)" in results[1].json()["detail"]
