"""Schemathesis against the live app, in-process: every check, every operation."""

import os
from pathlib import Path

import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.config import SchemathesisConfig

from app.config import Settings
from app.main import create_app

# Small work limits keep every generated request well inside the time limit (a 504 would
# count as a server error); they are service settings, not schema changes.
APP = create_app(Settings(workers=2, request_timeout_s=30, max_sim_work=20_000, max_sim_n=2000,
                          max_curve_points=400, max_curve_points_milp=20, max_profile_n=2000))
CONFIG = SchemathesisConfig.from_path(str(Path(__file__).resolve().parents[2] / "schemathesis.toml"))
schema = schemathesis.openapi.from_asgi("/openapi.json", APP, config=CONFIG)


@schema.parametrize()
@settings(max_examples=int(os.environ.get("SCHEMATHESIS_EXAMPLES", "25")), deadline=None, suppress_health_check=list(HealthCheck))
def test_api_conforms_to_its_schema(case):
    case.call_and_validate()
