"""The pages work under their Content-Security-Policy, and no other site can frame them.

A violation (a blocked inline script or style, an image from elsewhere) is recorded by
the browser's `securitypolicyviolation` event and its console; both must stay empty
while a student uploads a wrong and a right shader and looks at the results.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

pytestmark = pytest.mark.browser

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
RECORD_VIOLATIONS = """
window.__violations = [];
document.addEventListener('securitypolicyviolation', e => window.__violations.push(
  e.violatedDirective + ' ' + e.blockedURI + ' ' + (e.sourceFile || '') + ':' + e.lineNumber));
"""


def _violations(page: Any, console: list[str]) -> list[str]:
    found: list[str] = page.evaluate("window.__violations || []")
    return found + [text for text in console if "Content Security Policy" in text]


def test_pages_run_under_the_policy_without_violations(chromium: Any, server: Any) -> None:
    context = chromium.new_context(locale="en-US", viewport={"width": 1100, "height": 900})
    context.add_init_script(RECORD_VIOLATIONS)
    page = context.new_page()
    console: list[str] = []
    page.on("console", lambda message: console.append(message.text))

    first = page.goto(server.url + "/?lang=en")
    policy = first.headers["content-security-policy"]
    assert "frame-ancestors 'none'" in policy and "'unsafe-inline'" not in policy
    assert first.headers["x-content-type-options"] == "nosniff"
    assert _violations(page, console) == []

    for example, verdict in (("wrong-xor.vert", "error"), ("ggsample10.vert", "passed")):
        page.goto(server.url + "/")
        page.set_input_files("#file-input", str(EXAMPLES / example))
        page.click("#submit-button")
        page.wait_for_url("**/s/*")  # upload.js ran: without it the form would post to /api/submissions
        page.wait_for_selector(f"[data-verdict='{verdict}']", timeout=60000)
        assert page.locator("#source .line").count() > 10  # the graded part of the page is there
        page.wait_for_load_state("networkidle")  # its images and the animation requested too
        assert _violations(page, console) == [], example
    # the stylesheet (a file of ours) applied: a policy that blocked it would leave no rules
    assert page.evaluate("document.styleSheets[0].cssRules.length") > 10
    assert _violations(page, console) == []
    context.close()


def test_another_site_cannot_frame_the_pages(chromium: Any, server: Any) -> None:
    page = chromium.new_page()
    page.set_content(f'<iframe id="f" src="{server.url}/" width="600" height="400"></iframe>')
    page.wait_for_function("() => window.frames.length === 1")
    child = next(f for f in page.frames if f != page.main_frame)
    child.wait_for_load_state()
    print("CHILD", child.url)
    # a framed page would show the upload form; a refused one is the browser's error page
    assert child.url.startswith("chrome-error:")
    assert page.frame_locator("#f").locator("#upload-form").count() == 0
    page.close()


@pytest.mark.parametrize("width", [390, 1366])
def test_no_stylesheet_blocks_the_first_paint_and_the_source_is_coloured(
    chromium: Any, server: Any, width: int
) -> None:
    """Lighthouse's render-blocking resources, as chromium itself reports them
    (PerformanceResourceTiming.renderBlockingStatus): none on the student's pages, and the
    source's colours still apply once result.js switches their sheet on."""
    from tests.utils.web import HTTP

    sent = HTTP.post(
        f"{server.url}/api/submissions?wait=true",
        files={"file": ("a.vert", (EXAMPLES / "wrong-cosine.vert").read_bytes())},
        timeout=120.0,
    ).json()
    context = chromium.new_context(viewport={"width": width, "height": 900})
    context.add_init_script(RECORD_VIOLATIONS)
    page = context.new_page()
    for path in ("/?lang=ja", f"/s/{sent['id']}?lang=en", "/no/such/page", "/instructor/login"):
        page.goto(server.url + path)
        page.wait_for_load_state("load")
        blocking = page.evaluate(
            "() => performance.getEntriesByType('resource')"
            ".filter((e) => e.renderBlockingStatus === 'blocking').map((e) => e.name)"
        )
        assert blocking == [], (path, blocking)
        assert page.evaluate("getComputedStyle(document.querySelector('.skip-link')).position") == "absolute"
        assert page.evaluate("window.__violations") == [], path
    page.goto(f"{server.url}/s/{sent['id']}?lang=en")
    page.wait_for_function("() => document.getElementById('highlight-css').sheet?.media.mediaText === 'all'")
    keyword = page.locator("#source .code .k").first  # pygments' keyword colour, #007020
    assert keyword.evaluate("(e) => getComputedStyle(e).color") == "rgb(0, 112, 32)"
    context.close()
