"""Issue 22 in Debian's chromium: the hidden sets' release message on a student's result
page before the release and the whole verdict after it (the instructor releasing from the
batch page), the upload page's history read from the server for a named student, and the
instructor's per-student view; at 390 and 1366 px, axe-core on every new page state (0
violations), the time in the reader's zone."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.utils.web import AUTH, TOKEN, LiveServer, runaway_source, wait_batch

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
CORRECT = ROOT / "examples" / "ggsample10.vert"
WIDTHS = (390, 1366)


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Any]]:
    """A live server with a graded batch of two files held until 2099-01-20 09:00 JST."""
    live = LiveServer(tmp_path_factory.mktemp("release")).start()
    try:
        files = [
            ("files", ("kadai10.vert", CORRECT.read_bytes())),
            ("files", ("mine.vert", CORRECT.read_bytes())),
        ]
        with httpx.Client(base_url=live.url, headers=AUTH, timeout=60.0) as client:
            batch = client.post("/api/batches", files=files).json()["id"]
            wait_batch(client, batch)
            rows = client.get(f"/api/batches/{batch}/results.json").json()["results"]
            held = client.put(f"/api/batches/{batch}/release", json={"release_at": "2099-01-20T09:00+09:00"})
            assert held.status_code == 200 and held.json()["released"] is False
        yield {"server": live, "batch": batch, "items": [r["submission_id"] for r in rows]}
    finally:
        live.stop()


def _axe(page: Any) -> list[str]:
    axe_module = pytest.importorskip("axe_playwright_python.sync_playwright", reason="pip install .[test]")
    found = axe_module.Axe().run(page).response["violations"]
    return [f"{v['id']} ({v['impact']}): {[n['target'] for n in v['nodes'][:4]]}" for v in found]


def _note(report: dict[str, list[str]], state: str, page: Any) -> None:
    found = _axe(page)
    if found:
        report[state] = found


def _no_sideways_scroll(page: Any) -> bool:
    return bool(page.evaluate("() => document.documentElement.scrollWidth <= window.innerWidth + 1"))


def _screenshot(page: Any, name: str, fallback: Path) -> None:
    """Into GRADER_SCREENSHOTS (docs/screenshots to refresh them), else the test's folder."""
    target = Path(os.environ.get("GRADER_SCREENSHOTS") or fallback)
    target.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(target / f"{name}.png"), full_page=False)


def _login(page: Any, url: str) -> None:
    page.goto(f"{url}/instructor/login")
    page.fill("#token-input", TOKEN)
    page.click("#login-button")
    page.wait_for_url("**/instructor/batches*")


@pytest.mark.parametrize("width", WIDTHS)
def test_the_release_message_before_and_the_verdict_after(
    chromium: Any, site: dict[str, Any], width: int, tmp_path: Path
) -> None:
    url, sid = site["server"].url, site["items"][0]
    student = chromium.new_context(viewport={"width": width, "height": 900}, timezone_id="Asia/Tokyo")
    page = student.new_page()
    report: dict[str, list[str]] = {}
    for lang, words in (("ja", "非公開セット: 採点済み。"), ("en", "Hidden sets: graded, shown after ")):
        page.goto(f"{url}/s/{sid}?lang={lang}")
        page.wait_for_selector("#release-note")
        note = page.locator("#release-note").inner_text()
        assert words in note and ("2099" in note)
        # the reader's zone (Tokyo here), written by the script from the stored moment
        assert page.locator("#release-time").get_attribute("datetime") == "2099-01-20T09:00+09:00"
        assert "9:00" in note or "09:00" in note
        assert page.locator("#verdict").get_attribute("data-verdict") == "withheld"
        assert page.locator("[data-hidden=true]").count() == 0 and page.locator("#score").count() == 0
        assert page.locator("[data-part=hidden_sets].withheld").is_visible()
        assert _no_sideways_scroll(page)
        _note(report, f"withheld {lang}", page)
        _screenshot(page, f"result-withheld-{lang}-{width}", tmp_path)
    # the instructor releases it now, from the batch page
    teacher = chromium.new_context(viewport={"width": width, "height": 900}, timezone_id="Asia/Tokyo")
    desk = teacher.new_page()
    _login(desk, url)
    desk.goto(f"{url}/instructor/batches/{site['batch']}?lang=ja")
    desk.wait_for_function("() => document.getElementById('release-state').dataset.released === 'false'")
    assert "2099" in desk.locator("#release-state").inner_text()
    assert desk.locator("#release-input").input_value() == "2099-01-20T09:00"  # Tokyo's own wall time
    _note(report, "batch page, held", desk)
    desk.click("#release-now")
    desk.wait_for_function("() => document.getElementById('release-state').dataset.released === 'true'")
    page.goto(f"{url}/s/{sid}?lang=ja")
    page.wait_for_selector("#verdict")
    assert page.locator("#verdict").get_attribute("data-verdict") == "passed"
    assert page.locator("#release-note").count() == 0 and page.locator("#score").is_visible()
    assert page.locator("[data-hidden=true]").count() > 0
    _note(report, "released", page)
    # and back to held for the other width's run
    desk.fill("#release-input", "2099-01-20T09:00")
    desk.click("#release-save")
    desk.wait_for_function("() => document.getElementById('release-state').dataset.released === 'false'")
    teacher.close()
    student.close()
    assert report == {}, report


