"""The browser tests use the web tests' helpers: a live uvicorn server."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "app"))

from apphelpers import live_server_factory

__all__ = ["live_server_factory"]
