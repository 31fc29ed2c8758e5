"""A real chromium (Debian's, headless) on the pages: upload, images, diagnosis, language."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

pytestmark = pytest.mark.browser

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_upload_see_images_diagnosis_and_switch_language(chromium: Any, server: Any, tmp_path: Path) -> None:
    context = chromium.new_context(
        locale="ja-JP",
        extra_http_headers={"Accept-Language": "ja,en;q=0.5"},
        viewport={"width": 1100, "height": 900},
    )
    page = context.new_page()
    page.goto(server.url + "/")
    assert page.locator("html").get_attribute("lang") == "ja"
    assert "課題" in page.inner_text("h1")
    assert "k1 L22" in page.inner_text(".formula")

    # a wrong shader: compile error marked on the student's own source
    page.set_input_files("#file-input", str(EXAMPLES / "wrong-xor.vert"))
    page.fill("#student-input", "s0001")
    page.click("#submit-button")
    page.wait_for_url("**/s/*")
    page.wait_for_selector("[data-verdict]", timeout=30000)
    assert page.inner_text("#verdict-text") == "コンパイルエラー"
    diagnosis = page.locator(".diagnosis.error").first.inner_text()
    assert "30" in diagnosis and "排他的論理和" in diagnosis
    marked = page.locator("#source .line.error").first
    assert marked.get_attribute("data-diagnosis-line") == "30"
    assert "x^2" in marked.inner_text()

    # switch to English on the same result
    page.click("#lang-en")
    page.wait_for_selector("[data-verdict]", timeout=30000)
    assert page.locator("html").get_attribute("lang") == "en"
    assert page.inner_text("#verdict-text") == "Compile error"
    assert "bitwise XOR" in page.locator(".diagnosis.error").first.inner_text()

    # a correct shader: thumbnails of each frame, enlarged on click
    page.goto(server.url + "/")
    assert page.inner_text("#submit-button") == "Grade"  # the cookie keeps English
    page.set_input_files("#file-input", str(EXAMPLES / "ggsample10.vert"))
    page.click("#submit-button")
    page.wait_for_url("**/s/*")
    page.wait_for_selector("[data-verdict='passed']", timeout=30000)
    assert page.inner_text("#verdict-text") == "PASSED"
    assert "100" in page.inner_text("#score")
    cards = page.locator("li.card")
    assert cards.count() == 14
    assert page.locator("li.card[data-hidden='true'] img").count() == 0  # hidden sets: no images
    page.locator("li.test[data-part='course_sets'] summary").click()  # a full part opens on request
    first = page.locator("li.card button.thumb").first
    first.scroll_into_view_if_needed()
    page.wait_for_function(
        "() => { const i = document.querySelector('li.card img'); "
        "return i && i.complete && i.naturalWidth > 0; }"
    )
    first.click()
    page.wait_for_selector("#lightbox[open]")
    assert page.locator("#lightbox-image").evaluate("i => i.getBoundingClientRect().width") > 300
    page.click("#lightbox-close")
    page.evaluate("window.scrollTo(0, 0)")
    page.screenshot(path=str(tmp_path / "result-page.png"), full_page=True)
    context.close()
