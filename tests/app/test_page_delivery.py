"""How pages travel and fail (issue 22): errors as pages for a browser and JSON for a
script, compressed answers, static files cached a year under versioned names, the source
view's colours readable, and engine codes never shown raw to an instructor."""

from __future__ import annotations

import asyncio
import hashlib
import re
from collections.abc import Callable
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from markupsafe import escape
from starlette.requests import Request

from app.views.contrast import contrast
from app.views.diagnosis_names import diagnosis_name, status_name
from app.views.templating import STATIC, breakable
from grader import Diagnosis, Text
from tests.utils.web import AUTH, EXAMPLES, TOKEN

HTML = {"Accept": "text/html,application/xhtml+xml,application/xml;q=0.9,*/*;q=0.8"}
YEAR = "max-age=31536000"


@pytest.fixture(scope="module")
def own(make_local_client: Callable[..., TestClient]) -> TestClient:
    return make_local_client()


def _login(client: TestClient) -> None:
    response = client.post("/instructor/login", data={"token": TOKEN}, follow_redirects=False)
    assert response.status_code == 303, response.text


# -- errors ---------------------------------------------------------------------------


def test_an_unknown_address_is_a_page_for_a_browser_and_json_for_a_script(own: TestClient) -> None:
    page = own.get("/no/such/page?lang=ja", headers=HTML)
    assert page.status_code == 404 and page.headers["content-type"].startswith("text/html")
    assert '<html lang="ja">' in page.text and "ページが見つかりません" in page.text
    assert 'href="/?lang=ja"' in page.text  # a way back
    assert re.search(r'<style nonce="[^"]+">', page.text) and ".skip-link" in page.text  # the service's look
    assert page.headers["cache-control"] == "no-store"
    assert "frame-ancestors 'none'" in page.headers["content-security-policy"]
    english = own.get("/instructor/no-such-page?lang=en", headers=HTML)
    assert english.status_code == 404 and "Page not found" in english.text
    assert 'href="/instructor/batches?lang=en"' in english.text and "Back to the batches" in english.text
    script = own.get("/no/such/page")  # no text/html in Accept: the JSON as before
    assert script.status_code == 404 and script.json()["error"]["code"] == "http_error"
    fetched = own.get("/no/such/page", headers={"Accept": "*/*"})
    assert fetched.headers["content-type"].startswith("application/json")


def test_a_refused_form_is_a_page_with_its_message_and_a_way_back(own: TestClient) -> None:
    empty = own.post("/api/submissions?lang=en", headers=HTML)  # no file: 422
    assert empty.status_code == 422 and empty.headers["content-type"].startswith("text/html")
    assert "This could not be used" in empty.text and "Missing field: file" in empty.text
    _login(own)
    files = [("files", ("a.vert", (EXAMPLES / "ggsample10.vert").read_bytes()))]
    batch = own.post("/api/batches", files=files, headers=AUTH).json()["id"]
    came_from = f"{own.base_url}/instructor/batches/{batch}"
    wrong = own.post(  # "Fill worksheet" with a file that is no worksheet, from the batch's page
        f"/api/batches/{batch}/moodle-worksheet?lang=ja",
        files={"worksheet": ("notes.csv", b"\x00\x01 not a worksheet")},
        headers={**HTML, "Referer": came_from},
    )
    assert 400 <= wrong.status_code < 500 and wrong.headers["content-type"].startswith("text/html")
    assert '<html lang="ja">' in wrong.text
    assert f'id="error-back" class="button primary" href="/instructor/batches/{batch}"' in wrong.text
    message = re.search(r'<p id="error-message">(.*?)</p>', wrong.text, re.S)
    assert message is not None and message.group(1).strip()  # the JSON's message, in Japanese
    as_json = own.post(
        f"/api/batches/{batch}/moodle-worksheet",
        files={"worksheet": ("notes.csv", b"\x00\x01 not a worksheet")},
    )
    assert as_json.status_code == wrong.status_code
    assert str(escape(as_json.json()["error"]["message_ja"])) in wrong.text
    own.cookies.clear()


def test_a_failure_of_ours_is_a_page_too(own: TestClient) -> None:
    """The 500 handler (Starlette calls it outside every middleware) makes a page as well."""
    handler = own.app.exception_handlers[Exception]  # type: ignore[attr-defined]
    scope = {
        "type": "http",
        "method": "GET",
        "path": "/s/x",
        "query_string": b"lang=en",
        "headers": [(b"accept", HTML["Accept"].encode()), (b"host", b"testserver")],
        "scheme": "http",
        "server": ("testserver", 80),
        "app": own.app,
    }
    response = asyncio.run(handler(Request(scope), RuntimeError("a bug")))
    assert response.status_code == 500 and response.headers["content-type"].startswith("text/html")
    body = bytes(response.body).decode()
    assert "Something went wrong on our side" in body and "not your mistake" in body
    assert response.headers["x-content-type-options"] == "nosniff"  # the handler's headers kept


# -- on the wire ----------------------------------------------------------------------


def test_answers_are_compressed_for_a_client_that_accepts_it(own: TestClient) -> None:
    page = own.get("/?lang=en", headers={"Accept-Encoding": "gzip"})
    assert page.headers["content-encoding"] == "gzip" and "<html" in page.text  # httpx unzips
    assert "accept-encoding" in page.headers["vary"].lower()
    css = own.get("/static/style.css", headers={"Accept-Encoding": "gzip"})
    assert css.headers["content-encoding"] == "gzip"
    plain = own.get("/?lang=en", headers={"Accept-Encoding": "identity"})
    assert "content-encoding" not in plain.headers and plain.text == page.text.replace(
        _nonce(page.text), _nonce(plain.text)
    )


