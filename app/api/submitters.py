"""Who sent an upload, and the attempt it is of theirs.

A page launched from the course (LTI, docs/lti.md) carries a ticket that names the
student as the platform knows them; otherwise the name the student typed, if any.
Either way the upload is one attempt of that student in `attempts`
(app.storage.attempts), under the key of docs/architecture.md's "Student keys":
`lti:<issuer>|<deployment>|<context>|<sub>` for a launch, `name:`/`moodle:` for a typed
name, so the instructor's per-student pages list launched students beside the others.
"""

from __future__ import annotations

import logging

import anyio.to_thread
from fastapi import Request, Response

from app.api.schemas import GradedSubmission, SubmissionBody
from app.auth.student_cookie import claimed, hand_out
from app.core.errors import APIError
from app.storage.attempts import ORIGIN_LTI, ORIGIN_UPLOAD, AttemptBook
from app.storage.health import storage_fault
from app.storage.lti_people import Holder, LtiPeople
from app.storage.models import Submission
from app.storage.repository import NewItem
from app.storage.student_keys import typed_key
from grader import Text

log = logging.getLogger("app.submissions")


async def launched_by(request: Request, ticket: str | None) -> Holder | None:
    """Whose launched page sent the upload (None without a ticket); a ticket that is no
    longer valid is refused rather than taken as anonymous."""
    if not ticket:
        return None
    people: LtiPeople = request.app.state.lti_people
    holder = await anyio.to_thread.run_sync(people.holder, ticket)
    if holder is None:
        raise APIError(
            403,
            "lti_ticket_expired",
            Text(
                "This page's launch has expired: open the activity again from the course page.",
                "このページの起動の有効期限が切れています。コースのページから活動をもう一度開いてください。",
            ),
        )
    return holder


def passes_so_far(body: SubmissionBody) -> bool:
    """Passed; before the hidden sets' release, every course frame passed (all it can say)."""
    if not isinstance(body, GradedSubmission):
        return False
    if body.release is not None:
        return body.status == "graded" and bool(body.frames) and all(f.passed for f in body.frames)
    return bool(body.passed)


async def keep_attempt(
    request: Request,
    response: Response,
    attempts: AttemptBook,
    item: NewItem,
    row: Submission,
    holder: Holder | None,
) -> None:
    """A launched or named upload is one attempt of that student; the first browser to
    name a student gets the cookie that reads their attempts back."""
    if holder is not None:  # the platform said who this is: its key, not the typed name
        key: str | None = holder.student_key
        origin = ORIGIN_LTI
    else:
        key, origin = typed_key(item.student), ORIGIN_UPLOAD
    if key is None or item.student is None:
        return
    cookie = claimed(request)
    claim = cookie[1] if cookie is not None and cookie[0] == key else None
    try:
        held = await anyio.to_thread.run_sync(attempts.record, key, item.student, row.id, origin, claim)
    except Exception as error:  # the grade comes first: a storage fault here loses the history entry only
        if storage_fault(error) is None:
            raise
        log.warning("attempt of %s not kept: %s", row.id, error)
        return
    if held is not None and held != claim:
        hand_out(response, request, key, held)
