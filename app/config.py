"""Service settings, read from ADVCOORD_* environment variables (pydantic-settings).

Each setting's upper bound is the library's own cap (``solvers``), so the service can
lower a limit but never promise more than the solvers allow; ``docs/limits.md`` is the one
table of every limit, its setting and its measured time.
"""

import os
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from solvers.api import MAX_CURVE_POINTS, MAX_TIME_LIMIT
from solvers.ring.finite import MAX_FINITE_N
from solvers.model import MAX_ALPHA_DENOMINATOR
from solvers.ring.simulate import MAX_SIM_N


def _package_version() -> str:
    try:
        return version("advcoord")
    except PackageNotFoundError:
        return "0.0.0"


def default_job_store() -> str:
    """$XDG_DATA_HOME/advcoord/jobs.sqlite3 (~/.local/share/advcoord/jobs.sqlite3 by default)."""
    data = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return str(Path(data) / "advcoord" / "jobs.sqlite3")


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="ADVCOORD_")

    title: str = "advcoord"
    version: str = _package_version()
    workers: int = Field(2, ge=1, le=64, description="solver worker processes per app process")
    request_timeout_s: float = Field(
        30.0,
        gt=0,
        le=MAX_TIME_LIMIT,
        description="hard limit on one solve (504 beyond); also the largest time_limit a request may ask for",
    )
    queue_length: int = Field(32, ge=0, le=10_000, description="requests that may wait for a busy worker")
    queue_wait_s: float = Field(10.0, ge=0, le=600, description="longest wait in the queue before 503")
    retry_after_s: int = Field(1, ge=1, description="Retry-After of a 503 when every worker is busy")
    max_body_bytes: int = Field(1024 * 1024, ge=1024, description="413 beyond")
    max_alpha_denominator: int = Field(MAX_ALPHA_DENOMINATOR, ge=1, le=MAX_ALPHA_DENOMINATOR)
    max_ring_n: int = Field(
        MAX_FINITE_N, ge=3, le=MAX_FINITE_N, description="finite rings of worst-case, curve, realize, figure"
    )
    max_curve_points: int = Field(MAX_CURVE_POINTS, ge=2, le=MAX_CURVE_POINTS)
    max_sim_n: int = Field(100_000, ge=3, le=MAX_SIM_N)
    max_profile_n: int = Field(20_000, ge=3, le=1_000_000, description="static validation; dynamic policies stop at 14")
    max_graph_agents: int = Field(100_000, ge=2, le=1_000_000, description="agents of a graph to validate or draw")
    max_graph_edges: int = Field(300_000, ge=1, le=5_000_000, description="edges of any graph")
    max_graph_milp_agents: int = Field(2_000, ge=2, le=100_000, description="agents of a graph worst case (MILP)")
    cache_size: int = Field(4096, ge=0, description="LRU entries of deterministic results")
    job_store: str = Field(default_factory=default_job_store, description="the SQLite file of durable jobs")
    dask_scheduler: str | None = Field(
        None, description="run jobs on this Dask scheduler (tcp://host:8786) instead of a local cluster"
    )
    dask_dashboard: str | None = Field(
        None, description="the local Dask cluster's dashboard address (:8787); none by default"
    )
    dask_workers: int = Field(2, ge=1, le=256, description="worker processes of the local Dask cluster")
    job_batch_s: float = Field(1.0, gt=0, le=60, description="estimated seconds of work per Dask task")
    job_case_time_limit_s: float = Field(
        MAX_TIME_LIMIT, gt=0, le=MAX_TIME_LIMIT, description="the longest time_limit one case of a job may ask for"
    )
    max_job_cases: int = Field(100_000, ge=1, le=1_000_000, description="cases of one job")


settings = Settings()
