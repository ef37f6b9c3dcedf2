"""Builds the FastAPI application: routes, offline API docs, problem+json errors, body
limit, worker pool with its queue."""

from __future__ import annotations

import asyncio
from contextlib import asynccontextmanager
from importlib.resources import files

from fastapi import FastAPI
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html
from fastapi.openapi.utils import get_openapi
from fastapi.staticfiles import StaticFiles

from solvers.sweep.runner import SweepRunner
from solvers.sweep.store import JobStore

from .cache import ResultCache
from .config import Settings, settings
from .errors import install_error_handlers
from .middleware import BodySizeLimit
from .pool import WorkerPool
from .routes import attacks, figure, health, jobs, protect, solve, uninformed, web
from .schemas.responses import Problem

DESCRIPTION = """Exact worst cases of adversarial influence on log-linear learning in graphical
coordination games: on rings, worst-case efficiency for four adversary classes (MILP with
certificate, or exact enumeration), concrete attacks, exact stability checks and
simulation; on any graph, the informed static adversary's worst case (bilevel MILP,
min-cut validation) and the defender's answer — which agents to protect.  Long work (sweeps
of many cases, long MILPs) goes to /v1/jobs: durable jobs run on Dask, kept in SQLite.  Rationals travel as
strings "p/q" (or JSON numbers, read as the decimal they print as) and come back as
{"exact": "p/q", "value": float}.  Every error is application/problem+json (RFC 9457) whose
`detail` starts with the field's name.  The model, the results and the limits are explained
in the project's docs/ folder."""

DOCS_ASSETS = "/static/api-docs"


def _docs_routes(app: FastAPI) -> None:
    """Swagger UI at /docs and ReDoc at /redoc from files installed with the package
    (fastapi-offline ships them), so the docs work without internet."""
    assets = files("fastapi_offline") / "static"
    app.mount(DOCS_ASSETS, StaticFiles(directory=str(assets)), name="api-docs")

    @app.get("/docs", include_in_schema=False)
    def swagger():
        return get_swagger_ui_html(
            openapi_url="/openapi.json",
            title=f"{app.title} API",
            swagger_js_url=f"{DOCS_ASSETS}/swagger-ui-bundle.js",
            swagger_css_url=f"{DOCS_ASSETS}/swagger-ui.css",
            swagger_favicon_url=f"{DOCS_ASSETS}/favicon.png",
            swagger_ui_parameters={"validatorUrl": None, "defaultModelsExpandDepth": 0},
        )

    @app.get("/redoc", include_in_schema=False)
    def redoc():
        return get_redoc_html(
            openapi_url="/openapi.json",
            title=f"{app.title} API",
            redoc_js_url=f"{DOCS_ASSETS}/redoc.standalone.js",
            redoc_favicon_url=f"{DOCS_ASSETS}/favicon.png",
            with_google_fonts=False,
        )


def create_app(config: Settings = settings, *, start_workers: bool = True) -> FastAPI:
    pool = WorkerPool(
        config.workers, config.request_timeout_s, queue_length=config.queue_length, queue_wait_s=config.queue_wait_s
    )

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        app.state.store = store = JobStore(config.job_store)
        app.state.runner = runner = SweepRunner(
            store,
            scheduler=config.dask_scheduler,
            workers=config.dask_workers,
            dashboard=config.dask_dashboard,
            batch_seconds=config.job_batch_s,
        )
        if start_workers:
            pool.start_in_background()  # /healthz answers now, /readyz once a worker is warm
        runner.resume()
        yield
        await asyncio.to_thread(runner.close)
        store.close()
        pool.stop()

    app = FastAPI(
        title=config.title,
        version=config.version,
        description=DESCRIPTION,
        lifespan=lifespan,
        docs_url=None,
        redoc_url=None,
    )
    app.state.pool = pool
    app.state.cache = ResultCache(config.cache_size)
    app.state.inflight = {}
    app.state.settings = config
    for module in (health, solve, attacks, figure, protect, uninformed, jobs):
        app.include_router(module.router)
    _docs_routes(app)
    web.mount(app)
    install_error_handlers(app)
    app.add_middleware(BodySizeLimit, max_bytes=config.max_body_bytes)
    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]  # FastAPI's documented way to extend it
    return app


def _openapi(app: FastAPI) -> dict:
    if app.openapi_schema is None:
        spec = get_openapi(title=app.title, version=app.version, description=app.description, routes=app.routes)
        spec.setdefault("components", {}).setdefault("schemas", {})["Problem"] = Problem.model_json_schema(
            ref_template="#/components/schemas/{model}"
        )
        defs = spec["components"]["schemas"]["Problem"].pop("$defs", {})
        spec["components"]["schemas"].update(defs)
        for path in spec["paths"].values():
            for op in path.values():
                resp = op.get("responses", {}).get("422", {})
                resp.get("content", {}).pop("application/json", None)
        spec["components"]["schemas"].pop("HTTPValidationError", None)
        spec["components"]["schemas"].pop("ValidationError", None)
        app.openapi_schema = spec
    return app.openapi_schema


app = create_app()
