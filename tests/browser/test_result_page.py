"""The student's result page in Debian's chromium: one live server for the module, one
browser; each test uploads what a student would and checks what the page promises
(issue 12).  Figures (click to verdict, page weight) are benchmarks, not asserted here
beyond the page-weight budget, which is a size, not a time."""

from __future__ import annotations

import os
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.utils.web import HTTP, runaway_source

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
CORPUS = ROOT / "tests" / "grader" / "corpus"
SLOW_LOOP = (CORPUS / "slow_loop.vert").read_bytes()  # runs into the time limit
PHONE = {"width": 390, "height": 844}
SMALL_PHONE = {"width": 360, "height": 740}
DESKTOP = {"width": 1280, "height": 800}


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    from tests.utils.web import LiveServer

    # One grading slot per client (the default, said here because the waiting tests build
    # on it): a job of the test's address waits in line while its job ahead grades.
    live = LiveServer(
        tmp_path_factory.mktemp("result-page"), GRADER_TIMEOUT_S="3", GRADER_MAX_ACTIVE_PER_CLIENT="1"
    )
    live.start()
    yield live
    live.stop()


def upload(server: Any, path: Path | None = None, data: bytes | None = None, **form: str) -> dict[str, Any]:
    """An upload over the API, graded (wait=true): the id of a result page to look at."""
    content = data if data is not None else path.read_bytes()  # type: ignore[union-attr]
    name = path.name if path is not None else "ggsample10.vert"
    response = HTTP.post(
        f"{server.url}/api/submissions?wait=true",
        files={"file": (name, content)},
        data=form,
        timeout=60.0,
    )
    assert response.status_code in (200, 201), response.text
    body: dict[str, Any] = response.json()
    return body


def open_page(
    chromium: Any,
    server: Any,
    path: str,
    lang: str = "ja",
    viewport: dict[str, int] | None = None,
    watch_stages: bool = False,
) -> Any:
    context = chromium.new_context(
        locale="ja-JP" if lang == "ja" else "en-GB",
        extra_http_headers={"Accept-Language": "ja" if lang == "ja" else "en"},
        viewport=viewport or DESKTOP,
    )
    page = context.new_page()
    if watch_stages:
        page.add_init_script(STAGE_WATCH)
    separator = "&" if "?" in path else "?"
    page.goto(f"{server.url}{path}{separator}lang={lang}")
    return page


# Every stage the waiting page shows, as "state|text", recorded from its first paint on;
# and every state its event stream sent (`__streamed`: one entry means it is connected).
STAGE_WATCH = """
window.__stages = [];
window.__streamed = [];
const NativeEventSource = window.EventSource;
window.EventSource = function (url, options) {
  const source = new NativeEventSource(url, options);
  source.addEventListener("state", (e) => window.__streamed.push(JSON.parse(e.data).state));
  return source;
};
new MutationObserver(() => {
  const stage = document.getElementById("stage"), text = document.getElementById("stage-text");
  if (!stage || !text || stage.dataset.state === "done" || stage.closest("[aria-live]") === null) return;
  const entry = stage.dataset.state + "|" + text.textContent;
  if (window.__stages[window.__stages.length - 1] !== entry) window.__stages.push(entry);
}).observe(document, {subtree: true, childList: true, attributes: true, characterData: true});
"""
STAGE_ORDER = ["queued", "compiling", "running", "scoring"]


def stages_seen(page: Any) -> list[tuple[str, str]]:
    """The stages the page announced (in its aria-live region), in order; each at most once."""
    seen = [tuple(entry.split("|", 1)) for entry in page.evaluate("window.__stages")]
    states = [state for state, _text in seen]
    assert states == sorted(states, key=STAGE_ORDER.index) and len(set(states)) == len(states), seen
    return seen  # type: ignore[return-value]


def post_shader(server: Any, name: str, source: bytes) -> str:
    """An upload over the API that does not wait for its grade: the submission's id."""
    made = HTTP.post(f"{server.url}/api/submissions", files={"file": (name, source)}, timeout=60.0)
    assert made.status_code == 201, made.text
    return str(made.json()["id"])


