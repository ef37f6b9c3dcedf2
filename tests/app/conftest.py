import tempfile
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from app.config import Settings
from app.main import create_app

TEST_SETTINGS = Settings(workers=2, request_timeout_s=3, max_sim_n=5000, cache_size=256, queue_length=4,
                         queue_wait_s=0.5, job_store=str(Path(tempfile.mkdtemp(prefix="advcoord-test-")) / "jobs.sqlite3"))


@pytest.fixture(scope="session")
def client():
    app = create_app(TEST_SETTINGS)
    with TestClient(app) as c:
        yield c
