"""Builds the FastAPI application: routes, problem+json errors, body limit, worker pool."""

from __future__ import annotations

import asyncio
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi

from .cache import ResultCache
from .config import Settings, settings
from .errors import install_error_handlers
from .middleware import BodySizeLimit
from .pool import WorkerPool
from .routes import attacks, figure, health, solve
from .schemas.responses import Problem

DESCRIPTION = """Exact worst cases of adversarial influence on log-linear learning in graphical
coordination games on rings: worst-case efficiency (MILP with certificate, or exact
enumeration), concrete attacks, exact stability checks and simulation.  Rationals travel as
strings "p/q" (or JSON numbers, read as the decimal they print as) and come back as
{"exact": "p/q", "value": float}.  Every error is application/problem+json (RFC 9457)."""


def create_app(config: Settings = settings, *, start_workers: bool = True) -> FastAPI:
    pool = WorkerPool(config.workers, config.request_timeout_s)

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        if start_workers:
            await asyncio.to_thread(pool.start)
        yield
        pool.stop()

    app = FastAPI(title=config.title, version=config.version, description=DESCRIPTION, lifespan=lifespan)
    app.state.pool = pool
    app.state.cache = ResultCache(config.cache_size)
    app.state.settings = config
    for module in (health, solve, attacks, figure):
        app.include_router(module.router)
    install_error_handlers(app)
    app.add_middleware(BodySizeLimit, max_bytes=config.max_body_bytes)
    app.openapi = lambda: _openapi(app)
    return app


def _openapi(app: FastAPI) -> dict:
    if app.openapi_schema is None:
        spec = get_openapi(title=app.title, version=app.version, description=app.description, routes=app.routes)
        spec.setdefault("components", {}).setdefault("schemas", {})["Problem"] = Problem.model_json_schema()
        for path in spec["paths"].values():
            for op in path.values():
                resp = op.get("responses", {}).get("422", {})
                resp.get("content", {}).pop("application/json", None)
        spec["components"]["schemas"].pop("HTTPValidationError", None)
        spec["components"]["schemas"].pop("ValidationError", None)
        app.openapi_schema = spec
    return app.openapi_schema


app = create_app()
