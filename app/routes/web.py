"""The web page at /: static files shipped in the package (app/web), no build step, no CDN.
Everything it shows comes from the public /v1 API; its Content-Security-Policy lets it talk
to this origin only."""

from __future__ import annotations

from importlib.resources import files

from fastapi import FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

__all__ = ["WEB_ASSETS", "CONTENT_SECURITY_POLICY", "mount"]

WEB_ASSETS = "/static/web"
# blob: images: the figures the page fetches from the API (POST) and shows from memory
CONTENT_SECURITY_POLICY = (
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' blob:; "
    "connect-src 'self'; font-src 'self'; object-src 'none'; base-uri 'none'; "
    "form-action 'self'; frame-ancestors 'none'"
)


def mount(app: FastAPI) -> None:
    """GET / (and HEAD) answer the page; /static/web its scripts and style."""
    folder = files("app") / "web"
    app.mount(WEB_ASSETS, StaticFiles(directory=str(folder)), name="web")

    @app.api_route("/", methods=["GET", "HEAD"], include_in_schema=False)
    def page() -> FileResponse:
        return FileResponse(
            str(folder / "index.html"),
            media_type="text/html",
            headers={"Content-Security-Policy": CONTENT_SECURITY_POLICY, "Cache-Control": "no-cache"},
        )