def watched_while_queued(
    chromium: Any, server: Any, source: bytes, blocker: bytes, langs: tuple[str, ...], tries: int = 4
) -> list[Any]:
    """Pages (one per language) on a fresh upload of `source` whose event streams were all
    connected while it was still queued, so each of them sees every stage it enters after.

    Jobs of the same client (this test's address) go ahead of it: under the per-client cap
    it waits in line until they are graded.  How long a page takes to open depends on the
    machine's load, not on the service, so the order is checked, not assumed: once every
    page's stream has spoken, the API must still say "queued"; if the job started first,
    the pages are closed and a fresh upload tries again behind more jobs (`tries` at most).
    """
    for attempt in range(1, tries + 1):
        for k in range(attempt):
            post_shader(server, f"ahead-{k}.vert", blocker)
        submission = post_shader(server, "ggsample10.vert", source)
        pages = [open_page(chromium, server, f"/s/{submission}", lang, watch_stages=True) for lang in langs]
        for page in pages:
            page.wait_for_function("() => window.__streamed.length > 0", timeout=120000)
        state = HTTP.get(f"{server.url}/api/submissions/{submission}", timeout=60.0).json()["state"]
        if state == "queued":
            return pages
        for page in pages:
            page.context.close()
    raise AssertionError(f"every upload had started before its pages connected, {tries} times")


def pictures_arrived(page: Any) -> None:
    """The report comes first; the pictures are put in when the worker has drawn them."""
    page.wait_for_function("() => !document.querySelector('img[data-src]')", timeout=60000)


def settled(page: Any) -> None:
    """The page as it stays: the pictures put in and every image that was requested loaded
    (a lazy one outside the view is not requested: no currentSrc).  A condition, where
    networkidle would wait a fixed half second of silence on every page."""
    pictures_arrived(page)
    page.wait_for_function(
        "() => document.readyState === 'complete'"
        " && [...document.images].every(i => i.complete || !i.currentSrc)"
    )


def no_horizontal_scroll(page: Any) -> bool:
    return bool(page.evaluate("document.documentElement.scrollWidth <= window.innerWidth"))


# -- your shader, annotated --------------------------------------------------------


def test_compile_error_marks_the_line_and_the_finding_jumps_to_it(chromium: Any, server: Any) -> None:
    report = upload(server, CORPUS / "compile_xor.vert")
    page = open_page(chromium, server, f"/s/{report['id']}", viewport=PHONE)
    marked = page.locator("#source [data-diagnosis-line='23']")
    assert marked.count() == 1
    assert "x^2" in marked.inner_text()
    assert marked.locator(".k, .kt").count() > 0  # highlighted by pygments on the server
    assert page.locator("#source .line").count() == len(
        (CORPUS / "compile_xor.vert").read_text().splitlines()
    )
    assert not page.evaluate(
        "(() => { const r = document.getElementById('L23').getBoundingClientRect();"
        " return r.top >= 0 && r.bottom <= innerHeight; })()"
    )
    link = page.locator(".diagnosis.error a.line-link").first
    assert link.inner_text() == "23 行目 25 文字目"
    message = page.locator(".diagnosis.error").first.inner_text()
    assert message.count("23 行目") == 1  # the location said once
    link.click()
    page.wait_for_function(
        "() => { const r = document.getElementById('L23').getBoundingClientRect();"
        " return r.top >= 0 && r.bottom <= innerHeight; }"
    )
    assert "flash" in (page.locator("#L23").get_attribute("class") or "")
    page.context.close()


