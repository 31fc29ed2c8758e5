"""The instructor's area over HTTP: login and its cookie, the batch list, the batch page's
data (charts, similar pairs), cross-site refusal.  Each test has an app of its own: a
logged-in client keeps its cookie, which must not leak into the shared client's tests."""

from __future__ import annotations

import time
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from itsdangerous import TimestampSigner

from app.auth import session
from tests.utils.web import AUTH, EXAMPLES, TOKEN, wait_batch

SIMILAR = Path(__file__).resolve().parent / "similar"
HTML = {"Accept": "text/html,application/xhtml+xml"}


def login(client: TestClient) -> None:
    response = client.post("/instructor/login", data={"token": TOKEN}, follow_redirects=False)
    assert response.status_code == 303, response.text


def upload(client: TestClient, names: dict[str, bytes], headers: dict[str, str] | None = None) -> str:
    files = [("files", (name, data)) for name, data in names.items()]
    response = client.post("/api/batches", files=files, headers=headers if headers is not None else AUTH)
    assert response.status_code == 202, response.text
    batch_id: str = response.json()["id"]
    return batch_id


@pytest.fixture(scope="module")
def own(make_local_client: Callable[..., TestClient]) -> TestClient:
    """An app of this module's own, with one graded batch: three correct shaders (two of them
    one text with renamed names) and a compile error."""
    return make_local_client()


@pytest.fixture(scope="module")
def graded_batch(own: TestClient) -> str:
    batch_id = upload(
        own,
        {
            "polynomial.vert": (SIMILAR / "polynomial.vert").read_bytes(),
            "polynomial-renamed.vert": (SIMILAR / "polynomial-renamed.vert").read_bytes(),
            "matrix-form.vert": (SIMILAR / "matrix-form.vert").read_bytes(),
            "xor.vert": (EXAMPLES / "wrong-xor.vert").read_bytes(),
        },
    )
    wait_batch(own, batch_id)
    return batch_id


# -- login ----------------------------------------------------------------------------


def test_pages_send_a_browser_to_the_login_form_and_others_get_401(own: TestClient) -> None:
    own.cookies.clear()
    redirect = own.get("/instructor/batches", headers=HTML, follow_redirects=False)
    assert redirect.status_code == 303
    assert redirect.headers["location"] == "/instructor/login?next=/instructor/batches"
    plain = own.get("/instructor/batches", follow_redirects=False)
    assert plain.status_code == 401
    assert plain.json()["error"]["code"] == "unauthorized" and plain.json()["error"]["message_ja"]
    assert own.get("/instructor/login").status_code == 200


def test_login_sets_a_signed_httponly_strict_cookie_and_logout_ends_it(own: TestClient) -> None:
    own.cookies.clear()
    response = own.post(
        "/instructor/login",
        data={"token": TOKEN, "next": "/instructor/batches/abc"},
        follow_redirects=False,
    )
    assert response.status_code == 303
    assert response.headers["location"] == "/instructor/batches/abc"
    cookie = response.headers["set-cookie"]
    attributes = {part.strip().split("=")[0].lower() for part in cookie.split(";")}
    assert {"httponly", "max-age", "path", "samesite"} <= attributes
    assert "samesite=strict" in cookie.lower()
    value = own.cookies[session.COOKIE]
    assert TOKEN not in value and session.is_valid(value, TOKEN)
    assert own.get("/instructor/batches", follow_redirects=False).status_code == 200
    assert own.get("/api/batches").status_code == 200  # the cookie stands in for the bearer token

    out = own.post("/instructor/logout", follow_redirects=False)
    assert out.status_code == 303 and out.headers["location"] == "/instructor/login"
    assert session.COOKIE not in own.cookies
    assert own.get("/instructor/batches", follow_redirects=False).status_code == 401
    assert own.get("/api/batches").status_code == 401


def test_wrong_token_sets_no_cookie(own: TestClient) -> None:
    own.cookies.clear()
    response = own.post("/instructor/login", data={"token": TOKEN + "x"}, follow_redirects=False)
    assert response.status_code == 401
    assert "set-cookie" not in response.headers
    assert 'id="login-error"' in response.text
    assert own.post("/instructor/login", data={}, follow_redirects=False).status_code == 422


def test_login_redirects_only_inside_the_instructor_area(own: TestClient) -> None:
    own.cookies.clear()
    for target in ("https://evil.example/", "//evil.example/instructor/", "/api/sets", "/instructor\\x"):
        response = own.post(
            "/instructor/login", data={"token": TOKEN, "next": target}, follow_redirects=False
        )
        assert response.headers["location"] == "/instructor/batches", target
    own.cookies.clear()


