import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from app.config import Settings
from app.main import create_app

TEST_SETTINGS = Settings(
    workers=2,
    request_timeout_s=3,
    max_sim_n=5000,
    cache_size=256,
    queue_length=4,
    queue_wait_s=0.5,
    job_store=str(Path(tempfile.mkdtemp(prefix="advcoord-test-")) / "jobs.sqlite3"),
)


@contextmanager
def started(app, timeout: float = 120.0):
    """A test client of ``app`` once its solver workers are warm (they start in the background)."""
    with TestClient(app) as c:
        deadline = time.monotonic() + timeout
        while c.get("/readyz").status_code != 200:
            assert time.monotonic() < deadline, "the solver workers did not start"
            time.sleep(0.05)
        yield c


@pytest.fixture(scope="session")
def client():
    with started(create_app(TEST_SETTINGS)) as c:
        yield c