def test_a_term_mistake_shows_the_students_formula_beside_the_slides(chromium: Any, server: Any) -> None:
    report = upload(server, CORPUS / "term_k5_sign.vert")
    term = next(d for d in report["diagnoses"] if d["code"] == "term_mismatch")
    page = open_page(chromium, server, f"/s/{report['id']}", lang="en")
    table = page.locator(".diagnosis[data-code='term_mismatch'] table.formula-compare").first
    yours, slide = table.locator("tr").nth(0).inner_text(), table.locator("tr").nth(1).inner_text()
    assert "your shader" in yours and "the slide" in slide
    differing = {t["name"] for t in term["detail"]["formula"]["terms"] if t["status"] != "ok"}
    assert differing == {"L20"}  # −k5·L20 has the wrong sign: the constant term differs
    marked = [m.inner_text() for m in table.locator("mark").all()]
    assert marked and all("L20" in m for m in marked)
    assert any(m.startswith("+0.2477") for m in marked)  # the student's + k5·L20
    assert "−0.2477·L20" in slide.replace("-", "−")  # the slide's − k5·L20
    assert table.locator("td").first.inner_text().count("·") >= 9  # the whole formula, term by term
    for line in {n for n in [term.get("line"), *(term.get("lines") or [])] if n}:
        assert page.locator(f"#source [data-diagnosis-line='{line}']").count() == 1
    assert term.get("line"), "the diagnosis points at the student's line"
    page.context.close()


# -- the score, explained ----------------------------------------------------------


def test_score_parts_add_up_to_the_score_and_open_to_their_frames(chromium: Any, server: Any) -> None:
    report = upload(server, EXAMPLES / "wrong-cosine.vert")
    page = open_page(chromium, server, f"/s/{report['id']}", lang="en")
    parts = page.locator("#score-parts > li.test")
    assert parts.count() == 3
    points = [float(p.get_attribute("data-points")) for p in parts.all()]
    maxima = [float(p.get_attribute("data-max-points")) for p in parts.all()]
    assert sum(points) == pytest.approx(report["score"], abs=0.01)
    assert sum(maxima) == pytest.approx(100.0, abs=0.01)
    course = page.locator("li.test[data-part='course_sets']")
    assert "Course coefficient sets" in course.inner_text() and "0 / 60 points" in course.inner_text()
    assert course.locator("details").get_attribute("open") is not None  # a failing part opens
    assert course.locator("li.card").count() == 10
    positions = page.locator("li.test[data-part='positions'] details")
    assert positions.get_attribute("open") is None  # a full part stays closed
    positions.locator("summary").click()
    assert positions.get_attribute("open") is not None
    course.locator("summary").click()
    assert course.locator("details").get_attribute("open") is None
    hidden = page.locator("li.test[data-part='hidden_sets'] li.card")
    assert hidden.count() == 4 and hidden.locator("img").count() == 0  # hidden sets: no pictures
    assert "hidden set 2" in hidden.nth(1).inner_text()
    page.context.close()


# -- phone first -------------------------------------------------------------------


@pytest.mark.parametrize("lang", ["ja", "en"])
def test_no_horizontal_scroll_on_phones(chromium: Any, server: Any, lang: str) -> None:
    wrong = upload(server, EXAMPLES / "wrong-cosine.vert")
    broken = upload(server, CORPUS / "compile_xor.vert")
    for viewport in (SMALL_PHONE, PHONE):
        for path in ("/", f"/s/{wrong['id']}", f"/s/{broken['id']}", "/s/no-such-id"):
            page = open_page(chromium, server, path, lang=lang, viewport=viewport)
            settled(page)
            assert no_horizontal_scroll(page), (viewport, path)
            if path == f"/s/{wrong['id']}":
                card = page.locator("li.test[data-part='course_sets'] li.card").first
                box = card.bounding_box()
                assert box["x"] >= 0 and box["x"] + box["width"] <= viewport["width"]
                compare = page.locator("#compare-difference").bounding_box()
                assert compare["x"] + compare["width"] <= viewport["width"]
            page.context.close()


# -- pictures you can read ---------------------------------------------------------


