"""Whose eyes a submission's answer is for: a student's see the hidden sets only once
they are released (app.exports.release); the instructor's (the bearer token, or the
session cookie) always see everything."""

from __future__ import annotations

import anyio.to_thread
from starlette.requests import Request

from app.api.deps import instructor_refusal
from app.auth.session import COOKIE
from app.core.config import Settings
from app.exports.release import Hold, batch_hold, installation_hold
from app.storage.models import Submission
from app.storage.repository import Repository


def _sends_credentials(request: Request) -> bool:
    return bool(request.headers.get("authorization") or request.cookies.get(COOKIE))


def _is_instructor(request: Request) -> bool:
    if not _sends_credentials(request):
        return False  # a student's request: no database read, no throttle counted
    return instructor_refusal(request) is None


def release_hold(settings: Settings, repository: Repository, row: Submission) -> Hold | None:
    """The release that applies to `row` for a student (whether it still runs is
    `release.holding`'s question, asked when the report is read)."""
    default = installation_hold(settings.release_hidden_at)
    batch = repository.get_batch(row.batch_id) if row.batch_id else None
    return batch_hold(batch, default)


async def student_hold(
    request: Request, settings: Settings, repository: Repository, row: Submission
) -> Hold | None:
    """The hold for this request's reader: None for the instructor.  A student's request
    (no credential sent) for a row of no batch reads nothing from the database, so it
    takes no thread (an upload's answer waits for this)."""

    def look() -> Hold | None:
        return None if _is_instructor(request) else release_hold(settings, repository, row)

    if row.batch_id is None and not _sends_credentials(request):
        return look()
    return await anyio.to_thread.run_sync(look)
