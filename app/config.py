"""Service settings, read from ADVCOORD_* environment variables."""

from pydantic_settings import BaseSettings, SettingsConfigDict


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="ADVCOORD_")

    title: str = "advcoord"
    version: str = "0.1.0"


settings = Settings()