def test_lightbox_has_caption_close_previous_next_and_keys(chromium: Any, server: Any) -> None:
    report = upload(server, EXAMPLES / "wrong-cosine.vert")
    page = open_page(chromium, server, f"/s/{report['id']}", lang="en")
    first = page.locator("li.test[data-part='course_sets'] button.thumb").first
    first.click()
    box = page.locator("#lightbox")
    assert box.is_visible()
    caption = page.locator("#lightbox-caption")
    assert "Your shader's picture for Old Town Square at 36°" in caption.inner_text()
    page.wait_for_function("() => document.getElementById('lightbox-image').naturalWidth === 320")
    assert page.locator("#lightbox-image").evaluate("i => i.getBoundingClientRect().width") > 600
    page.click("#lightbox-next")
    assert "reference picture for Old Town Square" in caption.inner_text()
    page.keyboard.press("ArrowRight")
    assert "differs from the reference for Old Town Square" in caption.inner_text()
    page.keyboard.press("ArrowLeft")
    page.keyboard.press("ArrowLeft")
    assert "Your shader's picture" in caption.inner_text()
    page.keyboard.press("ArrowLeft")  # wraps round to the last picture
    assert caption.inner_text() != "" and "(" in caption.inner_text()
    page.keyboard.press("Escape")
    assert not box.is_visible()
    assert page.evaluate("document.activeElement.classList.contains('thumb')")  # focus back where it was
    first.focus()
    page.keyboard.press("Enter")
    assert box.is_visible()
    page.click("#lightbox-close")
    assert not box.is_visible()
    page.context.close()


def test_the_large_comparison_switches_sets_and_has_a_captioned_legend(chromium: Any, server: Any) -> None:
    report = upload(server, EXAMPLES / "wrong-cosine.vert")
    page = open_page(chromium, server, f"/s/{report['id']}", lang="ja")
    pictures_arrived(page)
    for kind in ("student", "reference", "difference"):
        img = page.locator(f"#compare-{kind}")
        assert img.evaluate("i => i.getBoundingClientRect().width") >= 300  # large, side by side
    # side by side: one row.  Both read in one script, since a late part of the page (the
    # pictures' note) may move everything between two separate reads.
    tops = page.evaluate(
        "() => ['student', 'difference']"
        ".map((k) => document.getElementById('compare-' + k).getBoundingClientRect().top)"
    )
    assert tops[0] == tops[1], tops
    legend = page.locator("#legend")
    caption = legend.locator("figcaption").inner_text()
    assert "対数目盛" in caption and "許容誤差 0.001" in caption
    assert "許容誤差 0.001" in legend.locator("svg title").text_content()
    assert legend.locator("svg text").count() >= 6  # 10⁻⁴ ... 1 and the tolerance's name
    page.click(".set-button[data-label='Grace Cathedral']")
    src = page.locator("#compare-difference").get_attribute("src") or ""
    assert src.endswith("difference-1.webp?size=320")
    assert "Grace Cathedral" in (page.locator("#compare-difference").get_attribute("alt") or "")
    page.context.close()


def test_thumbnails_are_small_lazy_focusable_and_described(chromium: Any, server: Any) -> None:
    report = upload(server, EXAMPLES / "wrong-cosine.vert")
    page = open_page(chromium, server, f"/s/{report['id']}", lang="ja")
    pictures_arrived(page)
    thumbs = page.locator("li.test[data-part='course_sets'] button.thumb img")
    assert thumbs.count() == 30
    for img in thumbs.all()[:3]:
        assert img.get_attribute("loading") == "lazy"
        assert "size=120" in (img.get_attribute("src") or "") and "240w" in (
            img.get_attribute("srcset") or ""
        )
        alt = img.get_attribute("alt") or ""
        assert "Old Town Square" in alt and "36°" in alt and "student" not in alt
    page.wait_for_function(
        "() => { const i = document.querySelector('li.card img'); return i.complete && i.naturalWidth > 0; }"
    )
    assert thumbs.first.evaluate("i => i.naturalWidth") <= 240
    response = HTTP.get(f"{server.url}/api/submissions/{report['id']}/images/difference-0.webp?size=120")
    assert response.status_code == 200 and response.headers["content-type"] == "image/webp"
    assert len(response.content) < 8000
    full = HTTP.get(f"{server.url}/api/submissions/{report['id']}/images/difference-0.png")
    assert len(response.content) * 4 < len(full.content)
    # Tab reaches the thumbnails (buttons), Enter opens them
    page.locator("li.test[data-part='course_sets'] summary").focus()
    for _ in range(3):
        page.keyboard.press("Tab")
        if page.evaluate("document.activeElement.classList.contains('thumb')"):
            break
    assert page.evaluate("document.activeElement.classList.contains('thumb')")
    page.context.close()