def test_tampered_expired_and_foreign_cookies_are_refused(own: TestClient) -> None:
    own.cookies.clear()
    login(own)
    good = own.cookies[session.COOKIE]
    sid = session.session_id(good, TOKEN)
    payload, stamp, signature = good.rsplit(".", 2)
    forged = [
        f"{payload}.{stamp}.{signature[:-2]}AA",  # the signature changed
        "eyJyb2xlIjoiYWRtaW4ifQ." + f"{stamp}.{signature}",  # the claim changed
        session.issue("another installation's token", str(sid)),
        session.issue(TOKEN, "a session never opened"),  # signed, but no such session
    ]

    class SignedLongAgo(TimestampSigner):
        def get_timestamp(self) -> int:
            return int(time.time()) - session.MAX_AGE_S - 60

    old = session._serializer(TOKEN)
    old.signer = SignedLongAgo
    forged.append(old.dumps({"role": "instructor", "sid": sid}))
    for value in forged[:3] + forged[4:]:
        assert not session.is_valid(value, TOKEN)
    for value in forged:
        own.cookies.clear()
        own.cookies.set(session.COOKIE, value)
        assert own.get("/instructor/batches", follow_redirects=False).status_code == 401
        assert own.get("/api/batches").status_code == 401
    own.cookies.clear()
    own.cookies.set(session.COOKIE, good)
    assert own.get("/api/batches").status_code == 200
    own.cookies.clear()


def test_a_cross_site_post_with_the_cookie_is_refused(own: TestClient, graded_batch: str) -> None:
    own.cookies.clear()
    login(own)
    before = own.get(f"/api/batches/{graded_batch}").json()["regrades"]
    for headers in ({"Sec-Fetch-Site": "cross-site"}, {"Sec-Fetch-Site": "same-site"},
                    {"Origin": "http://evil.example"}, {"Origin": "null"}):  # fmt: skip
        refused = own.post(f"/api/batches/{graded_batch}/regrade", headers=headers)
        assert refused.status_code == 403, headers
        assert refused.json()["error"]["code"] == "cross_site"
    assert own.get(f"/api/batches/{graded_batch}").json()["regrades"] == before
    # the page's own request (same origin) goes through
    same = own.post(
        f"/api/batches/{graded_batch}/regrade",
        headers={"Sec-Fetch-Site": "same-origin", "Origin": "http://testserver"},
    )
    assert same.status_code == 202
    wait_batch(own, graded_batch)
    own.cookies.clear()


def test_bearer_token_still_works_without_a_cookie(own: TestClient) -> None:
    own.cookies.clear()
    assert own.get("/api/batches", headers=AUTH).status_code == 200
    assert own.get("/api/batches", headers={"Authorization": "Bearer nope"}).status_code == 403
    assert own.get("/api/batches").status_code == 401


# -- batches --------------------------------------------------------------------------


def test_batch_list_is_newest_first_with_counts(make_local_client: Callable[..., TestClient]) -> None:
    client = make_local_client()
    assert client.get("/api/batches", headers=AUTH).json() == []
    correct = (EXAMPLES / "ggsample10.vert").read_bytes()
    xor = (EXAMPLES / "wrong-xor.vert").read_bytes()
    first = upload(client, {"a.vert": correct, "b.vert": xor})
    second = upload(client, {"c.vert": correct})
    wait_batch(client, first)
    wait_batch(client, second)
    listed = client.get("/api/batches", headers=AUTH).json()
    assert [b["id"] for b in listed] == [second, first]
    keys = ("status", "total", "done", "passed", "failed", "queued", "running")
    assert {k: listed[1][k] for k in keys} == {
        "status": "done", "total": 2, "done": 2, "passed": 1, "failed": 1, "queued": 0, "running": 0,
    }  # fmt: skip
    assert listed[0]["links"]["page"].endswith(f"/instructor/batches/{second}")
    login(client)
    page = client.get("/instructor/batches").text
    assert page.index(f'data-id="{second}"') < page.index(f'data-id="{first}"')


def test_batch_page_shows_rows_diagnosis_and_pairs(own: TestClient, graded_batch: str) -> None:
    own.cookies.clear()
    login(own)
    page = own.get(f"/instructor/batches/{graded_batch}?lang=en").text
    for name in ("polynomial.vert", "polynomial-renamed.vert", "matrix-form.vert", "xor.vert"):
        assert name in page
    # the XOR file's main diagnosis and status by name, in the page's language, never as codes
    assert "<summary>Does not compile</summary>" in page and "· does not compile</td>" in page
    assert ">compile_error" not in page and "compile_error<" not in page
    ja = own.get(f"/instructor/batches/{graded_batch}?lang=ja").text
    assert "<summary>コンパイルエラー</summary>" in ja
    similar = own.get(f"/instructor/batches/{graded_batch}/similar?lang=en").text
    assert similar.count('class="pair"') == 1 and "polynomial-renamed.vert" in similar
    everything = own.get(f"/instructor/batches/{graded_batch}/similar?min=0&lang=en").text
    assert everything.count('class="pair"') > 1
    rows = own.get(f"/instructor/batches/{graded_batch}/rows?lang=en").text
    assert rows.count("<tr") == 4 and 'data-verdict="failed"' in rows
    own.cookies.clear()


