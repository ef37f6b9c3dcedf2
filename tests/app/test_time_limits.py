"""Every time-limited route answers inside the request limit with its best result.

The service below has a 2 s request limit, far too short for these problems: each search
must stop early enough to answer (200, `proven` false when it was cut) before the worker
is killed at the limit (504).  Nothing here measures speed: the limit is the service's
setting and the problems are larger than any machine solves in it.
"""

import pytest

from app.config import Settings
from app.main import create_app

from .conftest import started

LIMIT_S = 2.0
SETTINGS = Settings(
    workers=1,
    request_timeout_s=LIMIT_S,
    cache_size=0,
    queue_length=4,
    queue_wait_s=30,
)
# sparse enough to be hard for the MILP, too cyclic for the tree DP
HARD = {"family": "erdos-renyi", "n": 120, "p": 0.04, "seed": 3}


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    store = str(tmp_path_factory.mktemp("limits") / "jobs.sqlite3")
    with started(create_app(SETTINGS.model_copy(update={"job_store": store}))) as c:
        yield c


@pytest.mark.parametrize(
    "path, body",
    [
        ("/v1/worst-case", {"model": "SI", "alpha": "3/10", "gamma": "1/5", "graph": HARD}),
        ("/v1/protect", {"alpha": "3/10", "gamma": "1/5", "graph": HARD, "protect": 3}),
        ("/v1/protection-curve", {"alpha": "3/10", "gamma": "1/5", "graph": HARD, "max_protect": 3}),
        ("/v1/simulate", {"alpha": "3/10", "graph": HARD, "attack": {"model": "SI", "gamma": "1/5"}, "steps": 10_000}),
    ],
)
def test_a_search_cut_by_the_limit_answers_with_its_best_result(client, path, body):
    r = client.post(path, json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    result = out.get("graph_attack") or out
    proven = [s["proven"] for s in result["steps"]] if "steps" in result else [result["proven"]]
    for step, ok in zip(result.get("steps", [result]), proven):
        if not ok:
            assert "NOT PROVEN" in step["note"]


@pytest.mark.parametrize("fmt", ["png", "svg", "pdf"])
def test_the_protection_figure_is_drawn_after_a_cut_search(client, fmt):
    r = client.post(
        f"/v1/protection-figure.{fmt}", json={"alpha": "3/10", "gamma": "1/5", "graph": HARD, "max_protect": 3}
    )
    assert r.status_code == 200, r.text
    assert len(r.content) > 1000


def test_a_time_limit_above_the_service_limit_is_refused_not_run(client):
    r = client.post(
        "/v1/protect", json={"alpha": "3/10", "gamma": "1/5", "graph": HARD, "protect": 3, "time_limit": 10}
    )
    assert r.status_code == 422 and "time_limit" in r.json()["detail"]
