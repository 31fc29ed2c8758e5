"""The browser tests use the web tests' helpers: a live uvicorn server."""

from __future__ import annotations

from tests.utils.web import live_server_factory

__all__ = ["live_server_factory"]