def test_a_graded_page_weighs_at_most_300_kb_until_something_is_enlarged(chromium: Any, server: Any) -> None:
    report = upload(server, EXAMPLES / "wrong-cosine.vert")
    context = chromium.new_context(viewport=DESKTOP, locale="ja-JP")
    page = context.new_page()
    sizes: dict[str, int] = {}
    page.on("requestfinished", lambda r: sizes.__setitem__(r.url, r.sizes()["responseBodySize"]))
    page.goto(f"{server.url}/s/{report['id']}?lang=ja")
    pictures_arrived(page)
    page.wait_for_load_state("networkidle")
    for y in range(0, page.evaluate("document.body.scrollHeight") + 800, 600):  # every lazy picture comes in
        page.evaluate(f"window.scrollTo(0, {y})")
        page.wait_for_load_state("networkidle")
    assert any("size=120" in u for u in sizes) and any("size=320" in u for u in sizes)
    assert not any(u.endswith(".png") or "/preview" in u for u in sizes)  # full size only on request
    total = sum(sizes.values())
    assert total <= 300 * 1024, sorted(sizes.items(), key=lambda kv: -kv[1])[:8]
    context.close()


def test_the_animation_pauses_and_shows_the_reference_beside(chromium: Any, server: Any) -> None:
    report = upload(server, EXAMPLES / "ggsample10.vert")
    page = open_page(chromium, server, f"/s/{report['id']}", lang="en")
    toggle = page.locator("#preview-toggle")
    assert "Play" in toggle.inner_text()
    toggle.click()
    page.wait_for_function("() => !document.getElementById('preview-canvas').hidden", timeout=180000)
    page.wait_for_function(
        "() => document.getElementById('preview-toggle').getAttribute('aria-pressed') === 'true'"
    )
    frame = "() => document.getElementById('preview-canvas').toDataURL()"
    first = page.evaluate(frame)
    page.wait_for_function(f"(first) => ({frame})() !== first", arg=first)  # it plays
    toggle.click()
    assert toggle.get_attribute("aria-pressed") == "false" and "Play" in toggle.inner_text()
    paused = page.evaluate(frame)
    page.wait_for_timeout(1200)  # a paused animation must not move in the time of a frame (1 s)
    assert page.evaluate(frame) == paused
    width, height = page.evaluate(
        "[document.getElementById('preview-canvas').width, document.getElementById('preview-canvas').height]"
    )
    if width >= 2 * height:  # the engine draws yours beside the reference
        assert page.locator(".player-labels span").nth(1).is_visible()
    page.context.close()


# -- the right words for each state ------------------------------------------------


