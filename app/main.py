"""Builds the FastAPI application.  The solver endpoints arrive with the service issue."""

from fastapi import FastAPI

from .config import settings
from .routes import health


def create_app() -> FastAPI:
    application = FastAPI(title=settings.title, version=settings.version,
                          description="Exact worst cases of adversarial influence on log-linear learning.")
    application.include_router(health.router)
    return application


app = create_app()
