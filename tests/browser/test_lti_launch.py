"""A real chromium launched into the grader by a real LTI 1.3 platform (lti1p3platform on
loopback, tests/utils/lti_platform.py): the platform's auto-submitting forms, the tool's
state cookie and redirects as a browser follows them, the launched upload page's script
sending the ticket, the score arriving at the platform, and an instructor's launch
landing on the workspace through the page's refresh (the session cookie is Strict)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.utils.lti_platform import INSTRUCTOR, LEARNER, LaunchKnobs, Person, PlatformState, RunningPlatform
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, HTTP, LiveServer

pytestmark = pytest.mark.browser

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def tool(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    live = LiveServer(
        tmp_path_factory.mktemp("lti-browser"), GRADER_WORKERS="1", GRADER_LTI_POLL_S="0.2"
    ).start()
    yield live
    live.stop()


@pytest.fixture(scope="module")
def platform(tool: LiveServer) -> Iterator[RunningPlatform]:
    state = PlatformState(tool_url=tool.url)
    state.people["hana"] = Person("hana", "佐藤 花子", [LEARNER])
    state.people["ken"] = Person("ken", "Ken Ogawa", [INSTRUCTOR])
    running = RunningPlatform(state).start()
    assert (
        HTTP.post(f"{tool.url}/api/lti/platforms", json=state.registration_body(), headers=AUTH).status_code
        == 201
    )
    yield running
    running.stop()


def test_a_student_launched_in_chromium_uploads_and_the_grade_reaches_the_platform(
    chromium: Any, tool: LiveServer, platform: RunningPlatform
) -> None:
    context = chromium.new_context(locale="ja-JP", extra_http_headers={"Accept-Language": "ja"})
    page = context.new_page()
    page.goto(f"{platform.state.url}/start?user=hana&link=activity-browser")
    page.wait_for_url("**/lti/a/*")
    assert "佐藤 花子" in page.inner_text("#lti-student")
    page.set_input_files("#file-input", str(EXAMPLES / "ggsample10.vert"))
    page.click("#submit-button")
    page.wait_for_url("**/s/*")
    page.wait_for_selector("[data-verdict='passed']", timeout=60000)

    def posted() -> list[dict[str, Any]]:
        items = [
            i for i in platform.state.line_items.values() if i.get("resourceLinkId") == "activity-browser"
        ]
        return [s for i in items for s in platform.state.scores.get(i["id"], []) if s["userId"] == "hana"]

    assert wait_until(posted, what="hana's score at the platform")[-1]["scoreGiven"] == 100
    context.close()

    teacher = chromium.new_context()
    desk = teacher.new_page()
    desk.goto(f"{platform.state.url}/start?user=ken&link=activity-browser")
    desk.wait_for_url("**/instructor/lti/*")  # the session cookie went with the page's refresh
    assert "佐藤 花子" in desk.inner_text("#lti-students")
    assert desk.locator("tr[data-sub='hana']").get_attribute("data-sent") == "sent"
    teacher.close()


@pytest.mark.parametrize("lang", ["ja", "en"])
@pytest.mark.parametrize("width", [390, 1366])
def test_the_lti_pages_have_no_axe_violation(
    chromium: Any, tool: LiveServer, platform: RunningPlatform, width: int, lang: str
) -> None:
    """The launched upload page, the workspace (with its roster), the list of activities,
    the deep-linking answer and a refusal, as tests/browser/test_accessibility.py checks
    every other page."""
    axe = pytest.importorskip("axe_playwright_python.sync_playwright", reason="pip install .[test]").Axe()
    found: dict[str, list[str]] = {}

    def check(page: Any, name: str) -> None:
        page.wait_for_load_state("networkidle")
        violations = axe.run(page).response["violations"]
        if violations:
            found[name] = [
                f"{v['id']} ({v['impact']}): {[n['target'] for n in v['nodes'][:4]]}" for v in violations
            ]

    headers = {"Accept-Language": lang}
    for user, landing, name in (
        ("hana", "**/lti/a/*", "upload"),
        ("ken", "**/instructor/lti/*", "workspace"),
    ):
        context = chromium.new_context(viewport={"width": width, "height": 900}, extra_http_headers=headers)
        page = context.new_page()
        page.goto(f"{platform.state.url}/start?user={user}&link=activity-axe")
        page.wait_for_url(landing)
        assert page.locator("html").get_attribute("lang") == lang
        check(page, name)
        if name == "workspace":  # the same session: the list of every activity
            page.goto(f"{tool.url}/instructor/lti")
            check(page, "activities")
        context.close()
    context = chromium.new_context(viewport={"width": width, "height": 900}, extra_http_headers=headers)
    page = context.new_page()
    platform.state.knobs = LaunchKnobs(deep_linking=True)
    page.goto(f"{platform.state.url}/start?user=ken&link=activity-axe")
    page.wait_for_selector("#lti-place")
    check(page, "deep linking")
    page.goto(f"{tool.url}/lti/login?iss=https%3A%2F%2Funknown.example&login_hint=1")
    assert page.locator("#lti-refused").get_attribute("data-code") == "unknown_platform"
    check(page, "refused")
    context.close()
    assert found == {}


def test_a_launch_inside_the_platforms_frame_shows_and_grades_there(
    chromium: Any, tool: LiveServer, platform: RunningPlatform
) -> None:
    """Moodle's "Embed": the course page frames the activity; the registered platform may
    frame the launched page and the result page, and no other site may."""
    context = chromium.new_context()
    page = context.new_page()
    page.goto(f"{platform.state.url}/course?user=hana&link=activity-embedded")
    frame = page.frame_locator("#course-frame")
    frame.locator("#lti-student").wait_for(timeout=60000)
    assert "佐藤 花子" in frame.locator("#lti-student").inner_text()
    frame.locator("#file-input").set_input_files(str(EXAMPLES / "ggsample10.vert"))
    frame.locator("#submit-button").click()
    frame.locator("[data-verdict='passed']").wait_for(timeout=60000)  # the result page, framed too
    landed = next(f for f in page.frames if f != page.main_frame).url
    assert "/s/" in landed

    stranger = context.new_page()  # the same result page framed by a site that is no platform
    stranger.set_content(f'<iframe id="f" src="{landed}" width="600" height="400"></iframe>')
    stranger.wait_for_function("() => window.frames.length === 1")
    child = next(f for f in stranger.frames if f != stranger.main_frame)
    child.wait_for_load_state()
    assert child.url.startswith("chrome-error:")  # refused: the browser's own error page
    context.close()


def test_an_instructor_launched_inside_the_frame_opens_the_workspace_in_a_window(
    chromium: Any, tool: LiveServer, platform: RunningPlatform
) -> None:
    """No session cookie can be kept inside another site's frame: the framed page offers a
    one-time link that opens the session in a window of its own."""
    context = chromium.new_context()
    page = context.new_page()
    page.goto(f"{platform.state.url}/course?user=ken&link=activity-embedded")
    link = page.frame_locator("#course-frame").locator("#lti-open")
    link.wait_for(timeout=60000)
    assert link.get_attribute("target") == "_blank"
    with context.expect_page() as opened:
        link.click()
    window = opened.value
    window.wait_for_url("**/instructor/lti/*")
    assert window.locator("#lti-activity").count() == 1
    again = context.new_page()  # the link works once
    again.goto(f"{tool.url}{link.get_attribute('href')}")
    assert again.locator("#lti-refused").get_attribute("data-code") == "ticket_expired"
    context.close()


@pytest.fixture(scope="module")
def cross_site(tool: LiveServer) -> Iterator[RunningPlatform]:
    """A platform at 127.0.0.1 whose tool is at localhost: another site, so chromium keeps
    no cookie of the tool set inside the course page's frame (its SameSite=Lax state
    cookie, over plain http, is a third-party cookie there, as any cookie is in Safari)."""
    state = PlatformState(tool_url=f"http://localhost:{tool.port}")
    state.people["hana"] = Person("hana", "佐藤 花子", [LEARNER])
    running = RunningPlatform(state).start()
    assert (
        HTTP.post(f"{tool.url}/api/lti/platforms", json=state.registration_body(), headers=AUTH).status_code
        == 201
    )
    yield running
    running.stop()


def test_a_framed_launch_whose_cookie_is_blocked_goes_through_the_platform_storage(
    chromium: Any, cross_site: RunningPlatform
) -> None:
    """LTI platform storage: the course page (tests/utils/lti_platform.py's own script,
    playing the platform's frame; lti1p3platform has no client side) answers the tool's
    lti.put_data and lti.get_data, and the launch lands with no cookie of the tool."""
    context = chromium.new_context()
    page = context.new_page()
    page.goto(f"{cross_site.state.url}/course?user=hana&link=activity-stored&storage=true")
    frame = page.frame_locator("#course-frame")
    frame.locator("#lti-student").wait_for(timeout=60000)
    assert "佐藤 花子" in frame.locator("#lti-student").inner_text()
    kept = page.evaluate("() => window.platformStorage")
    assert list(kept) == [cross_site.state.tool_url] and kept[cross_site.state.tool_url]
    assert all(key.startswith("shgrader-state-") for key in kept[cross_site.state.tool_url])
    assert context.cookies(f"{cross_site.state.tool_url}/lti/launch") == []  # no state cookie was kept
    context.close()


def test_a_framed_launch_whose_cookie_is_blocked_and_no_storage_answers_is_refused(
    chromium: Any, cross_site: RunningPlatform
) -> None:
    """The same launch with the storage named but nobody answering: refused as before
    (which also shows that chromium does block the cookie here)."""
    context = chromium.new_context(locale="ja-JP", extra_http_headers={"Accept-Language": "ja"})
    page = context.new_page()
    page.goto(f"{cross_site.state.url}/course?user=hana&link=activity-stored&storage=true&answers=false")
    refusal = page.frame_locator("#course-frame").locator("#lti-refused")
    refusal.wait_for(timeout=60000)  # after the page's own waits for an answer
    assert refusal.get_attribute("data-code") == "bad_state"
    assert "新しいウィンドウ" in refusal.inner_text()
    context.close()