def test_pages_of_an_unknown_batch_are_404(own: TestClient) -> None:
    own.cookies.clear()
    login(own)
    assert own.get("/instructor/batches/nope").status_code == 404
    assert own.get("/api/batches/nope/similar").status_code == 404
    assert own.get("/api/batches/" + "x" * 100 + "/scores.svg").status_code == 404
    own.cookies.clear()


# -- similar submissions -------------------------------------------------------------


def _pairs(client: TestClient, batch_id: str, minimum: float | None = None) -> list[dict[str, Any]]:
    query = "" if minimum is None else f"?min={minimum}"
    response = client.get(f"/api/batches/{batch_id}/similar{query}", headers=AUTH)
    assert response.status_code == 200, response.text
    pairs: list[dict[str, Any]] = response.json()
    return pairs


def test_renamed_copy_is_paired_and_the_independent_shader_is_not(own: TestClient, graded_batch: str) -> None:
    pairs = _pairs(own, graded_batch)
    assert len(pairs) == 1
    pair = pairs[0]
    assert {pair["file_a"], pair["file_b"]} == {"polynomial.vert", "polynomial-renamed.vert"}
    assert pair["similarity"] >= 0.9
    assert set(pair) == {"a", "b", "similarity", "file_a", "file_b", "participant_a", "participant_b",
                         "name_a", "name_b", "class_median", "unusual", "shared_comments",
                         "same_mistake"}  # fmt: skip
    items = own.get(f"/api/batches/{graded_batch}/results.json", headers=AUTH).json()["results"]
    ids = {row["file"]: row["submission_id"] for row in items}
    assert {pair["a"], pair["b"]} == {ids["polynomial.vert"], ids["polynomial-renamed.vert"]}
    everything = _pairs(own, graded_batch, 0.0)
    assert all(p["similarity"] < 0.8 for p in everything if "matrix-form.vert" in (p["file_a"], p["file_b"]))
    values = [p["similarity"] for p in everything]
    assert values == sorted(values, reverse=True)


def test_similar_threshold_is_validated(own: TestClient, graded_batch: str) -> None:
    for bad in ("2", "-0.1", "x"):
        response = own.get(f"/api/batches/{graded_batch}/similar?min={bad}", headers=AUTH)
        assert response.status_code == 422
        assert response.json()["error"]["code"] == "invalid_request"


def test_diff_of_a_pair_is_side_by_side_and_escaped(make_local_client: Callable[..., TestClient]) -> None:
    client = make_local_client()
    text = (SIMILAR / "polynomial.vert").read_bytes()
    batch_id = upload(client, {"<b>a</b>.vert": text, "b.vert": text.replace(b"irradiance", b"e")})
    pair = _pairs(client, batch_id)[0]
    login(client)
    diff = client.get(f"/instructor/batches/{batch_id}/diff?a={pair['a']}&b={pair['b']}").text
    assert 'class="diff"' in diff
    assert diff.count('<tr class="diff_row') >= 40  # every line of both, side by side
    assert '<span class="diff_chg">irradianc</span>e' in diff  # the changed name is marked
    assert 'tr class="diff_row changed"' in diff and "data-fallback" not in diff  # aligned, not line by line
    assert "<b>a</b>" not in diff and "&lt;b&gt;a&lt;/b&gt;.vert" in diff
    other = client.get(f"/instructor/batches/{batch_id}/diff?a={pair['a']}&b=elsewhere")
    assert other.status_code == 404


# -- charts ---------------------------------------------------------------------------


def test_charts_are_svg_with_the_batchs_codes(own: TestClient, graded_batch: str) -> None:
    scores = own.get(f"/api/batches/{graded_batch}/scores.svg?lang=ja", headers=AUTH)
    assert scores.status_code == 200 and scores.headers["content-type"].startswith("image/svg+xml")
    root = ET.fromstring(scores.content)
    assert root.tag.endswith("svg")
    text = scores.content.decode()
    assert "得点" in text and "合格" in text  # labels stay text, in the page's language
    assert "script-src" not in scores.headers["content-security-policy"]  # no script may run in it
    codes = own.get(f"/api/batches/{graded_batch}/codes.svg?lang=en", headers=AUTH).content.decode()
    ET.fromstring(codes)
    # each submission's main diagnosis by its name in the page's language, never the raw code
    assert "Does not compile" in codes and "compile_error" not in codes
    assert "Point light" not in codes
    codes_ja = own.get(f"/api/batches/{graded_batch}/codes.svg?lang=ja", headers=AUTH).content.decode()
    assert "コンパイルエラー" in codes_ja
    own.cookies.clear()
    assert own.get(f"/api/batches/{graded_batch}/codes.svg").status_code == 401
