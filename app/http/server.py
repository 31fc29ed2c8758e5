"""How uvicorn serves the app: timeouts for slow clients, the trusted proxies.

uvicorn has a keep-alive timeout (an idle connection between requests is closed) but no
timeout for the request line and headers: a client that opens a connection and sends a
header byte now and then holds it for ever (3000 such clients held the service's
connections in the issue).  `header_timeout_protocol` is uvicorn's own h11 protocol with
one timer added: a request's headers must be complete within `seconds` of the
connection's opening or of the previous response, else the connection is closed.
`X-Forwarded-For` is believed only from the addresses in GRADER_TRUSTED_PROXIES, by
`TrustedProxies` inside the app (uvicorn's own proxy handling stays off), which also
marks the requests that came through such a proxy: only theirs say truly what
`X-Forwarded-Host` the client asked for (app.auth.session).
"""

from __future__ import annotations

import asyncio
from typing import Any

import h11
from uvicorn.middleware.proxy_headers import ProxyHeadersMiddleware
from uvicorn.protocols.http.h11_impl import H11Protocol

from app.auth.session import PROXIED
from app.core.config import Settings

MAX_HEADER_BYTES = 32 * 1024  # request line and headers together (h11's default is 16 KiB)


class _HeaderTimeoutH11(H11Protocol):
    header_timeout_s = 10.0

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        self._header_timer: asyncio.TimerHandle | None = None
        super().connection_made(transport)
        self._arm()

    def _arm(self) -> None:
        self._disarm()
        self._header_timer = self.loop.call_later(self.header_timeout_s, self._headers_too_slow)

    def _disarm(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def handle_events(self) -> None:
        super().handle_events()
        if self.conn.their_state is not h11.IDLE:  # a whole request line and headers arrived
            self._disarm()

    def on_response_complete(self) -> None:
        self._arm()  # first: uvicorn may go straight on to a pipelined request
        super().on_response_complete()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm()
        super().connection_lost(exc)

    def _headers_too_slow(self) -> None:
        self._header_timer = None
        if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
            self.transport.close()


def header_timeout_protocol(seconds: float) -> type[H11Protocol]:
    return type("HeaderTimeoutH11", (_HeaderTimeoutH11,), {"header_timeout_s": seconds})


def trusted_proxies(settings: Settings) -> list[str]:
    return [p.strip() for p in settings.trusted_proxies.split(",") if p.strip()]


class TrustedProxies(ProxyHeadersMiddleware):
    """uvicorn's X-Forwarded-For/-Proto handling, with the peer's trust kept in the scope."""

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] in ("http", "websocket"):
            client = scope.get("client")
            scope[PROXIED] = bool(client) and client[0] in self.trusted_hosts
        await super().__call__(scope, receive, send)


def uvicorn_options(settings: Settings) -> dict[str, Any]:
    """The keyword arguments of uvicorn.run that come from the settings."""
    return {
        "http": header_timeout_protocol(settings.header_timeout_s),
        "h11_max_incomplete_event_size": MAX_HEADER_BYTES,
        "timeout_keep_alive": settings.keep_alive_s,
        # uvicorn's default believes X-Forwarded-For from 127.0.0.1: anyone behind a local
        # proxy could then choose their address (and their rate limit).  The app's
        # TrustedProxies does it, from GRADER_TRUSTED_PROXIES only.
        "proxy_headers": False,
    }
