"""RFC 9457 problem details for every error the service returns.

Domain errors of :mod:`solvers` (``InvalidInput``) become 422 with the offending field;
request validation 422 lists every field; 404/405/413/503/504/500 are problem+json too.
"""

from __future__ import annotations

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from solvers import InvalidInput

__all__ = ["PROBLEM", "ServiceBusy", "SolveTimeout", "problem", "install_error_handlers", "PROBLEM_RESPONSES"]

PROBLEM = "application/problem+json"


class ServiceBusy(Exception):
    """Every solver worker is busy (503)."""


class SolveTimeout(Exception):
    """A solve ran past the request time limit and was killed (504)."""


def problem(status: int, title: str, detail: str, *, headers: dict | None = None, **extra) -> JSONResponse:
    body = {"type": "about:blank", "title": title, "status": status, "detail": detail, **extra}
    return JSONResponse(body, status_code=status, media_type=PROBLEM, headers=headers)


def _field_path(error: dict) -> str:
    if error.get("type") == "json_invalid":
        return "body"
    parts = [str(p) for p in error["loc"] if p not in ("body", "query", "path")]
    return ".".join(parts) or "body"


async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
    errors = [{"field": _field_path(e), "message": e["msg"]} for e in exc.errors()]
    first = errors[0] if errors else {"field": "body", "message": "invalid request"}
    return problem(422, "Invalid request", f"{first['field']}: {first['message']}", errors=errors)


async def _invalid_input(request: Request, exc: InvalidInput) -> JSONResponse:
    return problem(422, "Invalid request", str(exc), errors=[{"field": exc.field, "message": exc.reason}])


async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    titles = {400: "Malformed request", 404: "Not found", 405: "Method not allowed", 413: "Request body too large"}
    return problem(exc.status_code, titles.get(exc.status_code, "HTTP error"), str(exc.detail),
                   headers=getattr(exc, "headers", None))


async def _busy(request: Request, exc: ServiceBusy) -> JSONResponse:
    from .config import settings

    return problem(503, "Service busy", str(exc), headers={"Retry-After": str(settings.retry_after_s)})


async def _timeout(request: Request, exc: SolveTimeout) -> JSONResponse:
    return problem(504, "Solve timed out", str(exc))


async def _unexpected(request: Request, exc: Exception) -> JSONResponse:
    return problem(500, "Internal error", f"{type(exc).__name__}: the solver failed unexpectedly")


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, _validation)
    app.add_exception_handler(InvalidInput, _invalid_input)
    app.add_exception_handler(StarletteHTTPException, _http)
    app.add_exception_handler(ServiceBusy, _busy)
    app.add_exception_handler(SolveTimeout, _timeout)
    app.add_exception_handler(Exception, _unexpected)


_PROBLEM_SCHEMA = {"content": {PROBLEM: {"schema": {"$ref": "#/components/schemas/Problem"}}}}
PROBLEM_RESPONSES = {
    400: {"description": "The body could not be read (not UTF-8 JSON)", **_PROBLEM_SCHEMA},
    413: {"description": "Request body too large", **_PROBLEM_SCHEMA},
    422: {"description": "Invalid input; `errors[].field` names the field", **_PROBLEM_SCHEMA},
    503: {"description": "Every worker is busy; retry after `Retry-After` seconds", **_PROBLEM_SCHEMA,
          "headers": {"Retry-After": {"schema": {"type": "integer"}}}},
    504: {"description": "The solve ran past the time limit and was stopped", **_PROBLEM_SCHEMA},
}
