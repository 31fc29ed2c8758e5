"""The tool's side of LTI platform storage (app/lti/platform_storage.py), over HTTP,
against the loopback lti1p3platform and the real service: a login naming
`lti_storage_target` answers the page that puts the state's secret into the platform's
storage; the launch that comes back without the state cookie (a browser blocking
third-party cookies) answers the page that gets it back; the launch posted again with the
secret is taken once, only from the tool's own page (Origin / Sec-Fetch-Site), only with
the right secret.

lti1p3platform is a server-side library and has no client-side storage and no
lti_storage_target: the test platform's login adds the parameter (tests/utils/lti_platform.py,
its own), and here the test plays the platform's frame by reading the secret off the
put page; tests/browser/test_lti_launch.py runs the same flow in chromium with a course
page whose script answers the postMessages.
"""

from __future__ import annotations

import html
import re
from collections.abc import Iterator
from urllib.parse import parse_qs, urlsplit

import httpx
import pytest

from tests.utils.lti_flow import lti_browser
from tests.utils.lti_platform import LEARNER, Person, PlatformState, RunningPlatform, launch_form
from tests.utils.web import AUTH, HTTP, LiveServer

LINK = "activity-storage"
HIDDEN = re.compile(r'<input type="hidden" name="(\w+)" value="([^"]*)">')


@pytest.fixture(scope="module")
def tool(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    server = LiveServer(tmp_path_factory.mktemp("lti-storage"), GRADER_WORKERS="1")
    server.start()
    yield server
    server.stop()


@pytest.fixture(scope="module")
def platform(tool: LiveServer) -> Iterator[RunningPlatform]:
    state = PlatformState(tool_url=tool.url)
    state.people["alice"] = Person("alice", "田中 アリス", [LEARNER])
    running = RunningPlatform(state).start()
    registered = HTTP.post(f"{tool.url}/api/lti/platforms", json=state.registration_body(), headers=AUTH)
    assert registered.status_code == 201, registered.text
    yield running
    running.stop()


def _data(page: str) -> dict[str, str]:
    box = page.split('<section id="lti-storage"', 1)[1].split(">", 1)[0]
    return {k: html.unescape(v) for k, v in re.findall(r'data-([a-z]+)="([^"]*)"', box)}


def _storage_launch(platform: RunningPlatform) -> tuple[dict[str, str], dict[str, str], httpx.Response]:
    """The login with the storage named, then the launch with its cookie dropped: the put
    page's data, the get page's data and its answer."""
    with lti_browser() as browser:
        put = browser.get(f"{platform.state.url}/start", params={"user": "alice", "link": LINK,
                                                                  "storage": "_parent"})  # fmt: skip
    assert put.status_code == 200 and "/lti/login" in str(put.url), put.text[:500]
    assert "lti1p3-state-" in put.headers.get("set-cookie", "")  # the cookie too, for a browser that keeps it
    assert f"frame-ancestors {platform.state.url}" in put.headers["content-security-policy"]
    stored = _data(put.text)
    with lti_browser() as blocked:  # a browser that kept no third-party cookie
        action, fields = launch_form(blocked.get(stored["next"]).text)
        got = blocked.post(action, data=fields)
    return stored, fields, got


def test_a_launch_without_its_cookie_is_checked_through_the_platform_storage(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    stored, fields, got = _storage_launch(platform)
    state = parse_qs(urlsplit(stored["next"]).query)["state"][0]
    assert stored["step"] == "put" and stored["target"] == "_parent"
    assert stored["origin"] == platform.state.url and stored["key"] == f"shgrader-state-{state}"
    assert len(stored["value"]) >= 40  # the one-time secret (256 bits)

    assert got.status_code == 200 and _data(got.text)["step"] == "get", got.text[:800]
    assert _data(got.text)["key"] == stored["key"] and stored["value"] not in got.text  # no secret given out
    assert f"frame-ancestors {platform.state.url}" in got.headers["content-security-policy"]
    again = {k: html.unescape(v) for k, v in HIDDEN.findall(got.text)}
    assert again["id_token"] == fields["id_token"] and again["state"] == state
    launch = f"{tool.url}/lti/launch"
    body = {"id_token": fields["id_token"], "state": state, "lti_storage_value": stored["value"]}
    own = {"Origin": tool.url, "Sec-Fetch-Site": "same-origin"}
    with lti_browser() as browser:
        # Another site's page posting the right secret: refused, the secret kept.
        other = browser.post(launch, data=body, headers={"Origin": platform.state.url,
                                                          "Sec-Fetch-Site": "cross-site"})  # fmt: skip
        assert other.status_code == 400 and 'data-code="bad_state"' in other.text
        wrong = browser.post(launch, data={**body, "lti_storage_value": "x" * 43}, headers=own)
        assert wrong.status_code == 400 and 'data-code="bad_state"' in wrong.text
        landed = browser.post(launch, data=body, headers=own)
        assert landed.status_code == 200 and "/lti/a/" in str(landed.url) and "田中 アリス" in landed.text
        replayed = browser.post(launch, data=body, headers=own)  # the secret works once
        assert replayed.status_code == 400 and 'data-code="bad_state"' in replayed.text


def test_a_launch_whose_storage_gave_nothing_back_is_refused(platform: RunningPlatform) -> None:
    _stored, fields, got = _storage_launch(platform)
    assert _data(got.text)["step"] == "get"
    with lti_browser() as browser:
        refused = browser.post(got.url, data={**fields, "lti_storage_failed": "1"})
    assert refused.status_code == 400 and 'data-code="bad_state"' in refused.text


def test_a_login_without_storage_still_redirects_with_its_cookie(platform: RunningPlatform) -> None:
    with lti_browser() as browser:
        first = browser.get(f"{platform.state.url}/start", params={"user": "alice", "link": LINK},
                            follow_redirects=False)  # fmt: skip
        login = browser.get(first.headers["location"], follow_redirects=False)
    assert login.status_code == 302 and 'id="lti-storage"' not in login.text
