"""Pure-ASGI request body limit: 413 problem+json past ``max_bytes`` (declared or streamed)."""

from __future__ import annotations

import json

from starlette.exceptions import HTTPException

from .errors import PROBLEM

__all__ = ["BodySizeLimit"]


class BodySizeLimit:
    def __init__(self, app, max_bytes: int):
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > self.max_bytes:
            return await self._reject(send)
        seen = 0

        async def counting_receive():
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.max_bytes:  # a streamed body: the route's body read raises
                    raise HTTPException(413, f"body: at most {self.max_bytes} bytes are accepted")
            return message

        await self.app(scope, counting_receive, send)

    async def _reject(self, send):
        body = json.dumps(
            {
                "type": "about:blank",
                "title": "Request body too large",
                "status": 413,
                "detail": f"body: at most {self.max_bytes} bytes are accepted",
            }
        ).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [(b"content-type", PROBLEM.encode()), (b"content-length", str(len(body)).encode())],
            }
        )
        await send({"type": "http.response.body", "body": body})
