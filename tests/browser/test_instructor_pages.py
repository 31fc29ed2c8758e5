"""A real chromium (Debian's, headless) on the instructor's pages and the API docs, with
every request to another host aborted: login, upload, live progress, table, charts,
similar pairs and their diff, /docs and /redoc."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import pytest

from tests.utils.web import TOKEN  # the live server's

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SIMILAR = ROOT / "tests" / "app" / "similar"
LOCAL_HOSTS = {"127.0.0.1", "localhost", "[::1]"}


def offline_context(browser: Any, blocked: list[str]) -> Any:
    """A browser context that aborts (and notes) every request to a host not on this machine."""
    context = browser.new_context(locale="en-US", viewport={"width": 1200, "height": 900})

    def route(request_route: Any) -> None:
        url = request_route.request.url
        host = urlsplit(url).hostname or ""
        if url.startswith(("data:", "blob:")) or host in LOCAL_HOSTS or f"[{host}]" in LOCAL_HOSTS:
            request_route.continue_()
        else:
            blocked.append(url)
            request_route.abort()

    context.route("**/*", route)
    return context


def test_instructor_logs_in_uploads_follows_and_reads_a_batch(
    chromium: Any, server: Any, tmp_path: Path
) -> None:
    blocked: list[str] = []
    context = offline_context(chromium, blocked)
    page = context.new_page()

    # login: the pages send us to the form; a wrong token is said so
    page.goto(server.url + "/instructor/batches?lang=en")
    assert "/instructor/login" in page.url
    page.fill("#token-input", "not the token")
    page.click("#login-button")
    page.wait_for_selector("#login-error")
    page.fill("#token-input", TOKEN)
    page.click("#login-button")
    page.wait_for_url("**/instructor/batches?lang=en")
    assert page.locator("#no-batches").is_visible()
    cookie = next(c for c in context.cookies() if c["name"] == "grader_instructor")
    assert cookie["httpOnly"] and cookie["sameSite"] == "Strict"
    assert page.evaluate("document.cookie").find("grader_instructor") < 0  # not readable by scripts

    # upload four files from the page: on to the batch's page
    files = [SIMILAR / "polynomial.vert", SIMILAR / "polynomial-renamed.vert",
             SIMILAR / "matrix-form.vert", EXAMPLES / "wrong-xor.vert"]  # fmt: skip
    page.set_input_files("#batch-files", [str(f) for f in files])
    page.click("#batch-submit")
    page.wait_for_url("**/instructor/batches/*")
    page.wait_for_function("() => document.getElementById('count-done').textContent === '4'", timeout=60000)
    page.wait_for_function("() => document.getElementById('progress-status').textContent === 'Done'")
    assert page.locator("#progress-bar").evaluate("b => b.value") == 4
    body = page.locator("#results-body tr")
    page.wait_for_function(
        "() => document.querySelectorAll('#results-body tr[data-verdict=pending]').length === 0",
        timeout=30000,
    )
    assert body.count() == 4
    assert page.locator("#count-passed").inner_text() == "3"

    # live progress: regrade, and the page follows it over server-sent events without reloading
    page.evaluate(
        """() => {
          window.notReloaded = true; window.seen = [];
          const node = document.getElementById('count-done');
          new MutationObserver(() => window.seen.push(node.textContent))
            .observe(node, {childList: true, characterData: true, subtree: true});
        }"""
    )
    # a finished batch: regrade asks first, and a "no" leaves it as it is
    asked: list[str] = []
    page.once("dialog", lambda dialog: (asked.append(dialog.message), dialog.dismiss()))
    page.click("#regrade-button")
    page.wait_for_function("() => true")
    assert asked and "finished batch" in asked[0]
    assert page.locator("#count-done").inner_text() == "4" and page.evaluate("window.seen.length") == 0
    page.once("dialog", lambda dialog: dialog.accept())
    page.click("#regrade-button")
    page.wait_for_function("() => window.seen.includes('0') && window.seen[window.seen.length - 1] === '4'",
                           timeout=60000)  # fmt: skip
    page.wait_for_function("() => document.getElementById('progress-status').textContent === 'Done'")
    assert page.evaluate("window.notReloaded") is True
    # "Done" comes with the last count; the table's last refresh may still be on its way
    # (rows of the regrade still pending sort before a score of 0)
    page.wait_for_function(
        "() => document.querySelectorAll('#results-body tr').length === 4 &&"
        " document.querySelectorAll('#results-body tr[data-verdict=pending]').length === 0",
        timeout=30000,
    )

    # the table: sort by score, filter by text and by verdict
    page.click("#results th[data-key='2']")
    assert page.locator("#results-body tr").first.locator("td").nth(1).inner_text() == "wrong-xor.vert"
    first_row = page.locator("#results-body tr").first.inner_text()
    assert "Does not compile" in first_row and "compile_error" not in first_row  # named, not coded
    page.click("#results th[data-key='2']")
    assert page.locator("#results-body tr").first.locator("td").nth(2).inner_text() == "100"
    page.fill("#table-filter", "matrix")
    assert page.locator("#results-body tr:not([hidden])").count() == 1
    page.fill("#table-filter", "")
    page.select_option("#verdict-filter", "failed")
    visible = page.locator("#results-body tr:not([hidden])")
    assert visible.count() == 1 and "wrong-xor.vert" in visible.inner_text()
    page.select_option("#verdict-filter", "")

    # the charts: server-drawn SVG, loaded and painted (the bars in their colours)
    for chart, colour in (("#scores-chart", (0x13, 0x73, 0x33)), ("#codes-chart", (0x1F, 0x5F, 0x99))):
        page.wait_for_function(
            f"() => {{ const i = document.querySelector('{chart}'); "
            "return i.complete && i.naturalWidth > 0; }"
        )
        painted = page.evaluate(
            """([selector, rgb]) => {
              const image = document.querySelector(selector);
              const canvas = document.createElement('canvas');
              canvas.width = image.naturalWidth; canvas.height = image.naturalHeight;
              const context = canvas.getContext('2d');
              context.drawImage(image, 0, 0);
              const data = context.getImageData(0, 0, canvas.width, canvas.height).data;
              let count = 0;
              for (let k = 0; k < data.length; k += 4) {
                const off = Math.abs(data[k] - rgb[0]) + Math.abs(data[k + 1] - rgb[1])
                  + Math.abs(data[k + 2] - rgb[2]);
                if (off < 30) count++;
              }
              return count;
            }""",
            [chart, list(colour)],
        )
        assert painted > 200, chart  # pixels of the bars' colour

    # similar pairs: the renamed copy, not the matrix form; the diff opens under the pair
    page.reload()
    page.wait_for_selector("#similar tr.pair")
    pairs = page.locator("#similar tr.pair")
    assert pairs.count() == 1
    text = pairs.inner_text()
    assert "polynomial.vert" in text and "polynomial-renamed.vert" in text and "matrix" not in text
    assert float(pairs.locator(".similarity").inner_text()) >= 0.9
    pairs.locator(".diff-button").click()
    page.wait_for_selector("#similar .diff table.diff")
    assert page.locator("#similar .diff table.diff tbody tr").count() > 20
    page.screenshot(path=str(tmp_path / "batch-page.png"), full_page=True)
    if os.environ.get("GRADER_SCREENSHOT_INSTRUCTOR"):
        page.screenshot(path=os.environ["GRADER_SCREENSHOT_INSTRUCTOR"], full_page=True)

    # the list shows the batch, done
    page.goto(server.url + "/instructor/batches")
    row = page.locator("#batch-list tbody tr")
    assert row.count() == 1 and row.get_attribute("data-status") == "done"

    # logout: the pages need the login again
    page.click("#logout-button")
    page.wait_for_url("**/instructor/login")
    page.goto(server.url + "/instructor/batches")
    assert "/instructor/login" in page.url
    assert blocked == []
    context.close()


def test_api_docs_render_with_no_outside_host(chromium: Any, server: Any, tmp_path: Path) -> None:
    blocked: list[str] = []
    context = offline_context(chromium, blocked)
    page = context.new_page()
    page.goto(server.url + "/")
    page.click("#docs-link")
    page.wait_for_url("**/docs")
    page.wait_for_selector(".swagger-ui .opblock", timeout=30000)
    assert page.locator(".swagger-ui .opblock").count() >= 20
    assert "ggsample10 shader grader" in page.locator(".swagger-ui .title").inner_text()
    # an operation opened shows the real error shape
    page.locator(".opblock-summary-path", has_text="/api/batches/{batch_id}/similar").first.click()
    page.wait_for_selector(".responses-table")
    assert "401" in page.locator(".responses-table").first.inner_text()
    page.screenshot(path=str(tmp_path / "docs.png"))
    assert blocked == []

    page.goto(server.url + "/redoc")
    page.wait_for_selector("h1", timeout=30000)
    page.wait_for_function("() => document.body.innerText.includes('/api/batches/{batch_id}/similar')")
    assert "ggsample10 shader grader" in page.locator("h1").first.inner_text()
    # ReDoc's bundle hard-codes one decorative image, its maker's logo beside "API docs by
    # Redocly", and drops it when it does not load; nothing else may leave the machine.
    assert set(blocked) <= {"https://cdn.redoc.ly/redoc/logo-mini.svg"}
    page.wait_for_function("() => !document.querySelector('img[alt=\"redocly logo\"]')")
    context.close()
