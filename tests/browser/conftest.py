"""The browser tests use the web tests' helpers (a live uvicorn server) and Debian's
chromium, headless, started once for the whole package: every test opens contexts of
its own (cookies, storage and viewport apart), so one browser serves them all."""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.utils.web import LiveServer, live_server_factory

CHROMIUM = os.environ.get("GRADER_TEST_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"


@pytest.fixture(scope="package")
def chromium() -> Iterator[Any]:
    """Playwright's handle on the system's chromium.  Package scope, not session: the sync
    API's event loop must be gone before tests outside tests/browser run asyncio code."""
    if not Path(CHROMIUM).exists():
        pytest.skip(f"chromium is not installed ({CHROMIUM}); apt-get install chromium")
    playwright_api = pytest.importorskip("playwright.sync_api", reason="pip install playwright")
    with playwright_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=["--no-sandbox"])
        yield browser
        browser.close()


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    """One live uvicorn for a module whose tests only add submissions of their own (a
    module may define its own, with other settings)."""
    live = LiveServer(tmp_path_factory.mktemp("browser")).start()
    yield live
    live.stop()


__all__ = ["chromium", "live_server_factory", "server"]
