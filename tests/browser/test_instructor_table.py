"""The instructor's results table with a real class (issue 22): a Moodle zip of 130
participants, long Japanese names with a space between family and given name, Latin
names with hyphens, Moodle's file names; read in Debian's chromium at a phone's 390 px
(ja), a tablet's 768 px (ja) and a desktop's 1366 px (en).

No word breaks inside itself (a Latin word, a number, a name, a file name's piece between
its _ - .), the score stays on one line, the diagnosis is one line that opens on demand
and never takes most of the width, the page itself never scrolls sideways (the table
scrolls in its own region), and no engine code is on the page."""

from __future__ import annotations

import io
import os
import zipfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.utils.web import AUTH, TOKEN, LiveServer, wait_batch

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
FAMILY = ("勅使河原", "長谷川", "渡辺", "小鳥遊", "Watanabe", "Hohenzollern-Sigmaringen", "佐々木")
GIVEN = ("健一郎", "美奈子", "太郎", "Taro", "Maximilian", "さくら")
ROWS = 130
CORRECT_EVERY = 13  # a few full gradings; the rest are compile errors, quick to grade

# Every run of non-space characters inside one text node must sit on one line: a text
# node ends at each <wbr>, so a file name may break there and only there; a hyphenated
# name may break after its hyphen, as print does.
BROKEN_WORDS = """(selector) => {
  const broken = [];
  for (const cell of document.querySelectorAll(selector)) {
    const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const words = /[^\\s-]+-?/g;
      for (let m = words.exec(node.data); m; m = words.exec(node.data)) {
        const range = document.createRange();
        range.setStart(node, m.index); range.setEnd(node, m.index + m[0].length);
        const tops = new Set(Array.from(range.getClientRects()).map((r) => Math.round(r.top)));
        if (tops.size > 1) broken.push(m[0]);
      }
    }
  }
  return broken;
}"""


def _moodle_zip() -> bytes:
    correct = (EXAMPLES / "ggsample10.vert").read_bytes()
    wrong = (EXAMPLES / "wrong-xor.vert").read_bytes()
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for k in range(ROWS):
            name = f"{FAMILY[k % len(FAMILY)]} {GIVEN[k % len(GIVEN)]}{k}"
            source = correct if k % CORRECT_EVERY == 0 else wrong + f"// {k}\n".encode()
            archive.writestr(f"{name}_{1000 + k}_assignsubmission_file_/ggsample10.vert", source)
    return out.getvalue()


@pytest.fixture(scope="module")
def class_batch(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, str]]:
    live = LiveServer(tmp_path_factory.mktemp("class")).start()
    try:
        with httpx.Client(base_url=live.url, headers=AUTH, timeout=120.0) as client:
            sent = client.post("/api/batches", files={"archive": ("ggsample10-class.zip", _moodle_zip())})
            assert sent.status_code == 202, sent.text
            batch = sent.json()["id"]
            wait_batch(client, batch, timeout=600.0)
        yield live.url, batch
    finally:
        live.stop()


@pytest.mark.parametrize(("width", "lang"), [(390, "ja"), (768, "ja"), (1366, "en")])
def test_the_class_table_reads_as_words(
    chromium: Any, class_batch: tuple[str, str], width: int, lang: str
) -> None:
    url, batch = class_batch
    context = chromium.new_context(viewport={"width": width, "height": 900})
    page = context.new_page()
    page.goto(f"{url}/instructor/login")
    page.fill("#token-input", TOKEN)
    page.click("#login-button")
    page.wait_for_url("**/instructor/batches*")
    page.goto(f"{url}/instructor/batches/{batch}?lang={lang}")
    rows = page.locator("#results-body tr")
    assert rows.count() == ROWS
    assert page.locator("#results-body tr[data-verdict=pending]").count() == 0

    # the cells and the diagnosis's one-line name (its sentence, when opened, is prose)
    broken = page.evaluate(BROKEN_WORDS, "#results th, #results td:not(.diagnosis-cell), #results summary")
    assert broken == [], broken[:10]
    assert "勅使河原 健一郎0" in page.inner_text("#results-body")
    scores = page.evaluate(
        "() => Array.from(document.querySelectorAll('#results .score-cell'))"
        ".filter((c) => c.textContent.trim() === '100').map((c) => c.getClientRects().length)"
    )
    assert scores and set(scores) == {1}
    one_line = page.evaluate(
        """() => Array.from(document.querySelectorAll('#results .diagnosis-cell summary')).map((s) => {
          const size = parseFloat(getComputedStyle(s).fontSize);
          return s.getBoundingClientRect().height <= size * 2.2;  // one line, not two
        })"""
    )
    assert one_line and all(one_line)
    share = page.evaluate(
        "() => document.querySelector('#results .diagnosis-cell').getBoundingClientRect().width"
        " / document.querySelector('#results').getBoundingClientRect().width"
    )
    assert share < 0.5
    # the text opens on demand
    first_failed = page.locator("#results-body tr[data-verdict=failed] .diagnosis-cell details").first
    assert not first_failed.locator("p").is_visible()
    first_failed.locator("summary").click()
    assert first_failed.locator("p").is_visible()
    # the page does not scroll sideways; the table scrolls in its own focusable region
    assert page.evaluate("() => document.documentElement.scrollWidth <= window.innerWidth + 1")
    region = page.locator(".table-scroll").filter(has=page.locator("#results"))
    assert region.get_attribute("tabindex") == "0" and region.get_attribute("aria-label")
    if os.environ.get("GRADER_SCREENSHOTS"):  # docs/screenshots/instructor-class-*.png
        page.locator("#results").scroll_into_view_if_needed()
        page.screenshot(
            path=str(Path(os.environ["GRADER_SCREENSHOTS"]) / f"instructor-class-{lang}-{width}.png")
        )
    body = page.inner_text("#results")
    for code in ("compile_error", "graded", "term_mismatch"):
        assert code not in body
    context.close()
