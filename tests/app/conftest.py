import pytest
from fastapi.testclient import TestClient

from app.config import Settings
from app.main import create_app

TEST_SETTINGS = Settings(workers=2, request_timeout_s=3, max_sim_work=10**9, max_sim_n=5000, cache_size=256)


@pytest.fixture(scope="session")
def client():
    app = create_app(TEST_SETTINGS)
    with TestClient(app) as c:
        yield c