def _nonce(text: str) -> str:
    found = re.search(r'nonce="([^"]+)"', text)
    return found.group(1) if found else "\x00"


def _version_of(name: str) -> str:
    return hashlib.sha256((STATIC / name).read_bytes()).hexdigest()[:12]


def test_no_stylesheet_holds_up_the_first_paint(own: TestClient) -> None:
    """Lighthouse's render-blocking CSS: the pages' style rides inline under the request's
    CSP nonce, and the source's colours load as media=print until the page's script runs."""
    source = own.post("/api/submissions?wait=true", files={"file": ("a.vert", b"void main() {}\n")})
    for path in ("/?lang=ja", f"/s/{source.json()['id']}?lang=en", "/instructor/login", "/no/such/page"):
        page = own.get(path, headers={"Accept": "text/html"})
        head = page.text.split("</head>")[0]
        head_outside_noscript = re.sub(r"<noscript>.*?</noscript>", "", head, flags=re.S)
        for link in re.findall(r"<link[^>]*rel=\"stylesheet\"[^>]*>", head_outside_noscript):
            assert 'media="print"' in link, (path, link)
        policy = page.headers["content-security-policy"]
        styles = re.findall(r'<style nonce="([^"]+)">', page.text)
        assert styles and all(f"'nonce-{nonce}'" in policy for nonce in styles), path


def test_static_files_are_named_by_content_and_cached_a_year(own: TestClient) -> None:
    page = own.get("/?lang=en").text
    links = re.findall(r'"(/static/([\w.]+)\?v=([0-9a-f]{12}))"', page)
    assert {name for _url, name, _v in links} >= {"upload.js", "history.js", "favicon.svg"}
    assert (STATIC / "style.css").read_text(encoding="utf-8") in page  # inlined: nothing to wait on
    links.append(("/static/style.css?v=" + _version_of("style.css"), "style.css", _version_of("style.css")))
    for url, name, version in links:
        assert version == hashlib.sha256((STATIC / name).read_bytes()).hexdigest()[:12]
        answer = own.get(url)
        assert answer.status_code == 200
        assert YEAR in answer.headers["cache-control"] and "immutable" in answer.headers["cache-control"]
    bare = own.get("/static/style.css")
    assert bare.headers["cache-control"] == "no-cache" and "etag" in bare.headers
    source = own.post("/api/submissions?wait=true", files={"file": ("a.vert", b"void main() {}\n")})
    result = own.get(f"/s/{source.json()['id']}?lang=en").text
    highlight = re.search(r'href="(/assets/highlight\.css\?v=[0-9a-f]{12})"', result)
    assert highlight is not None and YEAR in own.get(highlight.group(1)).headers["cache-control"]


def test_every_token_colour_reads_on_every_source_line(own: TestClient) -> None:
    """axe-core flagged pygments' comments (2.93:1) and numbers (3.24:1) on every result page."""
    css = own.get("/assets/highlight.css").text
    colours = re.findall(r"(?<![-\w])color: #([0-9a-fA-F]{6})", css)
    assert len(colours) > 10
    lines = [(0xFF, 0xFF, 0xFF), (0xFD, 0xE7, 0xE6), (0xFF, 0xF4, 0xD6), (0xEE, 0xF4, 0xFF)]  # style.css
    for colour in colours:
        rgb = (int(colour[0:2], 16), int(colour[2:4], 16), int(colour[4:6], 16))
        assert min(contrast(rgb, line) for line in lines) >= 4.5, colour
    assert "background-color" in css or "color: #" in css


def test_gzip_keeps_the_event_stream_unbuffered(own: TestClient) -> None:
    sent = own.post("/api/submissions?wait=true", files={"file": ("a.vert", b"void main() {}\n")})
    with own.stream("GET", f"/s/{sent.json()['id']}/events", headers={"Accept-Encoding": "gzip"}) as events:
        assert events.headers["content-type"].startswith("text/event-stream")
        assert "content-encoding" not in events.headers


# -- what an instructor reads -----------------------------------------------------------


def test_codes_are_named_in_the_readers_language() -> None:
    known = Diagnosis.of("compile_error", "error", Text("x", "x"))
    assert (
        diagnosis_name(known, "en") == "Does not compile"
        and diagnosis_name(known, "ja") == "コンパイルエラー"
    )
    said = Text("The loop never ends. Add a bound.", "ループが終わりません。上限を")
    unknown = Diagnosis.of("brand_new_code", "error", said)
    assert diagnosis_name(unknown, "en") == "The loop never ends"
    assert diagnosis_name(unknown, "ja") == "ループが終わりません"
    assert (
        status_name("compile_error", "ja") == "コンパイルエラー"
        and status_name("zzz", "en") == "other result"
    )


def test_file_names_break_only_between_their_words() -> None:
    assert str(breakable("ggsample10.vert")) == "ggsample10.<wbr>vert"
    assert str(breakable("Watanabe_Taro-ggsample10.vert")) == "Watanabe_<wbr>Taro-<wbr>ggsample10.<wbr>vert"
    assert str(breakable("<b>.vert")) == "&lt;b&gt;.<wbr>vert"


def test_the_test_reads_the_shipped_static_folder() -> None:
    assert (STATIC / "style.css").is_file() and Path(STATIC).name == "static"
