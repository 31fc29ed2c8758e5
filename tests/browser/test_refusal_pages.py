"""A refusal made before the route runs (the body limit's 413, the instructor token's 401)
is a page in the reader's language with a way back when a browser page sent the form,
and the same JSON as before for an API client (issue 22)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.utils.web import LiveServer

pytestmark = pytest.mark.browser

HEADINGS = {"ja": "ファイルが大きすぎます", "en": "The file is too large"}


@pytest.mark.parametrize(("width", "lang"), [(390, "ja"), (1366, "en")])
def test_a_too_large_upload_from_the_page_is_a_page_with_a_way_back(
    chromium: Any, server: LiveServer, tmp_path: Path, width: int, lang: str
) -> None:
    axe_module = pytest.importorskip("axe_playwright_python.sync_playwright", reason="pip install .[test]")
    huge = tmp_path / "ggsample10.vert"
    huge.write_bytes(b"// " + b"x" * (300 * 1024) + b"\n")
    # Without its script the form posts itself, as when upload.js did not load (scripts
    # stay on for axe-core, which runs in the page)
    context = chromium.new_context(viewport={"width": width, "height": 844}, locale=f"{lang}-JP")
    context.route("**/upload*.js*", lambda route: route.abort())
    page = context.new_page()
    page.goto(f"{server.url}/?lang={lang}")
    page.set_input_files("#file-input", str(huge))
    with page.expect_navigation():
        page.click("#submit-button")
    page.wait_for_selector("#error-page")
    assert page.get_attribute("#error-page", "data-status") == "413"
    assert page.get_attribute("html", "lang") == lang
    assert page.inner_text("#error-page h1") == HEADINGS[lang]
    message = page.inner_text("#error-message")
    assert ("64 KiB" in message or "65536" in message or "64" in message) and "{" not in message
    assert page.get_attribute("#error-back", "href") == f"/?lang={lang}"  # where the form was
    found = axe_module.Axe().run(page).response["violations"]
    assert found == [], [(v["id"], [n["target"] for n in v["nodes"][:3]]) for v in found]
    page.click("#error-back")
    page.wait_for_selector("#upload-form")
    context.close()


def test_api_clients_keep_the_json_and_a_page_gets_html(server: LiveServer) -> None:
    body = b"x" * (300 * 1024)
    with httpx.Client(base_url=server.url, timeout=60.0) as client:
        as_api = client.post("/api/submissions", files={"file": ("a.vert", body)})
        assert as_api.status_code == 413 and as_api.json()["error"]["code"] == "too_large"
        as_page = client.post(
            "/api/submissions",
            files={"file": ("a.vert", body)},
            headers={"Accept": "text/html,application/xhtml+xml", "Accept-Language": "ja"},
        )
        assert as_page.status_code == 413 and as_page.headers["content-type"].startswith("text/html")
        assert 'lang="ja"' in as_page.text and HEADINGS["ja"] in as_page.text
        assert as_page.headers["connection"] == "close"  # and nothing more of the body is read
        # the instructor token's refusal, checked on the headers before the body
        no_token = client.post(
            "/api/batches", files={"files": ("a.vert", b"void main() {}")}, headers={"Accept": "text/html"}
        )
        assert no_token.status_code == 401 and 'id="error-page"' in no_token.text
        assert client.post("/api/batches", files={"files": ("a.vert", b"x")}).json()["error"]["code"]
