"""Shared route plumbing: input normalization, the result cache and the worker pool."""

from __future__ import annotations

from fastapi import Request

from solvers import InvalidInput
from solvers.model import parse_alpha, parse_gamma

from .config import Settings

__all__ = ["limits", "alpha_text", "gamma_text", "run_job"]


def limits(request: Request) -> Settings:
    """The settings of the app serving ``request``."""
    return request.app.state.settings


def alpha_text(request: Request, value, field: str = "alpha") -> str:
    """α checked (also against the service's denominator limit) and written exactly."""
    try:
        a = parse_alpha(value)
    except InvalidInput as err:
        raise InvalidInput(field, err.reason) from None
    limit = limits(request).max_alpha_denominator
    if a.denominator > limit:
        raise InvalidInput(field, f"denominator at most {limit} in this service, got {a}")
    return str(a)


def gamma_text(value, field: str = "gamma") -> str:
    try:
        return str(parse_gamma(value))
    except InvalidInput as err:
        raise InvalidInput(field, err.reason) from None


async def run_job(request: Request, job: str, payload: dict, *, cacheable: bool = True, keep=lambda r: True):
    """The job's result from the cache or a worker; cached when ``keep(result)``."""
    cache = request.app.state.cache
    key = cache.key(job, payload) if cacheable else None
    if key is not None:
        hit = cache.get(key)
        if hit is not None:
            return hit
    result = await request.app.state.pool.run(job, dict(payload))
    if key is not None and keep(result):
        cache.put(key, result)
    return result
