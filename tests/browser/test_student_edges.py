"""The student's pages at their edges (issue 22): times in the reader's own zone, a
compile error in the history as graded 0 (not "not graded"), a submission left while it
graded updated on the next visit without reopening it, and the set buttons' pass or fail
said by a mark and in words, not by colour alone."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.utils.waiting import wait_until
from tests.utils.web import HTTP, LiveServer

pytestmark = pytest.mark.browser

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
TOKYO = timedelta(hours=9)


@pytest.fixture(scope="module")
def live(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    server = LiveServer(tmp_path_factory.mktemp("edges")).start()
    yield server
    server.stop()


def _send(live: LiveServer, name: str, wait: bool = True) -> dict[str, Any]:
    answer = HTTP.post(
        f"{live.url}/api/submissions?wait={'true' if wait else 'false'}",
        files={"file": (name, (EXAMPLES / name).read_bytes())},
        timeout=120.0,
    )
    assert answer.status_code in (200, 201, 202), answer.text
    body: dict[str, Any] = answer.json()
    return body


def _tokyo_clock(created_at: str) -> str:
    moment = datetime.fromisoformat(created_at)
    moment = moment if moment.tzinfo else moment.replace(tzinfo=UTC)
    return (moment.astimezone(UTC) + TOKYO).strftime("%H:%M").lstrip("0")  # ja-JP writes 6:26, not 06:26


def test_times_are_the_readers_and_a_compile_error_is_graded_zero(chromium: Any, live: LiveServer) -> None:
    context = chromium.new_context(
        locale="ja-JP", timezone_id="Asia/Tokyo", viewport={"width": 390, "height": 844}
    )
    page = context.new_page()
    broken = _send(live, "wrong-xor.vert")
    clock = _tokyo_clock(broken["created_at"])
    page.goto(f"{live.url}/s/{broken['id']}?lang=ja")
    page.wait_for_selector("#verdict")
    shown = page.inner_text(".result-head time")
    assert clock in shown and "UTC" not in shown, (clock, shown)
    page.goto(f"{live.url}/?lang=ja")
    item = page.locator(f"#history-list li[data-id='{broken['id']}']")
    assert clock in item.locator("time").inner_text()
    verdict = item.locator(".history-verdict").inner_text()
    assert verdict.startswith("不合格") and "0/100" in verdict and "採点できず" not in verdict
    context.close()


def test_a_submission_left_while_grading_is_updated_on_the_next_visit(
    chromium: Any, live: LiveServer
) -> None:
    context = chromium.new_context(locale="en-GB", viewport={"width": 1366, "height": 900})
    page = context.new_page()
    page.goto(f"{live.url}/?lang=en")
    sent = _send(live, "ggsample10.vert", wait=False)  # the student leaves before the grade
    entry = {
        "id": sent["id"],
        "file": "ggsample10.vert",
        "time": datetime.now(UTC).isoformat(),
        "verdict": "",
    }
    page.evaluate("(entry) => localStorage.setItem('shgrader-history-v1', JSON.stringify([entry]))", entry)
    with httpx.Client(base_url=live.url, timeout=30.0) as client:
        wait_until(
            lambda: client.get(f"/api/submissions/{sent['id']}").json()["state"] == "done", what="grade"
        )
    page.goto(f"{live.url}/?lang=en")  # the next visit, without opening the result page
    item = page.locator(f"#history-list li[data-id='{sent['id']}']")
    page.wait_for_function(
        "(id) => document.querySelector(`#history-list li[data-id='${id}']`).classList.contains('passed')",
        arg=sent["id"],
    )
    assert "100/100" in item.inner_text()
    stored = json.loads(page.evaluate("() => localStorage.getItem('shgrader-history-v1')"))
    assert stored[0]["verdict"] == "passed"
    context.close()


def test_set_buttons_say_pass_or_fail_in_words(chromium: Any, live: LiveServer) -> None:
    wrong = _send(live, "wrong-cosine.vert")
    context = chromium.new_context(viewport={"width": 1366, "height": 900})
    page = context.new_page()
    page.goto(f"{live.url}/s/{wrong['id']}?lang=en")
    buttons = page.locator(".set-button")
    assert buttons.count() > 0
    for k in range(buttons.count()):
        button = buttons.nth(k)
        failed = "fail" in (button.get_attribute("class") or "")
        assert button.locator(".mark").inner_text() == ("✗" if failed else "✓")
        assert ("NOT PASSED" if failed else "PASSED") in button.text_content()  # read out, not only coloured
    context.close()


def test_on_a_phone_yours_is_beside_the_reference_and_thumbnails_have_captions(
    chromium: Any, live: LiveServer
) -> None:
    wrong = _send(live, "wrong-cosine.vert")
    context = chromium.new_context(viewport={"width": 390, "height": 844}, locale="ja-JP")
    page = context.new_page()
    page.goto(f"{live.url}/s/{wrong['id']}?lang=ja")
    # The page as it stays (the pictures put in), both boxes read in one script: a part of
    # the page arriving between two reads moved everything by a line under load.
    page.wait_for_function("() => !document.querySelector('img[data-src]')", timeout=60000)
    yours, reference = page.evaluate(
        "() => ['student', 'reference'].map((k) => {"
        " const r = document.getElementById('compare-' + k).getBoundingClientRect();"
        " return {x: r.x, y: r.y, width: r.width}; })"
    )
    assert abs(yours["y"] - reference["y"]) < 1 and yours["x"] + yours["width"] <= reference["x"]
    assert reference["x"] + reference["width"] <= 390
    captions = page.locator(".thumbs .thumb-figure figcaption")
    assert captions.count() > 0 and captions.count() == page.locator(".thumbs button.thumb").count()
    assert [captions.nth(k).inner_text() for k in range(3)] == ["あなたの画像", "正解", "差"]
    context.close()


def test_a_refused_file_turns_the_drop_zone_red_with_its_reason_in_view(
    chromium: Any, live: LiveServer, tmp_path: Path
) -> None:
    picture = tmp_path / "ggsample10.png"
    picture.write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(200))
    context = chromium.new_context(viewport={"width": 390, "height": 500})
    page = context.new_page()
    page.goto(f"{live.url}/?lang=en")
    page.set_input_files("#file-input", str(picture))
    page.wait_for_selector("#upload-error:not([hidden])")
    assert "refused" in (page.get_attribute("#drop-zone", "class") or "")
    assert "chosen" not in (page.get_attribute("#drop-zone", "class") or "")
    box = page.locator("#upload-error").bounding_box()
    assert box is not None and box["y"] >= 0 and box["y"] + box["height"] <= 501  # on screen
    page.set_input_files("#file-input", str(EXAMPLES / "ggsample10.vert"))
    page.wait_for_function("() => document.getElementById('drop-zone').classList.contains('chosen')")
    assert page.locator("#upload-error").is_hidden()
    context.close()


def test_the_legends_labels_are_about_the_captions_size(chromium: Any, live: LiveServer) -> None:
    wrong = _send(live, "wrong-cosine.vert")
    context = chromium.new_context(viewport={"width": 1366, "height": 900})
    page = context.new_page()
    page.goto(f"{live.url}/s/{wrong['id']}?lang=en")
    sizes = page.evaluate(
        """() => {
          const tick = document.querySelector('#legend svg text').getBoundingClientRect().height;
          const caption = parseFloat(getComputedStyle(document.querySelector('#legend figcaption')).fontSize);
          return [tick, caption];
        }"""
    )
    tick, caption = sizes
    assert tick < 1.6 * caption, sizes  # was about twice
    context.close()


@pytest.mark.parametrize(("width", "lang"), [(390, "ja"), (1366, "en")])
def test_the_animation_has_a_poster_and_names_the_set_it_shows(
    chromium: Any, live: LiveServer, width: int, lang: str
) -> None:
    wrong = _send(live, "wrong-cosine.vert")
    context = chromium.new_context(viewport={"width": width, "height": 900})
    page = context.new_page()
    page.goto(f"{live.url}/s/{wrong['id']}?lang={lang}")
    sets = [page.locator(".set-button").nth(k).get_attribute("data-label") for k in range(3)]
    # before playing: the first set's two pictures, side by side, and the caption names it
    page.wait_for_function(
        "() => [...document.querySelectorAll('#preview-poster img')]"
        ".every((i) => i.complete && i.naturalWidth)",
        timeout=60000,
    )
    posters = page.locator("#preview-poster img")
    assert posters.count() == 2
    # both boxes in one script: a late part of the page may move everything between two reads
    left, right = page.evaluate(
        "() => [...document.querySelectorAll('#preview-poster img')].map((i) => {"
        " const r = i.getBoundingClientRect(); return {x: r.x, y: r.y, width: r.width}; })"
    )
    assert abs(left["y"] - right["y"]) < 1 and left["x"] + left["width"] <= right["x"] + 1
    assert right["x"] + right["width"] <= width
    caption = page.locator("#preview-caption")
    first = caption.inner_text()
    assert sets[0] in first and ("1 / " in first if lang == "ja" else "set 1 of" in first), first
    # playing: the poster gives way to the animation and the caption follows the sets
    page.click("#preview-toggle")
    page.wait_for_function("() => !document.getElementById('preview-canvas').hidden", timeout=180000)
    assert page.locator("#preview-poster").is_hidden()
    page.wait_for_function(
        "(name) => document.getElementById('preview-caption').textContent.includes(name)",
        arg=sets[1],
        timeout=30000,
    )
    page.click("#preview-toggle")  # paused: the caption says where it stopped
    stopped = caption.inner_text()
    every = page.evaluate("() => [...document.querySelectorAll('.set-button')].map((b) => b.dataset.label)")
    assert any(name in stopped for name in every) and "{" not in stopped, stopped
    context.close()


@pytest.mark.parametrize(("width", "lang"), [(390, "ja"), (1366, "en")])
def test_an_error_behind_the_model_is_said_with_the_turn_that_shows_it(
    chromium: Any, live: LiveServer, width: int, lang: str
) -> None:
    """The clamped output fails Grace Cathedral on vertices facing away: pictures alike, so
    the comparison says where the largest error is and at which turn it faces the camera."""
    axe_module = pytest.importorskip("axe_playwright_python.sync_playwright", reason="pip install .[test]")
    corpus = Path(__file__).resolve().parents[1] / "grader" / "corpus" / "clamped_output.vert"
    answer = HTTP.post(
        f"{live.url}/api/submissions?wait=true",
        files={"file": ("ggsample10.vert", corpus.read_bytes())},
        timeout=120.0,
    )
    clamped = answer.json()
    context = chromium.new_context(viewport={"width": width, "height": 900}, locale=f"{lang}-JP")
    page = context.new_page()
    page.goto(f"{live.url}/s/{clamped['id']}?lang={lang}")
    chosen = page.locator(".set-button[aria-pressed=true]")
    assert chosen.get_attribute("data-label") == "Grace Cathedral"  # the failed set comes first
    note = page.locator("#compare-far")
    assert note.is_visible()
    said = note.inner_text()
    assert ("裏側" in said and "回す" in said) if lang == "ja" else ("far side" in said and "turned" in said)
    turn = int(said.rsplit("°", 2)[-2].split()[-1].lstrip("約"))
    assert 0 <= turn < 360 and f"{turn}°" in page.inner_text(".card.fail .card-far")
    box = note.bounding_box()
    assert box is not None and box["x"] + box["width"] <= width
    found = axe_module.Axe().run(page).response["violations"]
    assert found == [], [(v["id"], [n["target"] for n in v["nodes"][:3]]) for v in found]
    if os.environ.get("GRADER_SCREENSHOTS"):  # docs/screenshots/result-far-side-*.png
        page.wait_for_function("() => !document.querySelector('img[data-src]')", timeout=60000)
        device = "phone" if width < 600 else "desktop"
        shot = Path(os.environ["GRADER_SCREENSHOTS"]) / f"result-far-side-{lang}-{device}.png"
        page.evaluate("() => document.getElementById('compare-far').scrollIntoView({block: 'end'})")
        page.screenshot(path=str(shot))  # the pictures alike, and the note under them
    page.locator(".set-button.pass").first.click()  # a passed set: nothing to say
    assert note.is_hidden()
    context.close()


@pytest.mark.parametrize(("width", "lang"), [(390, "ja"), (1366, "en")])
def test_a_long_formula_comparison_folds_to_its_differing_terms_on_a_phone(
    chromium: Any, live: LiveServer, width: int, lang: str
) -> None:
    """60 terms (each channel's own), four of them differ: a phone shows those four and a
    button for all; a desktop shows the whole comparison."""
    axe_module = pytest.importorskip("axe_playwright_python.sync_playwright", reason="pip install .[test]")
    corpus = Path(__file__).resolve().parents[1] / "grader" / "corpus" / "chan_one_term_bgr.vert"
    sent = HTTP.post(
        f"{live.url}/api/submissions?wait=true",
        files={"file": ("ggsample10.vert", corpus.read_bytes())},
        timeout=120.0,
    ).json()
    context = chromium.new_context(viewport={"width": width, "height": 900}, locale=f"{lang}-JP")
    page = context.new_page()
    page.goto(f"{live.url}/s/{sent['id']}?lang={lang}")
    table = page.locator("table.formula-compare[data-fold]").first
    terms, differing = table.locator(".term"), table.locator(".term.differs")
    total, wrong = terms.count(), differing.count()
    assert total >= 30 and 0 < wrong < total
    shown = lambda: sum(1 for k in range(total) if terms.nth(k).is_visible())  # noqa: E731
    button = page.locator("button.formula-all").first
    if width > 600:
        assert shown() == total and button.is_hidden()
        context.close()
        return
    assert shown() == wrong and all(differing.nth(k).is_visible() for k in range(wrong))
    assert button.is_visible() and button.get_attribute("aria-expanded") == "false"
    assert f"{total}" in button.inner_text() and "すべて" in button.inner_text()
    assert "違う項だけ" in table.locator("caption").inner_text()  # the fold is said, not only done
    found = axe_module.Axe().run(page).response["violations"]
    assert found == [], [(v["id"], [n["target"] for n in v["nodes"][:3]]) for v in found]
    button.click()
    assert shown() == total and button.get_attribute("aria-expanded") == "true"
    assert page.evaluate("() => document.documentElement.scrollWidth <= window.innerWidth + 1")
    button.click()
    assert shown() == wrong
    context.close()


def test_the_phones_formula_box_cues_its_scroll_and_the_page_sends_no_student_to_metrics(
    chromium: Any, live: LiveServer
) -> None:
    context = chromium.new_context(viewport={"width": 390, "height": 844}, locale="ja-JP")
    page = context.new_page()
    page.goto(f"{live.url}/?lang=ja")
    box = page.locator("pre.formula")
    cue = box.evaluate(
        "(b) => ({over: b.scrollWidth > b.clientWidth + 4, image: getComputedStyle(b).backgroundImage,"
        " attached: getComputedStyle(b).backgroundAttachment})"
    )
    assert cue["over"]  # k4 and k5 lie past the edge...
    assert cue["image"].count("radial-gradient") == 2 and "local" in cue["attached"]  # a shadow says so
    assert box.get_attribute("tabindex") == "0" and box.get_attribute("aria-label")  # keyboard too
    box.evaluate("(b) => { b.scrollLeft = b.scrollWidth; }")
    assert box.evaluate("(b) => b.scrollLeft > 0")
    assert page.locator("a[href*='metrics']").count() == 0 and "/metrics" not in page.inner_text("body")
    context.close()