def test_each_state_has_its_own_words(chromium: Any, server: Any) -> None:
    runaway = runaway_source()
    page, english = watched_while_queued(chromium, server, runaway, runaway, ("ja", "en"))
    for watching in (page, english):
        watching.locator("[data-verdict='error']").wait_for(timeout=120000)  # it runs into the 3 s limit
    seen = dict(stages_seen(page))
    assert seen["running"] == "授業のフレームでシェーダを実行しています…"  # announced while it ran
    assert "scoring" not in seen  # it never got that far
    assert dict(stages_seen(english))["running"] == "Running your shader on the course's frames…"
    english.context.close()
    assert page.locator("[data-verdict='error']").count() == 1
    assert page.inner_text("#verdict-text") == "3 秒で停止"
    # no line is marked, so no sentence speaks of marked lines (the page once did)
    assert page.locator("#source .line.marked").count() == 0
    assert "印" not in page.inner_text("#result-body")
    assert "コンパイル" not in page.inner_text("#preview-section")
    assert "コンパイルできない" not in page.inner_text("#result-body")
    page.goto(page.url.replace("lang=ja", "lang=en"))
    assert page.inner_text("#verdict-text") == "Stopped after 3 s"
    assert "does not compile" not in page.inner_text("#result-body")
    assert "marked" not in page.inner_text("#result-body")
    page.context.close()

    rejected = upload(server, data=b"\xff\xfe\x00garbage")
    assert rejected["status"] == "rejected"
    page = open_page(chromium, server, f"/s/{rejected['id']}", lang="ja")
    assert page.inner_text("#verdict-text") == "受け付けられないファイル"
    assert "ファイルを受け付けなかった" in page.inner_text("#preview-none")
    page.context.close()

    broken = upload(server, CORPUS / "compile_xor.vert")
    page = open_page(chromium, server, f"/s/{broken['id']}", lang="ja")
    assert page.inner_text("#verdict-text") == "コンパイルエラー"
    assert "コンパイルできない" in page.inner_text("#preview-none")
    page.context.close()


@pytest.mark.parametrize(
    ("name", "content", "phrase"),
    [
        ("empty.vert", b"", "ファイルが空です"),
        ("picture.vert", b"\x89PNG\r\n\x1a\n" + bytes(200), "テキストファイルではありません（PNG）"),
        ("nul.vert", b"void main() {}\x00\x00", "テキストファイルではありません"),
        ("huge.vert", b"// " + b"x" * 70000, "上限の 65536 バイトを超えています"),
    ],
)
def test_the_form_refuses_files_that_are_no_shader(
    chromium: Any, server: Any, tmp_path: Path, name: str, content: bytes, phrase: str
) -> None:
    path = tmp_path / name
    path.write_bytes(content)
    page = open_page(chromium, server, "/", lang="ja", viewport=PHONE)
    posts: list[str] = []
    page.on("request", lambda r: posts.append(r.url) if r.method == "POST" else None)
    page.set_input_files("#file-input", str(path))
    page.click("#submit-button")
    alert = page.locator("#upload-error[role='alert']")
    alert.wait_for(state="visible")
    assert phrase in alert.inner_text()
    assert "/s/" not in page.url and posts == []  # no upload, no result page
    page.context.close()


# -- the verdict at once -----------------------------------------------------------


def test_the_verdict_arrives_by_events_with_the_stage_announced(chromium: Any, server: Any) -> None:
    page = open_page(chromium, server, "/", lang="ja")
    fetched: list[str] = []
    page.on("request", lambda r: fetched.append(r.url))
    page.set_input_files("#file-input", str(EXAMPLES / "wrong-cosine.vert"))
    page.fill("#student-input", "山田 花子")
    page.click("#submit-button")
    page.wait_for_url("**/s/*")
    verdict = page.locator("[data-verdict]")
    verdict.wait_for(timeout=60000)
    assert verdict.get_attribute("data-verdict") == "failed"
    assert page.locator("#live").get_attribute("aria-live") == "polite"
    submission = page.url.split("/s/")[1].split("?")[0]
    events = [u for u in fetched if u.startswith(f"{server.url}/s/{submission}/events")]
    polls = [u for u in fetched if u.split("?")[0] == f"{server.url}/api/submissions/{submission}"]
    if events:  # the page came up before the grade: it was sent, not polled for
        assert page.inner_text("#verdict-announcement") == "不合格"
    assert polls == []
    assert page.inner_text("#student-name") == "提出者: 山田 花子"
    page.context.close()


def test_a_pending_page_shows_its_stage_and_then_the_grade(chromium: Any, server: Any) -> None:
    # a slow shader of the same client grades first, so the upload waits its turn: queued first
    (page,) = watched_while_queued(
        chromium, server, (EXAMPLES / "ggsample10.vert").read_bytes(), SLOW_LOOP, ("en",)
    )
    stage = page.locator("#stage")
    page.locator("[data-verdict='passed']").wait_for(timeout=120000)
    assert page.inner_text("#verdict-announcement") == "PASSED"
    assert stage.is_hidden()
    seen = stages_seen(page)  # in order; the fast ones may pass between two looks
    assert seen[0] == ("queued", "Queued: waiting for a grader…")  # the job ahead was grading
    page.locator("li.card img[src]").first.wait_for(state="attached")  # the pictures come after
    page.context.close()


