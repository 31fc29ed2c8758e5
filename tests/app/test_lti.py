"""LTI 1.3 against a real platform implementation on loopback (lti1p3platform, from PyPI,
in tests/utils/lti_platform.py) and the real service (`python -m app` in uvicorn):
registration, a student's launch, an upload graded and its score arriving at the
platform's line item, an instructor's launch onto the workspace with the roster, the
platform going away while a score is pending, and every refused launch of the LTI
security framework (signature, audience, nonce reuse, expiry, state; unknown platform
and deployment), each answered with a page in the reader's language and a 4xx.
"""

from __future__ import annotations

import base64
import json
import sqlite3
import stat
import threading
from collections.abc import Iterator

import httpx
import pytest

from tests.utils.lti_flow import launch
from tests.utils.lti_flow import line_item_of as _line_item
from tests.utils.lti_flow import lti_browser as _browser
from tests.utils.lti_flow import scores_of as _scores_of
from tests.utils.lti_flow import ticket_of as _ticket
from tests.utils.lti_flow import to_form as _to_form
from tests.utils.lti_flow import upload_launched as _upload
from tests.utils.lti_flow import workspace_of as _workspace
from tests.utils.lti_platform import (
    INSTRUCTOR,
    LEARNER,
    LaunchKnobs,
    Person,
    PlatformState,
    RunningPlatform,
    key_pair,
    launch_form,
)
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, HTTP, LiveServer, free_port

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()
WRONG = (EXAMPLES / "wrong-cosine.vert").read_bytes()
JA = {"Accept-Language": "ja"}


