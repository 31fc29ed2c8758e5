"""axe-core (axe-playwright-python's copy) on every page, at a phone's 390 px and a
desktop's 1366 px, in both languages (issue 22): the upload page, result pages of a
correct, a wrong-output and a compile-error submission, the unknown submission and an
unknown address, the instructor's login, batch list and batch page (similar pairs loaded,
a diff opened).  Each run must find no violation at all; a failure names the rule, its
impact and the elements."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.utils.web import AUTH, HTTP, TOKEN, LiveServer, wait_batch

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SIMILAR = ROOT / "tests" / "app" / "similar"
WIDTHS = (390, 1366)
SHADERS = ("ggsample10.vert", "wrong-cosine.vert", "wrong-xor.vert")


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Any]]:
    """A live server with three graded student submissions and a graded batch."""
    live = LiveServer(tmp_path_factory.mktemp("axe")).start()
    try:
        ids = []
        for name in SHADERS:
            sent = HTTP.post(
                f"{live.url}/api/submissions?wait=true",
                files={"file": (name, (EXAMPLES / name).read_bytes())},
                data={"student": "渡辺 太郎"},
                timeout=120.0,
            )
            assert sent.status_code in (200, 201), sent.text
            ids.append(sent.json()["id"])
        files = [
            ("files", (path.name, path.read_bytes()))
            for path in (
                SIMILAR / "polynomial.vert",
                SIMILAR / "polynomial-renamed.vert",
                EXAMPLES / SHADERS[2],
            )
        ]
        with httpx.Client(base_url=live.url, headers=AUTH, timeout=60.0) as client:
            batch = client.post("/api/batches", files=files).json()["id"]
            wait_batch(client, batch)
        yield {"server": live, "submissions": ids, "batch": batch}
    finally:
        live.stop()


def _violations(page: Any, axe: Any) -> list[str]:
    found = axe.run(page).response["violations"]
    return [f"{v['id']} ({v['impact']}): {[node['target'] for node in v['nodes'][:4]]}" for v in found]


@pytest.mark.parametrize("lang", ["ja", "en"])
@pytest.mark.parametrize("width", WIDTHS)
def test_no_page_has_an_axe_violation(chromium: Any, site: dict[str, Any], width: int, lang: str) -> None:
    axe_module = pytest.importorskip("axe_playwright_python.sync_playwright", reason="pip install .[test]")
    axe = axe_module.Axe()
    url = site["server"].url
    context = chromium.new_context(viewport={"width": width, "height": 900}, locale=f"{lang}-JP")
    page = context.new_page()
    report: dict[str, list[str]] = {}

    def check(path: str, ready: str = "main") -> None:
        page.goto(f"{url}{path}{'&' if '?' in path else '?'}lang={lang}")
        page.wait_for_selector(ready)
        page.wait_for_load_state("networkidle")
        found = _violations(page, axe)
        if found:
            report[path] = found
        assert page.locator("html").get_attribute("lang") == lang

    check("/", "#upload-form")
    for sid in site["submissions"]:
        check(f"/s/{sid}", "#verdict")
    check("/s/no-such-submission", "#not-found")
    check("/no/such/page", "#error-page")
    check("/instructor/login", "#token-input")
    page.fill("#token-input", TOKEN)
    page.click("#login-button")
    page.wait_for_url("**/instructor/batches*")
    check("/instructor/batches", "#batch-list")
    batch = site["batch"]
    check(f"/instructor/batches/{batch}?min=0", "#similar tr.pair")
    page.locator("#similar .diff-button").first.click()  # the diff, opened under its pair
    page.wait_for_selector("#similar .diff table.diff")
    found = _violations(page, axe)
    if found:
        report["batch page with a diff open"] = found
    context.close()
    assert report == {}, "\n".join(f"{path}: {lines}" for path, lines in report.items())


def test_the_keyboard_skips_to_the_verdict_and_to_the_comparison(chromium: Any, site: dict[str, Any]) -> None:
    """The first Tab stops on "skip to the verdict", the second on "skip to the comparison";
    following either lands there, past the language links and the thumbnails."""
    context = chromium.new_context(viewport={"width": 390, "height": 844})
    page = context.new_page()
    wrong = site["submissions"][1]  # a wrong output: verdict, diagnoses, pictures
    page.goto(f"{site['server'].url}/s/{wrong}?lang=en")
    page.wait_for_selector("#verdict")
    page.keyboard.press("Tab")
    focused = page.evaluate("() => [document.activeElement.textContent, document.activeElement.hash]")
    assert focused == ["Skip to the verdict", "#verdict"]
    box = page.evaluate("() => document.activeElement.getBoundingClientRect().width")
    assert box > 50  # shown when focused, not off-screen
    page.keyboard.press("Tab")
    assert page.evaluate("() => document.activeElement.hash") == "#compare-section"
    page.keyboard.press("Enter")
    page.wait_for_function("() => location.hash === '#compare-section'")
    top = page.evaluate("() => document.getElementById('compare-section').getBoundingClientRect().top")
    # scrolled to the comparison: at the top of the screen, or as near as the page's end allows
    assert page.evaluate("() => window.scrollY") > 300 and -1 <= top < 844 / 3
    page.keyboard.press("Tab")  # the next stop is inside the comparison, not a thumbnail above it
    inside = page.evaluate(
        "() => document.getElementById('compare-section').contains(document.activeElement)"
        " || document.getElementById('compare-section').compareDocumentPosition(document.activeElement)"
        " & Node.DOCUMENT_POSITION_FOLLOWING"
    )
    assert inside
    context.close()
