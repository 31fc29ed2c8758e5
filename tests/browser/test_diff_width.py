"""The instructor's side-by-side diff fits a 768 px wide window (issue 24 item 2): fixed
columns, long lines wrapped, no horizontal scroll, in a real chromium."""

from __future__ import annotations

from typing import Any

import httpx
import pytest

from tests.utils.heavy import near_copies
from tests.utils.web import AUTH, TOKEN, wait_batch

pytestmark = pytest.mark.browser
NARROW = {"width": 768, "height": 900}


def test_the_diff_of_near_copies_fits_a_768_px_window(chromium: Any, server: Any) -> None:
    a, b = near_copies(300)
    long_line = "  float far = " + " + ".join(f"weights[{k}] * samples[{k}]" for k in range(40)) + ";"
    pair = (("a.vert", a), ("b.vert", b))
    files = [("files", (name, "\n".join([long_line, *lines]))) for name, lines in pair]
    with httpx.Client(base_url=server.url, timeout=120) as http:
        made = http.post("/api/batches", files=files, headers=AUTH)
        assert made.status_code == 202, made.text
        batch_id = made.json()["id"]
        wait_batch(http, batch_id)
    context = chromium.new_context(locale="en-US", viewport=NARROW)
    page = context.new_page()
    page.goto(f"{server.url}/instructor/login?lang=en")
    page.fill("#token-input", TOKEN)
    page.click("#login-button")
    page.wait_for_url("**/instructor/batches**")
    page.goto(f"{server.url}/instructor/batches/{batch_id}?lang=en")
    page.wait_for_selector("#similar tr.pair")
    page.locator("#similar .diff-button").first.click()
    page.wait_for_selector("#similar .diff table.diff")
    assert page.locator("#similar .diff table.diff tbody tr").count() == len(b) + 1
    assert page.evaluate("document.documentElement.scrollWidth") <= NARROW["width"]
    table = page.locator("#similar .diff table.diff").bounding_box()
    assert table is not None and table["x"] >= 0 and table["x"] + table["width"] <= NARROW["width"]
    first = page.locator("#similar .diff tbody tr").first.bounding_box()
    assert first is not None and first["height"] > 40  # the long line wraps instead of widening the table
    context.close()