# -- history, names, stale links, favicon ------------------------------------------


def test_the_upload_page_lists_this_browsers_submissions(chromium: Any, server: Any) -> None:
    page = open_page(chromium, server, "/", lang="en")
    assert page.locator("#history-list li").count() == 0 and page.locator("#history-empty").is_visible()
    page.set_input_files("#file-input", str(EXAMPLES / "ggsample10.vert"))
    page.click("#submit-button")
    page.wait_for_url("**/s/*")
    page.locator("[data-verdict]").wait_for(timeout=60000)
    page.goto(f"{server.url}/?lang=en")
    item = page.locator("#history-list li").first
    assert "ggsample10.vert" in item.inner_text() and "PASSED 100/100" in item.inner_text()
    item.locator("a").click()
    page.locator("[data-verdict='passed']").wait_for()
    page.goto(f"{server.url}/?lang=en")
    page.click("#history-clear")
    assert page.locator("#history-list li").count() == 0
    page.context.close()


@pytest.mark.parametrize(
    ("lang", "title"), [("ja", "その提出は見つかりません"), ("en", "No such submission")]
)
def test_an_unknown_id_gets_a_page_in_the_chosen_language(
    chromium: Any, server: Any, lang: str, title: str
) -> None:
    response = HTTP.get(f"{server.url}/s/0000000000000000000000?lang={lang}")
    assert response.status_code == 404 and response.headers["content-type"].startswith("text/html")
    page = open_page(chromium, server, "/s/0000000000000000000000", lang=lang)
    assert page.inner_text("h1") == title
    assert page.locator("html").get_attribute("lang") == lang
    page.context.close()


def test_favicon_and_a_styled_submit_button(chromium: Any, server: Any) -> None:
    icon = HTTP.get(f"{server.url}/favicon.ico")
    assert icon.status_code == 200 and icon.content[:4] == b"\x00\x00\x01\x00"  # an ICO file
    page = open_page(chromium, server, "/", lang="ja")
    assert page.locator("link[rel='icon']").count() == 1
    background = page.locator("#submit-button").evaluate("b => getComputedStyle(b).backgroundColor")
    assert background not in ("rgb(239, 239, 239)", "rgba(0, 0, 0, 0)", "rgb(255, 255, 255)")
    page.context.close()


# -- Japanese throughout, and no inline script or style (strict CSP) -------------

# What a Japanese page may show in Latin letters: code and the slide's symbols.
_CODE_WORDS = re.compile(
    r"gl_Position|mc|pv|sh|idiff|kdiff|nv|mg|mw|normalize|dot|max|vec[34]|mat4|JSON|SH|UTC|GLSL|"
    r"ggsample10|L\d+|[xyzlnERGB]|k\d|English"
)


@pytest.mark.parametrize("shader", [EXAMPLES / "wrong-cosine.vert", CORPUS / "compile_xor.vert"])
def test_the_japanese_page_has_no_english_fragments(chromium: Any, server: Any, shader: Path) -> None:
    report = upload(server, shader)
    page = open_page(chromium, server, f"/s/{report['id']}", lang="ja")
    shown = page.evaluate(
        "() => Array.from(document.querySelectorAll('header, #verdict, #parts-section summary,"
        " #parts-section .note, .card-head, .card-error, #diagnoses .message, #source .marker, h2,"
        " .note, figcaption, button, .meta, .links')).map(e => e.innerText).join('\\n')"
    )
    for proper in {f["set"] for f in report["frames"]} | {report["file"]}:
        shown = shown.replace(proper, "")  # the course's set names and the file's name stay as they are
    shown = re.sub(r"'[^']*'|「[^」]*」", "", shown)  # quoted code ('^', 'x * x', 「e」)
    words = re.findall(r"[A-Za-z_][A-Za-z0-9_]*", shown)
    english = [w for w in words if not _CODE_WORDS.fullmatch(w)]
    assert english == [], english
    page.context.close()


