"""The sender of the scores outbox (app.storage.lti_scores): a thread of the web process
that puts each newly graded launch submission's grade in the outbox, then posts what is
due to the platform's line item through Assignment and Grade Services (pylti1p3's
client: a client-credentials token signed with the tool's key, then the score).

A post that fails (the platform down, a refusal, a timeout) stays pending and is tried
again after a wait that doubles with every failure, up to `max_wait_s`; a sent score is
never sent again unless a newer grade changes it.
"""

from __future__ import annotations

import logging
import threading
from datetime import UTC
from typing import Any, cast

import requests
from pylti1p3.assignments_grades import AssignmentsGradesService
from pylti1p3.exception import LtiException, LtiServiceException
from pylti1p3.grade import Grade
from pylti1p3.lineitem import LineItem
from pylti1p3.service_connector import ServiceConnector

from app.exports.feedback import feedback_line
from app.exports.public import graded_report
from app.lti.adapters import TIMEOUT_S, TimedSession
from app.lti.launch import LtiTool
from app.storage.lti_people import Activity, LtiPeople
from app.storage.lti_scores import DueScore, ScoreOutbox
from app.storage.models import Submission

log = logging.getLogger("app.lti.outbox")
LINE_ITEM_TAG = "shgrader"


def grade_of(row: Submission) -> tuple[float, float, str] | None:
    """What a graded submission sends: its score, the maximum and the gradebook's line."""
    try:
        report = graded_report(row)
    except (ValueError, TypeError, KeyError):  # a stored report that no longer reads: no grade to send
        log.warning("submission %s: its stored report does not read; no score sent", row.id)
        return None
    if report is None or report.status == "internal_error":
        return None
    return float(report.score), float(report.max_score), feedback_line(report)[:1000]


class ScoreSender:
    def __init__(
        self, tool: LtiTool, people: LtiPeople, outbox: ScoreOutbox, poll_s: float, first_wait_s: float,
        max_wait_s: float,
    ) -> None:  # fmt: skip
        self.tool, self.people, self.outbox = tool, people, outbox
        self.poll_s, self.first_wait_s, self.max_wait_s = poll_s, first_wait_s, max_wait_s
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="lti-scores", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=TIMEOUT_S * 3)

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                self.round()
            except Exception:  # the database away for a moment: the next round tries again
                log.exception("LTI score round failed")
            self._stop.wait(self.poll_s)

    def round(self) -> int:
        """One pass: owe the new grades, send what is due; how many were sent."""
        self.outbox.owe_new_grades(grade_of)
        connectors: dict[int, ServiceConnector] = {}  # one token per platform and round
        sent = 0
        for due in self.outbox.due():
            if self._stop.is_set():
                break
            try:
                self._send(due, connectors)
            except (
                LtiException,
                LtiServiceException,
                requests.RequestException,
                ValueError,
                KeyError,
            ) as error:
                wait = min(self.max_wait_s, self.first_wait_s * 2**due.tries)
                self.outbox.failed(due, _said(error), wait)
                continue
            self.outbox.sent(due)
            sent += 1
        return sent

    def _connector(self, activity: Activity, connectors: dict[int, ServiceConnector]) -> ServiceConnector:
        if activity.platform_id not in connectors:
            record = self.tool.registry.get(activity.platform_id)
            if record is None:
                raise LtiException("the platform is no longer registered")
            session = TimedSession()
            connectors[activity.platform_id] = ServiceConnector(
                self.tool.config.registration(record), session
            )
        return connectors[activity.platform_id]

    def _send(self, due: DueScore, connectors: dict[int, ServiceConnector]) -> None:
        activity = due.activity
        if not activity.lineitem_url and not activity.lineitems_url:
            raise LtiException("the platform gave no line item service for this activity")
        service_data = {"scope": list(activity.scopes)}
        if activity.lineitems_url:
            service_data["lineitems"] = activity.lineitems_url  # type: ignore[assignment]
        if activity.lineitem_url:
            service_data["lineitem"] = activity.lineitem_url  # type: ignore[assignment]
        ags = AssignmentsGradesService(self._connector(activity, connectors), cast(Any, service_data))
        line_item = None
        if not activity.lineitem_url:  # the activity's own line item, made on its first grade
            wanted = (
                LineItem()
                .set_label(activity.title or "ggsample10")
                .set_score_maximum(due.score_maximum)
                .set_resource_link_id(activity.resource_link_id)
                .set_tag(LINE_ITEM_TAG)
            )
            line_item = ags.find_or_create_lineitem(wanted, find_by="resource_link_id")
            if line_item.get_id():
                self.people.set_line_item(activity.key, str(line_item.get_id()))
        grade = (
            Grade()
            .set_score_given(due.score_given)
            .set_score_maximum(due.score_maximum)
            .set_timestamp(due.owed_at.astimezone(UTC).isoformat())
            .set_activity_progress("Completed")
            .set_grading_progress("FullyGraded")
            .set_user_id(due.sub)
            .set_comment(due.comment)
        )
        ags.put_grade(grade, line_item)


def _said(error: Exception) -> str:
    """What the instructor's page shows of a failed post: the platform's status, or why."""
    response = getattr(error, "response", None)
    if isinstance(response, requests.Response):
        return f"HTTP {response.status_code}: {response.text[:200]}"
    if error.args and isinstance(error.args[0], requests.Response):
        answered = error.args[0]
        return f"HTTP {answered.status_code}: {answered.text[:200]}"
    return f"{type(error).__name__}: {error}"[:500]
