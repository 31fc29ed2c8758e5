"""The steps of an LTI launch as a browser takes them, against the loopback platform of
tests/utils/lti_platform.py and a real service (tests/app/test_lti*.py)."""

from __future__ import annotations

from typing import Any

import httpx

from tests.utils.lti_platform import PlatformState, RunningPlatform, launch_form
from tests.utils.waiting import wait_until
from tests.utils.web import HTTP, LiveServer, graded_body


def lti_browser(**headers: str) -> httpx.Client:
    return httpx.Client(follow_redirects=True, timeout=60.0, headers=headers)


def to_form(
    browser: httpx.Client, platform: RunningPlatform, user: str, link: str
) -> tuple[str, dict[str, str]]:
    """The course page's link followed: login initiation, the tool's redirect to the
    platform's authorization, whose answer is the auto-submitting launch form."""
    page = browser.get(f"{platform.state.url}/start", params={"user": user, "link": link})
    assert page.status_code == 200, page.text
    return launch_form(page.text)


def launch(browser: httpx.Client, platform: RunningPlatform, user: str, link: str) -> httpx.Response:
    action, fields = to_form(browser, platform, user, link)
    return browser.post(action, data=fields)


def ticket_of(page: httpx.Response) -> str:
    marker = 'id="lti-ticket" type="hidden" name="lti_ticket" value="'
    assert marker in page.text, page.text[:2000]
    return page.text.split(marker, 1)[1].split('"', 1)[0]


def upload_launched(tool: LiveServer, ticket: str, source: bytes) -> dict[str, Any]:
    answer = HTTP.post(f"{tool.url}/api/submissions", files={"file": ("ggsample10.vert", source)},
                       data={"lti_ticket": ticket}, timeout=60.0)  # fmt: skip
    assert answer.status_code == 201, answer.text
    with httpx.Client(base_url=tool.url) as http:  # one client for the polls, not one each
        return wait_until(lambda: graded_body(http, answer.json()["id"]), what="graded")


def line_item_of(state: PlatformState, link: str) -> dict[str, Any] | None:
    return next((i for i in state.line_items.values() if i.get("resourceLinkId") == link), None)


def scores_of(state: PlatformState, link: str, user: str) -> list[dict[str, Any]]:
    item = line_item_of(state, link)
    return [s for s in state.scores.get(item["id"], []) if s.get("userId") == user] if item else []


def workspace_of(browser: httpx.Client, platform: RunningPlatform, link: str) -> str:
    """An instructor's launch of `link` followed to the workspace: its path."""
    opening = launch(browser, platform, "carol", link)
    return (
        opening.text.split('id="lti-open" class="button primary" href="', 1)[1].split('"', 1)[0].split("?")[0]
    )