@pytest.fixture(scope="module")
def tool(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    server = LiveServer(
        tmp_path_factory.mktemp("lti-tool"),
        GRADER_WORKERS="1",
        GRADER_LTI_POLL_S="0.2",
        GRADER_LTI_RETRY_FIRST_S="0.2",
        GRADER_LTI_RETRY_MAX_S="1",
    )
    server.start()
    yield server
    server.stop()


@pytest.fixture(scope="module")
def platform(tool: LiveServer) -> Iterator[RunningPlatform]:
    state = PlatformState(tool_url=tool.url)
    for person in (
        Person("alice", "田中 アリス", [LEARNER]),
        Person("bob", "Bob Sato", [LEARNER], locale="ja-JP"),
        Person("dan", "Dan Ito", [LEARNER]),
        Person("erin", "Erin Mori", [LEARNER]),
        Person("fay", "Fay Abe", [LEARNER]),
        Person("gus", "Gus Endo", [LEARNER]),
        Person("carol", "Carol Suzuki", [INSTRUCTOR]),
    ):
        state.people[person.sub] = person
    running = RunningPlatform(state).start()
    registered = HTTP.post(f"{tool.url}/api/lti/platforms", json=state.registration_body(), headers=AUTH)
    assert registered.status_code == 201, registered.text
    yield running
    running.stop()


def test_the_tool_publishes_its_public_key_and_keeps_the_private_one_private(tool: LiveServer) -> None:
    keys = HTTP.get(f"{tool.url}/lti/jwks").json()["keys"]
    assert len(keys) == 1 and keys[0]["kty"] == "RSA" and keys[0]["alg"] == "RS256" and keys[0]["kid"]
    assert "d" not in keys[0] and "p" not in keys[0]  # no private part
    pem = tool.data_dir / "lti-private-key.pem"
    assert stat.S_IMODE(pem.stat().st_mode) == 0o600
    assert HTTP.get(f"{tool.url}/lti/jwks").json()["keys"] == keys  # the same key on every call


def test_a_students_launch_lands_on_the_upload_page_with_their_name(platform: RunningPlatform) -> None:
    with _browser() as browser:
        page = launch(browser, platform, "alice", "activity-page")
    assert page.status_code == 200 and "/lti/a/" in str(page.url)
    assert 'id="lti-student"' in page.text and "田中 アリス" in page.text and "SH irradiance" in page.text
    assert 'id="student-input"' not in page.text  # no free-text name under a launch
    assert _ticket(page)


def test_the_page_speaks_the_language_the_platform_gives_for_the_user(platform: RunningPlatform) -> None:
    with _browser(**{"Accept-Language": "en"}) as browser:
        page = launch(browser, platform, "bob", "activity-page")  # Moodle says ja-JP for bob
    assert page.url.params["lang"] == "ja" and '<html lang="ja">' in page.text
    with _browser(**{"Accept-Language": "en"}) as browser:
        browser.cookies.set("lang", "en")  # chosen here once: that wins
        page = launch(browser, platform, "bob", "activity-page")
    assert '<html lang="en">' in page.text


def test_an_upload_from_the_launched_page_is_graded_and_its_score_reaches_the_line_item(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    with _browser() as browser:
        page = launch(browser, platform, "alice", "activity-upload")
    body = _upload(tool, _ticket(page), CORRECT)
    assert body["student"] == "田中 アリス"
    score = wait_until(lambda: _scores_of(platform.state, "activity-upload", "alice"), what="score posted")[
        -1
    ]
    assert score["scoreGiven"] == pytest.approx(body["score"]) and score["scoreMaximum"] == 100
    assert score["activityProgress"] == "Completed" and score["gradingProgress"] == "FullyGraded"
    assert "合格" in score["comment"] and "Passed" in score["comment"]
    item = _line_item(platform.state, "activity-upload")
    assert item is not None and item["scoreMaximum"] == 100 and item["label"] == "SH irradiance"
    assert platform.state.tokens_issued >= 1  # the tool's signed assertion was accepted
    with sqlite3.connect(tool.data_dir / "grader.db") as db:
        key = db.execute(
            "SELECT student_key FROM lti_submissions WHERE submission_id = ?", (body["id"],)
        ).fetchone()
    assert key == (f"lti:{platform.state.issuer}|deployment-1|course-cg2026|alice",)
    # The same key holds the attempt in the instructor's per-student list, by the
    # platform's name (not a typed one): a launched student is one student, not "name:...".
    students = HTTP.get(f"{tool.url}/api/students", headers=AUTH, timeout=30.0).json()["students"]
    mine = [s for s in students if s["key"] == key[0]]
    assert len(mine) == 1 and mine[0]["name"] == "田中 アリス", students
    assert not [s for s in students if s["key"].startswith("name:") and "アリス" in s["name"]]


def test_an_instructors_launch_opens_the_workspace_with_the_roster(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    with _browser() as student:
        _upload(tool, _ticket(launch(student, platform, "dan", "activity-roster")), WRONG)
    wait_until(lambda: _scores_of(platform.state, "activity-roster", "dan"), what="dan's score")
    with _browser() as browser:
        opening = launch(browser, platform, "carol", "activity-roster")
        assert opening.status_code == 200 and 'id="lti-open"' in opening.text
        target = opening.text.split('id="lti-open" class="button primary" href="', 1)[1].split('"', 1)[0]
        workspace = browser.get(f"{tool.url}{target.replace('&amp;', '&')}")
        listed = browser.get(f"{tool.url}/instructor/lti").text  # the same session: every activity
    assert workspace.status_code == 200 and "/instructor/lti/" in str(workspace.url)  # no token login
    assert 'id="lti-students"' in workspace.text and "Dan Ito" in workspace.text
    assert 'data-sub="dan" data-sent="sent"' in workspace.text
    roster = workspace.text.split('id="lti-roster"', 1)[1]
    assert 'data-sub="bob"' in roster and 'data-sub="dan"' not in roster and 'data-sub="carol"' not in roster
    assert 'id="lti-activities"' in listed and target.split("?")[0] in listed
    with _browser() as outsider:  # without the launch, the workspace needs the login
        assert outsider.get(f"{tool.url}{target}", follow_redirects=False).status_code in (303, 401)


def test_a_score_waits_while_the_platform_is_away_and_arrives_when_it_is_back(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    with _browser() as browser:
        ticket = _ticket(launch(browser, platform, "erin", "activity-away"))
        opening = launch(browser, platform, "carol", "activity-away")
        target = opening.text.split('id="lti-open" class="button primary" href="', 1)[1].split('"', 1)[0]
        platform.stop()
        try:
            body = _upload(tool, ticket, CORRECT)

            def pending() -> bool:
                page = browser.get(f"{tool.url}{target.replace('&amp;', '&')}").text
                return (
                    'data-sub="erin" data-sent="pending"' in page
                    and "title=" in page.split('data-sub="erin"')[1]
                )

            wait_until(pending, what="pending, with the failure said")
        finally:
            platform.start()
        score = wait_until(lambda: _scores_of(platform.state, "activity-away", "erin"), what="sent after")[-1]
        assert score["scoreGiven"] == pytest.approx(body["score"])
        page = browser.get(f"{tool.url}{target.replace('&amp;', '&')}").text
        assert 'data-sub="erin" data-sent="sent"' in page


def _outbox_row(tool: LiveServer, sub: str, link: str) -> tuple[str, int, str | None] | None:
    """The outbox's state, tries and last error for `sub` at `link`."""
    with sqlite3.connect(tool.data_dir / "grader.db") as db:
        row = db.execute(
            "SELECT s.state, s.tries, s.last_error FROM lti_scores s JOIN lti_users u ON u.id = s.user_key "
            "JOIN lti_resource_links r ON r.id = s.link_key WHERE u.sub = ? AND r.resource_link_id = ?",
            (sub, link),
        ).fetchone()
    return None if row is None else (str(row[0]), int(row[1]), row[2])


def test_a_platform_that_never_answers_leaves_the_score_pending_and_the_service_free(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    """The platform takes the connection to its token endpoint and never answers: the
    tool's 10 s timeout ends the call, the score stays pending with the error, and the web
    process answers meanwhile (every call to a platform runs outside the event loop)."""
    link = "activity-hang"
    with _browser() as browser:
        ticket = _ticket(launch(browser, platform, "gus", link))
        workspace = _workspace(browser, platform, link)
        platform.state.hang_token = True
        try:
            body = _upload(tool, ticket, CORRECT)
            wait_until(lambda: platform.state.hung_calls >= 1, what="the sender inside its call")
            pages: list[httpx.Response] = []  # the workspace asks the roster: its call hangs too
            asking = threading.Thread(target=lambda: pages.append(browser.get(f"{tool.url}{workspace}")))
            asking.start()
            wait_until(lambda: platform.state.hung_calls >= 2, what="the roster's call hanging as well")
            assert HTTP.get(f"{tool.url}/healthz", timeout=5.0).status_code == 200
            assert HTTP.get(f"{tool.url}/api/submissions/{body['id']}", timeout=5.0).status_code == 200
            # Answered while the sender still waited on its first call (no failure counted yet).
            assert _outbox_row(tool, "gus", link) == ("pending", 0, None)

            def timed_out() -> tuple[str, int, str | None] | None:
                row = _outbox_row(tool, "gus", link)
                return row if row is not None and row[1] >= 1 else None

            state, _tries, error = wait_until(timed_out, what="the timeout recorded")
            assert state == "pending" and error is not None and "read timeout=10" in error, error
            asking.join(timeout=120)
            assert pages and pages[0].status_code == 200 and 'id="lti-roster-failed"' in pages[0].text
            assert 'data-sub="gus" data-sent="pending"' in pages[0].text
        finally:
            platform.state.hang_token = False
        score = wait_until(lambda: _scores_of(platform.state, link, "gus"), what="sent once it answers")[-1]
    assert score["scoreGiven"] == pytest.approx(body["score"])

    def sent_and_cleared() -> bool:
        row = _outbox_row(tool, "gus", link)
        return row is not None and row[0] == "sent" and row[2] is None

    wait_until(sent_and_cleared, what="sent, the error cleared")


def test_the_grade_sent_follows_the_instructors_policy(tool: LiveServer, platform: RunningPlatform) -> None:
    with _browser() as student:
        ticket = _ticket(launch(student, platform, "fay", "activity-policy"))
    best = _upload(tool, ticket, CORRECT)
    wait_until(lambda: _scores_of(platform.state, "activity-policy", "fay"), what="first score")
    worse = _upload(tool, ticket, WRONG)
    assert worse["score"] < best["score"]

    def latest_sent() -> bool:
        return any(
            s["scoreGiven"] == pytest.approx(worse["score"])
            for s in _scores_of(platform.state, "activity-policy", "fay")
        )

    wait_until(latest_sent, what="the latest (worse) grade sent")
    with _browser() as browser:
        workspace = _workspace(browser, platform, "activity-policy")
        assert browser.post(f"{tool.url}{workspace}/policy", data={"policy": "best"}).status_code == 200
        wait_until(lambda: _scores_of(platform.state, "activity-policy", "fay")[-1]["scoreGiven"]
                   == pytest.approx(best["score"]), what="the best grade sent again")  # fmt: skip
        page = browser.get(f"{tool.url}{workspace}").text
    assert 'value="best" checked' in page and 'data-sub="fay" data-sent="sent"' in page
    assert 'data-sub="carol"' not in page.split('id="lti-roster"', 1)[0]  # teachers are no students


def test_an_instructor_places_the_activity_through_deep_linking(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    platform.state.knobs = LaunchKnobs(deep_linking=True)
    with _browser() as browser:
        chooser = launch(browser, platform, "carol", "activity-chooser")
        assert chooser.status_code == 200 and 'id="lti-place"' in chooser.text
        assert f"form-action {platform.state.url}" in chooser.headers["content-security-policy"]
        action = chooser.text.split('id="lti-place" method="post" action="', 1)[1].split('"', 1)[0]
        jwt_value = chooser.text.split('name="JWT" value="', 1)[1].split('"', 1)[0]
        assert action == f"{platform.state.url}/deep-link-return"
        answer = browser.post(action, data={"JWT": jwt_value})
    assert answer.status_code == 200, answer.text
    (item,) = platform.state.placed
    assert item["type"] == "ltiResourceLink" and item["url"] == f"{tool.url}/lti/launch"
    assert item["lineItem"]["scoreMaximum"] == 100 and item["title"].startswith("ggsample10")


def test_a_student_cannot_place_the_activity(platform: RunningPlatform) -> None:
    platform.state.knobs = LaunchKnobs(deep_linking=True)
    with _browser() as browser:
        _refused(launch(browser, platform, "alice", "activity-chooser"), "not_staff")


def test_dynamic_registration_registers_the_platform_and_its_launches_work(tool: LiveServer) -> None:
    """The platform side of Dynamic Registration is tests/utils/lti_platform.py's own (two
    endpoints: lti1p3platform has none); the launch after it is lti1p3platform's."""
    url = HTTP.get(f"{tool.url}/api/lti/registration-url", headers=AUTH).json()["url"]
    state = PlatformState(tool_url=tool.url, client_id="not-yet-registered")
    state.people["gina"] = Person("gina", "Gina Kato", [LEARNER])
    newcomer = RunningPlatform(state).start()
    try:
        with _browser() as browser:
            params = {"openid_configuration": f"{state.url}/.well-known/openid-configuration",
                      "registration_token": state.registration_token}  # fmt: skip
            done = browser.get(url, params=params)
            assert done.status_code == 200 and 'data-client-id="dynamic-client-1"' in done.text, done.text[
                :800
            ]
            assert f"frame-ancestors {state.url}" in done.headers["content-security-policy"]
            (asked,) = state.registrations
            assert asked["initiate_login_uri"] == f"{tool.url}/lti/login"
            assert (
                asked["redirect_uris"] == [f"{tool.url}/lti/launch"]
                and asked["jwks_uri"] == f"{tool.url}/lti/jwks"
            )
            assert "https://purl.imsglobal.org/spec/lti-ags/scope/score" in asked["scope"].split()
            page = launch(browser, newcomer, "gina", "activity-dynamic")
        assert page.status_code == 200 and "Gina Kato" in page.text
        denied = HTTP.get(url.rsplit("/", 1)[0] + "/0123456789abcdef0123456789abcdef", params=params)
        _refused(denied, "registration_denied")
    finally:
        newcomer.stop()


def test_a_login_initiation_posted_as_moodle_does_is_answered_like_a_get(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    """Moodle posts the login initiation as a form; lti1p3platform's is a GET redirect."""
    state = platform.state
    form = {"iss": state.issuer, "login_hint": "alice", "target_link_uri": f"{tool.url}/lti/launch",
            "lti_message_hint": "activity-page", "client_id": state.client_id,
            "lti_deployment_id": state.deployment_id}  # fmt: skip
    with _browser() as browser:
        answer = browser.post(f"{tool.url}/lti/login", data=form, follow_redirects=False)
        assert answer.status_code == 302 and answer.headers["location"].startswith(f"{state.url}/authorize?")
        cookie = answer.headers["set-cookie"]
        assert cookie.startswith("lti1p3-state-") and "HttpOnly" in cookie and "Path=/lti/" in cookie
        page = browser.get(answer.headers["location"])
        action, fields = launch_form(page.text)
        landed = browser.post(action, data=fields)
    assert landed.status_code == 200 and "田中 アリス" in landed.text


def test_a_platform_that_rotated_its_key_is_believed_at_once(platform: RunningPlatform) -> None:
    with _browser() as browser:
        assert launch(browser, platform, "alice", "activity-page").status_code == 200  # the key set cached
    platform.state.keys = key_pair()  # a new key, a new kid, the old one gone from its JWKS
    with _browser() as browser:
        page = launch(browser, platform, "alice", "activity-page")
    assert page.status_code == 200 and 'id="lti-student"' in page.text, page.text[:800]


# -- refused launches --------------------------------------------------------------------


def _refused(page: httpx.Response, code: str) -> str:
    assert 400 <= page.status_code < 500, (page.status_code, page.text[:500])
    assert f'data-code="{code}"' in page.text, page.text[:1500]
    return page.text


def _tampered(token: str) -> str:
    """The id_token with its payload changed (another user) and its signature kept."""
    header, payload, signature = token.split(".")
    claims = json.loads(base64.urlsafe_b64decode(payload + "=" * (-len(payload) % 4)))
    claims["sub"] = "bob"
    forged = base64.urlsafe_b64encode(json.dumps(claims).encode()).rstrip(b"=").decode()
    return f"{header}.{forged}.{signature}"


def test_a_token_whose_signature_does_not_verify_is_refused(platform: RunningPlatform) -> None:
    with _browser(**JA) as browser:
        action, fields = _to_form(browser, platform, "alice", "activity-refused")
        text = _refused(browser.post(action, data={**fields, "id_token": _tampered(fields["id_token"])}),
                        "bad_signature")  # fmt: skip
    assert "署名" in text


def test_a_token_for_another_audience_is_refused(platform: RunningPlatform) -> None:
    platform.state.knobs = LaunchKnobs(claims={"aud": "another-tool", "azp": "another-tool"})
    with _browser() as browser:
        text = _refused(launch(browser, platform, "alice", "activity-refused"), "wrong_audience")
    assert "meant for another tool" in text


def test_an_expired_token_is_refused(platform: RunningPlatform) -> None:
    platform.state.knobs = LaunchKnobs(expires_in_s=-120)
    with _browser(**JA) as browser:
        text = _refused(launch(browser, platform, "alice", "activity-refused"), "expired")
    assert "有効期限" in text


def test_a_replayed_launch_is_refused_the_second_time(platform: RunningPlatform) -> None:
    with _browser() as browser:
        action, fields = _to_form(browser, platform, "alice", "activity-refused")
        assert browser.post(action, data=fields).status_code == 200
        text = _refused(browser.post(action, data=fields), "replayed")
    assert "already used" in text


def test_a_launch_with_another_state_is_refused(platform: RunningPlatform) -> None:
    with _browser() as browser:
        action, fields = _to_form(browser, platform, "alice", "activity-refused")
        _refused(browser.post(action, data={**fields, "state": "state-not-the-one-given"}), "bad_state")
    with _browser() as other, _browser() as logged_in:  # the right token, posted by another browser
        action, fields = _to_form(logged_in, platform, "alice", "activity-refused")
        _refused(other.post(action, data=fields), "bad_state")


def test_a_launch_from_an_unregistered_deployment_is_refused(platform: RunningPlatform) -> None:
    deployment = "https://purl.imsglobal.org/spec/lti/claim/deployment_id"
    platform.state.knobs = LaunchKnobs(claims={deployment: "deployment-unknown"})
    with _browser() as browser:
        _refused(launch(browser, platform, "alice", "activity-refused"), "unknown_deployment")


def test_a_login_from_an_unregistered_platform_is_refused(tool: LiveServer) -> None:
    params = {
        "iss": "https://moodle.example.org",
        "login_hint": "2",
        "target_link_uri": f"{tool.url}/lti/launch",
    }
    with _browser(**JA) as browser:
        text = _refused(browser.get(f"{tool.url}/lti/login", params=params), "unknown_platform")
    assert "登録されていません" in text


def test_an_expired_ticket_is_refused_on_upload(tool: LiveServer) -> None:
    answer = HTTP.post(f"{tool.url}/api/submissions", files={"file": ("ggsample10.vert", CORRECT)},
                        data={"lti_ticket": "not-a-ticket"})  # fmt: skip
    assert answer.status_code == 403 and answer.json()["error"]["code"] == "lti_ticket_expired"


def test_a_platform_whose_key_set_cannot_be_fetched_gets_a_503_page_saying_to_try_later(
    tool: LiveServer,
) -> None:
    """Not the student's fault (no 4xx), not the grader's (no 502 of a broken proxy): the
    platform's key set URL does not answer; 503 with Retry-After, in the reader's words."""
    state = PlatformState(tool_url=tool.url)
    state.people["alice"] = Person("alice", "田中 アリス", [LEARNER])
    body = {
        **state.registration_body(),
        "key_set_url": f"http://127.0.0.1:{free_port()}/jwks",
    }  # nobody there
    assert HTTP.post(f"{tool.url}/api/lti/platforms", json=body, headers=AUTH).status_code == 201
    elsewhere = RunningPlatform(state).start()
    try:
        for headers, words in (
            (JA, "あなたの操作の誤りではありません"),
            ({"Accept-Language": "en"}, "not your mistake"),
        ):
            with _browser(**headers) as browser:
                page = launch(browser, elsewhere, "alice", "activity-keyless")
            assert page.status_code == 503 and page.headers["retry-after"] == "60", page.status_code
            assert 'data-code="platform_unreachable"' in page.text and words in page.text
            assert "Public keyset" in page.text
    finally:
        elsewhere.stop()
