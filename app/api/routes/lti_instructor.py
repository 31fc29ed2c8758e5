"""The instructor's workspace of one LTI activity: its students (attempts, latest, best,
whether the grade reached the gradebook), the grade policy, and who on the course's
roster has not submitted (Names and Role Provisioning Services, when the platform offers it).

Behind the instructor session like every instructor page; an instructor's launch opens
that session (app.api.routes.lti)."""

from __future__ import annotations

from typing import Annotated

import anyio.to_thread
from fastapi import APIRouter, Form, Request
from fastapi.responses import HTMLResponse, RedirectResponse

from app.api.deps import LanguageDep
from app.api.routes.instructor import Session
from app.api.routes.lti import page
from app.auth.session import from_other_site
from app.core.errors import APIError, not_found
from app.lti.launch import LtiTool
from app.lti.roster import RosterUnavailable, not_submitted
from app.storage.lti_people import LtiPeople
from app.storage.lti_scores import ScoreOutbox
from grader import Text

_CROSS_SITE = Text(
    "Refused: this request was sent from another site.",
    "他のサイトから送られたリクエストなので拒否しました。",
)
router = APIRouter(prefix="/instructor/lti", include_in_schema=False, dependencies=[Session])


@router.get("", response_class=HTMLResponse)
async def activities_page(request: Request, lang: LanguageDep) -> HTMLResponse:
    """Every activity a course has launched, for an instructor who logged in with the token."""
    outbox: ScoreOutbox = request.app.state.lti_outbox
    rows = await anyio.to_thread.run_sync(outbox.activities)
    return page(request, "instructor/lti_activities.html", lang, rows=rows)


@router.get("/{link_key}", response_class=HTMLResponse)
async def activity_page(request: Request, lang: LanguageDep, link_key: str) -> HTMLResponse:
    people: LtiPeople = request.app.state.lti_people
    outbox: ScoreOutbox = request.app.state.lti_outbox
    activity = await anyio.to_thread.run_sync(people.activity, link_key[:64])
    if activity is None:
        raise not_found()
    students = await anyio.to_thread.run_sync(outbox.students, activity.key, activity.context_key)
    roster, roster_failed = None, False
    if activity.memberships_url:
        tool: LtiTool = request.app.state.lti
        try:
            roster = await anyio.to_thread.run_sync(not_submitted, tool, activity, students)
        except RosterUnavailable:
            roster_failed = True
    return page(
        request, "instructor/lti_activity.html", lang,
        activity=activity, students=students, roster=roster, roster_failed=roster_failed,
    )  # fmt: skip


@router.post("/{link_key}/policy")
async def set_policy(
    request: Request, link_key: str, policy: Annotated[str, Form(pattern="^(latest|best)$")]
) -> RedirectResponse:
    """Latest or best: every student's grade is owed to the gradebook again under it."""
    if from_other_site(request):
        raise APIError(403, "cross_site", _CROSS_SITE)
    people: LtiPeople = request.app.state.lti_people
    if await anyio.to_thread.run_sync(people.activity, link_key[:64]) is None:
        raise not_found()
    await anyio.to_thread.run_sync(people.set_policy, link_key[:64], policy)
    return RedirectResponse(f"/instructor/lti/{link_key[:64]}", status_code=303)
