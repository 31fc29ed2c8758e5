"""Instructor sessions and brute force (issue 24, item 5), against a real uvicorn: logout
ends a session server-side (a copied cookie replays to 401), a new token ends them all,
wrong tokens are throttled per address and in all (429 with Retry-After) while the right
one keeps working elsewhere, X-Forwarded-Host counts only from a trusted proxy, and a
cross-site request cannot log anyone out."""

from __future__ import annotations

from pathlib import Path

import httpx

from app.auth.session import COOKIE
from tests.utils.web import AUTH, HTTP, TOKEN, LiveServer

HTML = {"Accept": "text/html"}


def _logged_in(server: LiveServer, headers: dict[str, str] | None = None) -> httpx.Client:
    client = httpx.Client(base_url=server.url, timeout=30, headers=headers or {})
    answer = client.post("/instructor/login", data={"token": TOKEN}, follow_redirects=False)
    assert answer.status_code == 303, answer.text
    assert client.get("/api/batches").status_code == 200
    return client


def _replayed(server: LiveServer, cookie: str) -> int:
    return HTTP.get(f"{server.url}/api/batches", cookies={COOKIE: cookie}, timeout=30).status_code


def test_logout_revokes_the_session_and_a_new_token_ends_them_all(tmp_path: Path) -> None:
    data = tmp_path / "sessions"
    server = LiveServer(data, GRADER_WORKERS="1").start()
    try:
        leaving, staying = _logged_in(server), _logged_in(server)
        copied = leaving.cookies[COOKIE]
        out = leaving.post("/instructor/logout", follow_redirects=False)
        assert out.status_code == 303
        assert _replayed(server, copied) == 401  # the stolen copy is dead too
        page = HTTP.get(f"{server.url}/instructor/batches", cookies={COOKIE: copied}, headers=HTML,
                         follow_redirects=False, timeout=30)  # fmt: skip
        assert page.status_code == 303 and page.headers["location"].startswith("/instructor/login")
        assert staying.get("/api/batches").status_code == 200  # another session is its own
        kept = staying.cookies[COOKIE]
    finally:
        server.stop()
    restarted = LiveServer(data, GRADER_WORKERS="1", GRADER_INSTRUCTOR_TOKEN=TOKEN + "-rotated").start()
    try:
        assert _replayed(restarted, kept) == 401
    finally:
        restarted.stop()


def _as(address: str, token: str) -> dict[str, str]:
    return {"X-Forwarded-For": address, "Authorization": f"Bearer {token}"}


def test_wrong_tokens_are_throttled_per_address_and_in_all(tmp_path: Path) -> None:
    server = LiveServer(
        tmp_path / "throttle",
        GRADER_WORKERS="1",
        GRADER_TRUSTED_PROXIES="127.0.0.1",
        GRADER_LOGIN_FAILURES_PER_ADDRESS="3",
        GRADER_LOGIN_FAILURES_OVERALL="8",
    ).start()
    wrong = TOKEN + "x"
    try:
        with httpx.Client(base_url=server.url, timeout=30) as client:
            assert client.get("/api/batches", headers=_as("198.51.100.2", TOKEN)).status_code == 200
            # Bearer: three wrong from one address, then 429 for it, the right token included.
            assert [client.get("/api/batches", headers=_as("198.51.100.1", wrong)).status_code
                    for _ in range(3)] == [403] * 3  # fmt: skip
            for token in (wrong, TOKEN):
                refused = client.get("/api/batches", headers=_as("198.51.100.1", token))
                assert refused.status_code == 429 and int(refused.headers["Retry-After"]) >= 1
                assert refused.json()["error"]["code"] == "login_throttled"
            # A POST (checked before its body is read) is throttled alike.
            posted = client.post("/api/sets", headers=_as("198.51.100.1", TOKEN), json={})
            assert posted.status_code == 429
            # The right token from another address keeps working.
            assert client.get("/api/batches", headers=_as("198.51.100.3", TOKEN)).status_code == 200
            # The form: its own address's three, then 429 with Retry-After, in both languages.
            form = {"X-Forwarded-For": "198.51.100.4"}
            codes = [client.post("/instructor/login", data={"token": wrong}, headers=form).status_code
                     for _ in range(3)]  # fmt: skip
            assert codes == [401] * 3
            page = client.post("/instructor/login", data={"token": TOKEN}, headers=form)
            assert page.status_code == 429 and int(page.headers["Retry-After"]) >= 1
            assert COOKIE not in page.cookies and 'id="login-error"' in page.text
            # Eight failures in all: a new address is held off, the right token too...
            for _ in range(2):
                assert client.get("/api/batches", headers=_as("198.51.100.5", wrong)).status_code == 403
            fresh = client.get("/api/batches", headers=_as("198.51.100.6", TOKEN))
            assert fresh.status_code == 429 and "Retry-After" in fresh.headers
            # ...while addresses that proved the token keep working.
            for known in ("198.51.100.2", "198.51.100.3"):
                assert client.get("/api/batches", headers=_as(known, TOKEN)).status_code == 200
    finally:
        server.stop()


def _cross_site_logout(client: httpx.Client, headers: dict[str, str]) -> int:
    return client.post("/instructor/logout", headers=headers, follow_redirects=False).status_code


def test_forwarded_host_counts_only_from_a_trusted_proxy_and_logout_is_not_cross_site(
    tmp_path: Path,
) -> None:
    evil = {"Origin": "http://evil.example", "X-Forwarded-Host": "evil.example"}
    direct = LiveServer(tmp_path / "direct", GRADER_WORKERS="1").start()
    try:
        client = _logged_in(direct)
        assert _cross_site_logout(client, evil) == 403  # the header is the sender's own
        assert _cross_site_logout(client, {"Sec-Fetch-Site": "cross-site"}) == 403
        assert _cross_site_logout(client, {"Origin": "null"}) == 403
        # The same with the session: an instructor endpoint refuses it as cross-site.
        regrade = client.post("/api/sets", headers=evil, json={})
        assert regrade.status_code == 403 and regrade.json()["error"]["code"] == "cross_site"
        assert client.get("/api/batches").status_code == 200  # still logged in
        assert _cross_site_logout(client, {"Sec-Fetch-Site": "same-origin"}) == 303
        assert client.get("/api/batches").status_code == 401
    finally:
        direct.stop()
    proxied = LiveServer(tmp_path / "proxied", GRADER_WORKERS="1", GRADER_TRUSTED_PROXIES="127.0.0.1").start()
    try:
        client = _logged_in(proxied)
        # Through the trusted proxy, the host the browser asked for is the forwarded one.
        public = {"Origin": "https://grader.example", "X-Forwarded-Host": "grader.example"}
        assert client.get("/api/batches", headers=AUTH).status_code == 200
        assert _cross_site_logout(client, public) == 303
        assert client.get("/api/batches").status_code == 401
    finally:
        proxied.stop()
