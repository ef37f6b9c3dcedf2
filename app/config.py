"""Service settings, read from ADVCOORD_* environment variables (pydantic-settings)."""

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="ADVCOORD_")

    title: str = "advcoord"
    version: str = "0.2.0"
    workers: int = Field(2, ge=1, le=64, description="solver worker processes per app process")
    request_timeout_s: float = Field(30.0, gt=0, le=600, description="hard limit on one solve; 504 beyond")
    retry_after_s: int = Field(1, ge=1, description="Retry-After of a 503 when every worker is busy")
    max_body_bytes: int = Field(1024 * 1024, ge=1024, description="413 beyond")
    max_alpha_denominator: int = Field(10_000, ge=1, le=10**6)
    max_curve_points: int = Field(10_001, ge=2, le=10_001)
    max_curve_points_milp: int = Field(201, ge=2, le=10_001)
    max_sim_n: int = Field(100_000, ge=3, le=1_000_000)
    max_sim_work: int = Field(10**9, ge=1, description="steps × replicas of one simulation")
    max_profile_n: int = Field(20_000, ge=3, description="static validation; dynamic policies stop at 14")
    cache_size: int = Field(4096, ge=0, description="LRU entries of deterministic results")


settings = Settings()