def test_pages_have_no_inline_script_or_style(server: Any) -> None:
    report = upload(server, EXAMPLES / "wrong-cosine.vert")
    for path in ("/", f"/s/{report['id']}", "/s/unknown"):
        answer = HTTP.get(f"{server.url}{path}")
        html = answer.text
        # the inline styles are the pages' own sheets, each under this answer's CSP nonce
        nonce = re.search(r"'nonce-([^']+)'", answer.headers["content-security-policy"])
        assert nonce is not None
        assert html.count("<style") == html.count(f'<style nonce="{nonce.group(1)}">') >= 1
        assert " style=" not in html
        for tag in re.findall(r"<script[^>]*>", html):
            assert "src=" in tag or 'type="application/json"' in tag, tag
        assert "javascript:" not in html and not re.search(r" on[a-z]+=", html)


def test_screenshots_phone_and_desktop_in_both_languages(chromium: Any, server: Any, tmp_path: Path) -> None:
    """Draws the pictures of docs/screenshots/ (GRADER_SCREENSHOTS=docs/screenshots to refresh them)."""
    report = upload(server, EXAMPLES / "wrong-cosine.vert", student="s0001")
    target = Path(os.environ.get("GRADER_SCREENSHOTS") or tmp_path)
    target.mkdir(parents=True, exist_ok=True)
    for lang in ("ja", "en"):
        for device, viewport in (("phone", PHONE), ("desktop", DESKTOP)):
            page = open_page(chromium, server, f"/s/{report['id']}", lang=lang, viewport=viewport)
            settled(page)
            page.screenshot(path=str(target / f"result-{lang}-{device}.png"), full_page=False)
            assert no_horizontal_scroll(page)
            page.context.close()
    for name in ("result-ja-phone.png", "result-en-desktop.png"):
        assert (target / name).stat().st_size > 10_000


STRICT_CSP = (
    "default-src 'none'; script-src 'self'; style-src 'self' 'nonce-{nonce}'; img-src 'self' blob:; "
    "connect-src 'self'; form-action 'self'; base-uri 'none'; frame-ancestors 'none'"
)


def test_the_pages_work_under_a_strict_content_security_policy(chromium: Any, server: Any) -> None:
    """Every response gets a strict CSP (as the service's security headers will send);
    the whole flow runs without one violation."""
    context = chromium.new_context(viewport=PHONE, locale="ja-JP")
    violations: list[str] = []

    def with_csp(route: Any) -> None:
        if route.request.resource_type != "document":  # a policy binds the document that carries it
            route.continue_()
            return
        response = route.fetch()
        # the page's own nonce (its inline stylesheet): nothing else inline passes
        found = re.search(r"'nonce-([^']+)'", response.headers.get("content-security-policy", ""))
        strict = STRICT_CSP.format(nonce=found.group(1) if found else "none")
        headers = {**response.headers, "content-security-policy": strict}
        route.fulfill(response=response, headers=headers)

    context.route("**/*", with_csp)
    page = context.new_page()
    page.on("console", lambda m: violations.append(m.text) if "Content Security Policy" in m.text else None)
    page.goto(f"{server.url}/?lang=ja")
    page.set_input_files("#file-input", str(EXAMPLES / "wrong-cosine.vert"))
    page.click("#submit-button")
    page.wait_for_url("**/s/*")
    page.locator("[data-verdict='failed']").wait_for(timeout=120000)
    pictures_arrived(page)
    page.locator("li.test[data-part='course_sets'] button.thumb").first.click()
    assert page.locator("#lightbox").is_visible()
    page.keyboard.press("Escape")
    page.locator(".diagnosis a.line-link").first.click()
    page.goto(f"{server.url}/?lang=ja")
    assert page.locator("#history-list li").count() >= 1  # the history script ran too
    assert violations == []
    context.close()