@pytest.mark.parametrize("width", WIDTHS)
def test_a_named_students_history_and_the_instructors_view(
    chromium: Any, site: dict[str, Any], width: int, tmp_path: Path
) -> None:
    url = site["server"].url
    name = f"山田 花子{width}"  # one student per width
    shader = tmp_path / "ggsample10.vert"
    shader.write_bytes(CORRECT.read_bytes())
    student = chromium.new_context(viewport={"width": width, "height": 900}, timezone_id="Asia/Tokyo")
    page = student.new_page()
    page.goto(f"{url}/?lang=ja")
    for _attempt in range(2):
        page.goto(f"{url}/?lang=ja")
        page.set_input_files("#file-input", str(shader))
        page.fill("#student-input", name)
        page.click("#submit-button")
        page.wait_for_url("**/s/**")
        page.wait_for_selector("#verdict")
    page.evaluate("() => localStorage.clear()")  # what the server keeps, not this browser
    page.goto(f"{url}/?lang=ja")
    page.wait_for_selector("#history-list li[data-kept=server]")
    kept = page.locator("#history-list li[data-kept=server]")
    assert kept.count() == 2 and "合格 100/100" in kept.first.inner_text()
    assert name in page.locator("#history-heading").inner_text()
    report: dict[str, list[str]] = {}
    _note(report, "history from the server", page)
    teacher = chromium.new_context(viewport={"width": width, "height": 900}, timezone_id="Asia/Tokyo")
    desk = teacher.new_page()
    _login(desk, url)
    for lang in ("ja", "en"):
        desk.goto(f"{url}/instructor/students?lang={lang}")
        row = desk.locator("#students tr", has_text=name)
        assert row.locator(".attempts-cell").inner_text() == "2"
        assert (
            "100" in row.locator(".best-cell").inner_text()
            # written in the reader's zone (Tokyo), not the server's UTC
            and any(zone in row.locator(".latest-cell").inner_text() for zone in ("JST", "GMT+9"))
        )
        assert _no_sideways_scroll(desk)
        _note(report, f"students {lang}", desk)
        _screenshot(desk, f"instructor-students-{lang}-{width}", tmp_path)
        row.locator("a.name").click()
        desk.wait_for_selector("#attempts")
        assert (
            desk.locator("#attempts tbody tr").count() == 2
            and name in desk.locator("#student-name").inner_text()
        )
        assert _no_sideways_scroll(desk)
        _note(report, f"one student {lang}", desk)
    teacher.close()
    student.close()
    assert report == {}, report


def test_an_attempt_left_while_grading_is_graded_in_the_open_history(
    chromium: Any, site: dict[str, Any], tmp_path: Path
) -> None:
    """The student leaves the result page while a slow shader grades: the upload page's
    history says "未採点" and, without a reload, the grade (a timeout: 0 points)."""
    url = site["server"].url
    shader = tmp_path / "ggsample10.vert"
    shader.write_bytes(runaway_source())
    context = chromium.new_context(viewport={"width": 390, "height": 844}, timezone_id="Asia/Tokyo")
    page = context.new_page()
    page.goto(f"{url}/?lang=ja")
    page.set_input_files("#file-input", str(shader))
    page.fill("#student-input", "鈴木 一郎")
    page.click("#submit-button")
    page.wait_for_url("**/s/**")
    sid = page.url.split("/s/")[1].split("?")[0]
    page.goto(f"{url}/?lang=ja")  # left while it grades
    item = page.locator(f"#history-list li[data-id='{sid}']")
    item.wait_for()
    assert "未採点" in item.inner_text() and item.get_attribute("data-kept") == "server"
    page.wait_for_function(
        "(id) => !document.querySelector(`#history-list li[data-id='${id}']`).classList.contains('pending')",
        arg=sid,
        timeout=180_000,
    )
    verdict = item.locator(".history-verdict").inner_text()
    assert verdict.startswith("不合格") and "0/100" in verdict and "採点できず" not in verdict
    context.close()
