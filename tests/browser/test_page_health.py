"""What Lighthouse checks that chromium can check cheaply (issue 22; the scores themselves
come from benchmarks/bench_lighthouse.py, too slow for the suite): every page says its
language and has a title and a meta description, loads with nothing on the console (a
CSP refusal, a failed request or a script error all print there), and the batch page
does not shift while its charts and similar pairs arrive (the layout-shift entries'
sum, as Lighthouse's CLS, under 0.1)."""

from __future__ import annotations

from typing import Any

import httpx
import pytest

from tests.browser.test_accessibility import site
from tests.utils.web import AUTH, HTTP, TOKEN

pytestmark = pytest.mark.browser

# Layout shifts not caused by input, summed as Lighthouse's CLS does for a page this short.
LAYOUT_SHIFTS = """(() => {
  window.layoutShift = 0;
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) if (!entry.hadRecentInput) window.layoutShift += entry.value;
  }).observe({type: "layout-shift", buffered: true});
})();"""


def _login(page: Any, url: str) -> None:
    page.goto(f"{url}/instructor/login")
    page.fill("#token-input", TOKEN)
    page.click("#login-button")
    page.wait_for_url("**/instructor/batches*")


def _pages(site: dict[str, Any]) -> list[tuple[str, str]]:
    """(path, selector the page is ready at) for every page kind in the site."""
    batch = site["batch"]
    students = HTTP.get(f"{site['server'].url}/api/students", headers=AUTH, timeout=30).json()["students"]
    key = httpx.QueryParams({"key": students[0]["key"]})  # the named student of the site's uploads
    return [
        ("/", "#upload-form"),
        *[(f"/s/{sid}", "#verdict") for sid in site["submissions"]],
        ("/s/no-such-submission", "#not-found"),
        ("/no/such/page", "#error-page"),
        ("/instructor/login", "#token-input"),
        ("/instructor/batches", "#batch-list"),
        (f"/instructor/batches/{batch}?min=0", "#similar tr.pair"),
        ("/instructor/students", "main"),
        (f"/instructor/students/attempts?{key}", "main"),
        ("/docs", ".swagger-ui"),
    ]


@pytest.mark.parametrize("lang", ["ja", "en"])
def test_every_page_has_its_language_a_description_and_a_quiet_console(
    chromium: Any, site: dict[str, Any], lang: str
) -> None:
    url = site["server"].url
    context = chromium.new_context(viewport={"width": 390, "height": 844}, locale=f"{lang}-JP")
    page = context.new_page()
    heard: list[str] = []
    page.on(
        "console", lambda m: heard.append(f"{m.type}: {m.text}") if m.type in ("error", "warning") else None
    )
    page.on("pageerror", lambda e: heard.append(f"uncaught: {e}"))
    report: dict[str, Any] = {}
    for path, ready in _pages(site):
        if path.startswith("/instructor/batches") and "batches" not in page.url:
            _login(page, url)  # after the login page itself, which a session skips
        heard.clear()
        page.goto(f"{url}{path}{'&' if '?' in path else '?'}lang={lang}")
        page.wait_for_selector(ready)
        page.wait_for_load_state("networkidle")
        head = page.evaluate(
            """() => ({
              lang: document.documentElement.lang,
              title: document.title.trim().length > 0,
              description: (document.querySelector("meta[name=description]")?.content ?? "").length > 20,
              viewport: !!document.querySelector("meta[name=viewport]"),
            })"""
        )
        # a 404's own status line is the one console error a page may have: the browser prints it
        noise = [h for h in heard if not (path.startswith(("/s/no-such", "/no/such")) and "404" in h)]
        expected_lang = "en" if path == "/docs" else lang  # the API's docs are in English only
        if head != {"lang": expected_lang, "title": True, "description": True, "viewport": True} or noise:
            report[path] = {"head": head, "console": noise}
    context.close()
    assert report == {}, report


@pytest.mark.parametrize("width", [390, 1366])
def test_the_batch_page_does_not_shift_as_it_fills(chromium: Any, site: dict[str, Any], width: int) -> None:
    url = site["server"].url
    context = chromium.new_context(viewport={"width": width, "height": 900})
    page = context.new_page()
    _login(page, url)
    page.add_init_script(LAYOUT_SHIFTS)
    page.goto(f"{url}/instructor/batches/{site['batch']}?min=0&lang=ja")
    page.wait_for_selector("#similar tr.pair")
    page.wait_for_function(
        "() => ['scores-chart', 'codes-chart'].every((id) => document.getElementById(id).complete)"
    )
    page.wait_for_load_state("networkidle")
    shift = page.evaluate("() => window.layoutShift")
    context.close()
    assert shift < 0.1, shift


__all__ = ["site"]
