"""A similar pair says whose files it compares (issue 22): the diff's two column headers
name each student as Moodle knows them (full name and participant id), not the file name
both have, and the result page a pair links to says whose it is; at 390 px (ja) and
1366 px (en), with axe-core on the batch page with the diff open."""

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
SIMILAR = ROOT / "tests" / "app" / "similar"
OWNERS = (
    ("勅使河原 健一郎", "2101", SIMILAR / "polynomial.vert"),
    ("Hohenzollern-Sigmaringen Maximilian", "2102", SIMILAR / "polynomial-renamed.vert"),
    ("佐々木 さくら", "2103", ROOT / "examples" / "wrong-xor.vert"),
)
PARTICIPANT = {"ja": "参加者 {}", "en": "participant {}"}


def _moodle_zip() -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for name, number, path in OWNERS:
            archive.writestr(f"{name}_{number}_assignsubmission_file_/ggsample10.vert", path.read_bytes())
    return out.getvalue()


@pytest.fixture(scope="module")
def pair_batch(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, str]]:
    live = LiveServer(tmp_path_factory.mktemp("pairs")).start()
    try:
        with httpx.Client(base_url=live.url, headers=AUTH, timeout=120.0) as client:
            sent = client.post("/api/batches", files={"archive": ("ggsample10.zip", _moodle_zip())})
            assert sent.status_code == 202, sent.text
            batch = sent.json()["id"]
            wait_batch(client, batch)
        yield live.url, batch
    finally:
        live.stop()


@pytest.mark.parametrize(("width", "lang"), [(390, "ja"), (1366, "en")])
def test_the_diff_and_the_linked_page_name_both_students(
    chromium: Any, pair_batch: tuple[str, str], width: int, lang: str
) -> None:
    axe_module = pytest.importorskip("axe_playwright_python.sync_playwright", reason="pip install .[test]")
    url, batch = pair_batch
    context = chromium.new_context(viewport={"width": width, "height": 900}, locale=f"{lang}-JP")
    page = context.new_page()
    page.goto(f"{url}/instructor/login?lang={lang}")
    page.fill("#token-input", TOKEN)
    page.click("#login-button")
    page.wait_for_url("**/instructor/batches*")
    page.goto(f"{url}/instructor/batches/{batch}?min=0.5&lang={lang}")
    pair = page.locator("#similar tr.pair").first
    pair.wait_for()
    pair.locator(".diff-button").click()
    page.wait_for_selector("#similar .diff table.diff")
    headers = page.locator("#similar .diff table.diff thead th:not(.diff_header)").all_inner_texts()
    expected = [f"{name} ({PARTICIPANT[lang].format(number)})" for name, number, _ in OWNERS[:2]]
    assert sorted(headers) == sorted(expected), headers
    assert "ggsample10.vert" not in " ".join(headers)
    # a long name wraps in its own column, never over its neighbour's
    spill = page.evaluate(
        "() => [...document.querySelectorAll('#similar .diff thead th')]"
        ".map((h) => h.scrollWidth - h.clientWidth)"
    )
    assert max(spill) <= 1, spill
    # the long names do not widen the page: the pairs' table scrolls in its own region
    sizes = page.evaluate("() => [document.documentElement.scrollWidth, window.innerWidth]")
    assert sizes[0] <= sizes[1] + 1, sizes
    found = axe_module.Axe().run(page).response["violations"]
    assert found == [], [(v["id"], [n["target"] for n in v["nodes"][:3]]) for v in found]
    if os.environ.get("GRADER_SCREENSHOTS"):  # docs/screenshots/instructor-batch-*.png
        device = "phone" if width < 600 else "desktop"
        shot = Path(os.environ["GRADER_SCREENSHOTS"]) / f"instructor-batch-{lang}-{device}.png"
        page.evaluate("() => { document.querySelector('#similar-section .table-scroll').scrollLeft = 0; }")
        page.screenshot(path=str(shot), full_page=True)
    # the pair's link opens the result page, which says whose file it is
    link = pair.locator("td a").first
    owner = link.inner_text()
    link.click()
    page.wait_for_selector("#verdict")
    shown = page.inner_text("#student-name")
    number = next(n for name, n, _ in OWNERS if name == owner)
    assert owner in shown and PARTICIPANT[lang].format(number) in shown, shown
    context.close()
