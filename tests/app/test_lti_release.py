"""Grades sent back follow the hidden sets' release (GRADER_RELEASE_HIDDEN_AT), against the
loopback lti1p3platform and the real service: before the release the platform's line item
gets "Submitted / Pending" with no score and no verdict, once for every attempt (so the
gradebook does not tell whether a new attempt did better on the hidden sets); after it,
the same outbox posts the whole score on its own, with nobody pressing anything.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.utils.lti_flow import launch, lti_browser, scores_of, ticket_of, upload_launched, workspace_of
from tests.utils.lti_platform import INSTRUCTOR, LEARNER, Person, PlatformState, RunningPlatform
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, HTTP, LiveServer

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()
WRONG = (EXAMPLES / "wrong-cosine.vert").read_bytes()
LATER = "2099-01-20T09:00+09:00"
PAST = "2001-01-20T09:00+09:00"
LINK = "activity-held"


@pytest.fixture(scope="module")
def tool(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    server = LiveServer(
        tmp_path_factory.mktemp("lti-held"),
        GRADER_WORKERS="1",
        GRADER_LTI_POLL_S="0.2",
        GRADER_LTI_RETRY_FIRST_S="0.2",
        GRADER_LTI_RETRY_MAX_S="1",
        GRADER_RELEASE_HIDDEN_AT=LATER,
    )
    server.start()
    yield server
    server.stop()


@pytest.fixture(scope="module")
def platform(tool: LiveServer) -> Iterator[RunningPlatform]:
    state = PlatformState(tool_url=tool.url)
    state.people["hana"] = Person("hana", "Hana Ueda", [LEARNER])
    state.people["carol"] = Person("carol", "Carol Suzuki", [INSTRUCTOR])
    running = RunningPlatform(state).start()
    registered = HTTP.post(f"{tool.url}/api/lti/platforms", json=state.registration_body(), headers=AUTH)
    assert registered.status_code == 201, registered.text
    yield running
    running.stop()


def _held_state(data_dir: Path) -> str | None:
    with sqlite3.connect(data_dir / "grader.db") as db:
        row = db.execute("SELECT state FROM lti_scores").fetchone()
    return None if row is None else str(row[0])


def test_before_the_release_the_gradebook_gets_pending_and_after_it_the_whole_score(
    tool: LiveServer, platform: RunningPlatform
) -> None:
    with lti_browser() as browser:
        workspace = workspace_of(browser, platform, LINK)
        assert browser.post(f"{tool.url}{workspace}/policy", data={"policy": "best"}).status_code == 200
        with lti_browser() as student:
            ticket = ticket_of(launch(student, platform, "hana", LINK))
        best = upload_launched(tool, ticket, CORRECT)
        assert best["score"] is None  # the student's own answer is withheld too
        first = wait_until(lambda: scores_of(platform.state, LINK, "hana"), what="the pending post")[-1]
        assert first["activityProgress"] == "Submitted" and first["gradingProgress"] == "Pending"
        assert "scoreGiven" not in first and "scoreMaximum" not in first
        comment = first["comment"]
        assert "2099-01-20 09:00" in comment and "非公開セット" in comment and "hidden sets" in comment
        assert "Passed" not in comment and "合格" not in comment and "100" not in comment
        wait_until(lambda: _held_state(tool.data_dir) == "held", what="held in the outbox")
        assert 'data-sub="hana" data-sent="held"' in browser.get(f"{tool.url}{workspace}").text

        # A worse attempt changes nothing under "best", yet it is posted as pending again:
        # no new entry would have told the student that it did worse on the hidden sets.
        upload_launched(tool, ticket, WRONG)
        posts = wait_until(lambda: len(scores_of(platform.state, LINK, "hana")) >= 2, what="a second post")
        posts = scores_of(platform.state, LINK, "hana")
        assert all(p["gradingProgress"] == "Pending" and "scoreGiven" not in p for p in posts)
        wait_until(lambda: _held_state(tool.data_dir) == "held", what="held again")

    # The release comes (here: the installation restarted with a release in the past):
    # the outbox sends the whole grade by the policy, the best attempt's, by itself.
    whole = HTTP.get(f"{tool.url}/api/submissions/{best['id']}", headers=AUTH).json()
    tool.stop()
    tool.env["GRADER_RELEASE_HIDDEN_AT"] = PAST
    tool.start()

    def graded() -> dict[str, object] | None:
        return next((s for s in scores_of(platform.state, LINK, "hana")
                     if s.get("gradingProgress") == "FullyGraded"), None)  # fmt: skip

    released = wait_until(graded, what="the whole score after the release")
    assert released["scoreGiven"] == pytest.approx(whole["score"]) and released["scoreMaximum"] == 100
    assert released["activityProgress"] == "Completed" and "合格" in str(released["comment"])
    wait_until(lambda: _held_state(tool.data_dir) == "sent", what="sent in the outbox")
