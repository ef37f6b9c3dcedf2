"""RFC 9457 problem details for every error the service returns.

Domain errors of :mod:`solvers` (``InvalidInput``) become 422 with the offending field;
request validation 422 lists every field; 404/405/413/503/504/500 are problem+json too.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, cast

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import HTTPExceptionHandler

from solvers import InvalidInput

__all__ = [
    "PROBLEM",
    "ServiceBusy",
    "SolveTimeout",
    "problem",
    "field_path",
    "field_message",
    "install_error_handlers",
    "PROBLEM_RESPONSES",
    "picture_response",
]

PROBLEM = "application/problem+json"


class ServiceBusy(Exception):
    """Every solver worker is busy (503)."""


class SolveTimeout(Exception):
    """A solve ran past the request time limit and was killed (504)."""


def problem(status: int, title: str, detail: str, *, headers: dict | None = None, **extra) -> JSONResponse:
    body = {"type": "about:blank", "title": title, "status": status, "detail": detail, **extra}
    return JSONResponse(body, status_code=status, media_type=PROBLEM, headers=headers)


def field_path(error: Mapping[str, Any]) -> str:
    path = ""
    for part in error["loc"]:
        if part in ("body", "query", "path"):
            continue
        path += f"[{part}]" if isinstance(part, int) else (f".{part}" if path else str(part))
    return path or "body"


def field_message(error: Mapping[str, Any]) -> str:
    msg = error["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        msg = msg.removeprefix(prefix)
    return msg


async def _json_position(request: Request, error: dict) -> str:
    """'line L, column C (character P): reason' of a JSON decode error."""
    pos = error["loc"][1] if len(error["loc"]) > 1 and isinstance(error["loc"][1], int) else 0
    body = (await request.body()).decode("utf-8", "replace")
    line = body.count("\n", 0, pos) + 1
    column = pos - (body.rfind("\n", 0, pos) + 1) + 1
    reason = (error.get("ctx") or {}).get("error", "invalid JSON")
    return f"body: invalid JSON at line {line}, column {column} (character {pos}): {reason}"


def _is_json(request: Request) -> bool:
    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    return kind == "application/json" or kind.endswith("+json")


async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
    raw = list(exc.errors())
    if raw and raw[0].get("type") == "json_invalid":
        detail = await _json_position(request, raw[0])
        return problem(400, "Malformed request", detail, errors=[{"field": "body", "message": detail[6:]}])
    body_missing_type = any(tuple(e["loc"]) == ("body",) for e in raw)
    if request.method in ("POST", "PUT") and body_missing_type and not _is_json(request):
        detail = "body: send a JSON object with the header content-type: application/json"
        return problem(415, "Unsupported media type", detail, errors=[{"field": "body", "message": detail[6:]}])
    errors = [{"field": field_path(e), "message": field_message(e)} for e in raw]
    first = errors[0] if errors else {"field": "body", "message": "invalid request"}
    return problem(422, "Invalid request", f"{first['field']}: {first['message']}", errors=errors)


async def _invalid_input(request: Request, exc: InvalidInput) -> JSONResponse:
    return problem(422, "Invalid request", str(exc), errors=[{"field": exc.field, "message": exc.reason}])


def _allowed(request: Request) -> str:
    """Every method of every route at the request's path (Starlette names only the first
    route's when several routes share a path)."""
    from starlette.routing import Match

    methods: set[str] = set()
    for route in request.app.routes:
        if getattr(route, "methods", None) and route.matches(request.scope)[0] != Match.NONE:
            methods |= set(route.methods)
    return ", ".join(sorted(methods))


async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    titles = {
        400: "Malformed request",
        404: "Not found",
        405: "Method not allowed",
        409: "Conflict",
        413: "Request body too large",
        415: "Unsupported media type",
    }
    headers = getattr(exc, "headers", None)
    if exc.status_code == 405:
        headers = {**(headers or {}), "Allow": _allowed(request)}
    return problem(exc.status_code, titles.get(exc.status_code, "HTTP error"), str(exc.detail), headers=headers)


async def _busy(request: Request, exc: ServiceBusy) -> JSONResponse:
    retry = request.app.state.settings.retry_after_s
    return problem(503, "Service busy", str(exc), headers={"Retry-After": str(retry)})


async def _timeout(request: Request, exc: SolveTimeout) -> JSONResponse:
    return problem(504, "Solve timed out", str(exc))


async def _unexpected(request: Request, exc: Exception) -> JSONResponse:
    return problem(500, "Internal error", f"{type(exc).__name__}: the solver failed unexpectedly")


def install_error_handlers(app: FastAPI) -> None:
    # Starlette calls a handler only with its own exception class; its type asks for one that takes any Exception
    app.add_exception_handler(RequestValidationError, cast(HTTPExceptionHandler, _validation))
    app.add_exception_handler(InvalidInput, cast(HTTPExceptionHandler, _invalid_input))
    app.add_exception_handler(StarletteHTTPException, cast(HTTPExceptionHandler, _http))
    app.add_exception_handler(ServiceBusy, cast(HTTPExceptionHandler, _busy))
    app.add_exception_handler(SolveTimeout, cast(HTTPExceptionHandler, _timeout))
    app.add_exception_handler(Exception, _unexpected)


_PROBLEM_SCHEMA = {"content": {PROBLEM: {"schema": {"$ref": "#/components/schemas/Problem"}}}}
PROBLEM_RESPONSES: dict[int | str, dict[str, Any]] = {
    400: {
        "description": "The body is not valid JSON; `detail` gives the line, column and character",
        **_PROBLEM_SCHEMA,
    },
    413: {"description": "Request body too large", **_PROBLEM_SCHEMA},
    415: {"description": "The body was not sent as application/json", **_PROBLEM_SCHEMA},
    422: {
        "description": "Invalid input, or work estimated to exceed the time limit; `errors[].field` names the field",
        **_PROBLEM_SCHEMA,
    },
    503: {
        "description": "Every worker is busy; retry after `Retry-After` seconds",
        **_PROBLEM_SCHEMA,
        "headers": {"Retry-After": {"schema": {"type": "integer"}}},
    },
    504: {"description": "The solve ran past the time limit and was stopped", **_PROBLEM_SCHEMA},
}


def picture_response(description: str) -> dict:
    """The 200 response of a route that answers a picture in its path's format (png, svg, pdf)."""
    from solvers.ring.figure import FORMATS

    binary = {"schema": {"type": "string", "format": "binary"}}
    return {"content": {media: binary for media in FORMATS.values()}, "description": description}
