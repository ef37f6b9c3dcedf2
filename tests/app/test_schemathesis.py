"""Schemathesis against the live app, in-process: every check, every operation."""

import os
import tempfile
from pathlib import Path

import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.config import SchemathesisConfig

from app.config import Settings
from app.main import create_app

# Small limits keep every generated request quick: long work is refused up front with 422
# (estimates; a simulation projected past the limit stops within its first twentieth);
# they are service settings, not schema changes.
STORE = tempfile.TemporaryDirectory(prefix="advcoord-st-")  # removed with the module's cluster
APP = create_app(
    Settings(
        workers=2,
        request_timeout_s=4,
        max_sim_n=2000,
        max_curve_points=400,
        max_profile_n=2000,
        queue_length=8,
        queue_wait_s=10,
        job_store=str(Path(STORE.name) / "jobs.sqlite3"),
    )
)
CONFIG = SchemathesisConfig.from_path(str(Path(__file__).resolve().parents[2] / "schemathesis.toml"))
schema = schemathesis.openapi.from_asgi("/openapi.json", APP, config=CONFIG)


@pytest.fixture(scope="module", autouse=True)
def _stop_job_cluster():
    """Generated jobs start a Dask cluster; it stops with this module."""
    yield
    runner = getattr(APP.state, "runner", None)
    if runner is not None:
        runner.close()
    STORE.cleanup()


@pytest.fixture(scope="module", autouse=True)
def _one_worker_pool_for_the_module():
    """Each operation's test runs the app's lifespan, whose end stops the solver workers:
    they are kept for the whole module instead (one warm-up rather than one per operation)
    and stopped at its end."""
    pool = APP.state.pool
    stop = pool.stop
    pool.stop = lambda: None
    yield
    del pool.stop
    stop()


EXAMPLES = int(os.environ.get("SCHEMATHESIS_EXAMPLES", "25"))
# A comparison runs every class at every budget until its time limit (seconds each): fewer examples.
SLOW = ["compareAdversaries", "drawComparison"]


@schema.exclude(operation_id=SLOW).parametrize()
@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))
def test_api_conforms_to_its_schema(case):
    APP.state.pool.start()  # the first test's lifespan starts the workers: wait until they are warm
    case.call_and_validate()


@schema.include(operation_id=SLOW).parametrize()
@settings(max_examples=max(1, EXAMPLES // 3), deadline=None, suppress_health_check=list(HealthCheck))
def test_the_comparison_conforms_to_its_schema(case):
    APP.state.pool.start()
    case.call_and_validate()
