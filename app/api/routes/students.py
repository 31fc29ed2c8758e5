"""Students' attempts kept on the server: the student's own history (their browser's
cookie names them), the instructor's per-student view and its CSV.

A student is named by a key (app.storage.student_keys); their attempts are the uploads
that named them and, for a Moodle participant, the batch files that were theirs.
"""

from __future__ import annotations

from typing import Annotated, Any

import anyio.to_thread
from fastapi import APIRouter, Query, Request
from fastapi.responses import HTMLResponse, Response

from app.api.deps import AttemptsDep, Instructor, LanguageDep, SettingsDep
from app.api.routes.instructor import Session, instructor_page
from app.api.schemas import OneStudent, StudentList
from app.auth.student_cookie import claimed
from app.core.errors import not_found
from app.exports.attempts import StudentSummary, attempt_row, students_csv, summaries
from app.exports.release import installation_hold
from app.http.bounded_work import off_loop
from app.storage.attempts import ORIGIN_BATCH

router = APIRouter(tags=["students"])
KeyQuery = Annotated[str, Query(min_length=3, max_length=512, description="the student key")]


def _base(request: Request) -> str:
    return str(request.base_url).rstrip("/")


def _summary_json(summary: StudentSummary, base: str) -> dict[str, Any]:
    latest, best = summary.latest, summary.best
    return {
        "key": summary.key,
        "name": summary.name,
        "attempts": len(summary.attempts),
        "latest": latest.as_json(base) if latest else None,
        "best": best.as_json(base) if best else None,
    }


_MISSING: dict[int | str, dict[str, Any]] = {404: {"description": "no student with this key"}}


@router.get("/api/students/me/attempts", summary="Your own attempts, kept on the server")
async def my_attempts(request: Request, settings: SettingsDep, attempts: AttemptsDep) -> dict[str, Any]:
    """The attempts this browser sent for the student it named first (its cookie says
    who): newest first, each with its state and grade; before the hidden sets' release no
    verdict or score.  A batch's files (the instructor's upload) are not listed: their
    links reach the student through the course site.  Without the cookie, `student` is
    null and the list is empty (the page keeps its own list in the browser then)."""
    cookie = claimed(request)
    if cookie is None or not await anyio.to_thread.run_sync(attempts.holds, *cookie):
        return {"student": None, "attempts": []}
    kept = await anyio.to_thread.run_sync(attempts.attempts_of, *cookie)
    if kept is None:
        return {"student": None, "attempts": []}
    default = installation_hold(settings.release_hidden_at)
    rows = [
        attempt_row(k, default, for_student=True) for k in kept.attempts if k.attempt.origin != ORIGIN_BATCH
    ]
    base = _base(request)
    return {"student": kept.student.display_name, "attempts": [r.as_json(base) for r in reversed(rows)]}


async def _summaries(request: Request, attempts: AttemptsDep) -> list[StudentSummary]:
    students = await anyio.to_thread.run_sync(attempts.every_student)
    return await off_loop(request, summaries, students)  # every report parsed: off the loop


@router.get(
    "/api/students",
    dependencies=[Instructor],
    response_model=StudentList,
    summary="Every student: attempts, latest, best",
)
async def every_student(request: Request, attempts: AttemptsDep) -> dict[str, Any]:
    """One object per student with a kept attempt, by name: their key, name, how many
    attempts, the latest and the best (highest score; the first of equal ones), whole:
    no release applies to the instructor."""
    base = _base(request)
    return {"students": [_summary_json(s, base) for s in await _summaries(request, attempts)]}


@router.get(
    "/api/students/attempts",
    dependencies=[Instructor],
    response_model=OneStudent,
    responses=_MISSING,
    summary="One student's attempts",
)
async def one_student(request: Request, attempts: AttemptsDep, key: KeyQuery) -> dict[str, Any]:
    """Every attempt of the student with this key, oldest first."""
    kept = await anyio.to_thread.run_sync(attempts.attempts_of, key)
    if kept is None:
        raise not_found("student")
    summary = summaries([kept])[0]
    base = _base(request)
    return {**_summary_json(summary, base), "all": [a.as_json(base) for a in summary.attempts]}


@router.get(
    "/api/students.csv",
    dependencies=[Instructor],
    summary="Every student's attempts, latest and best, as CSV (UTF-8 with BOM)",
    response_class=Response,
)
async def students_csv_file(request: Request, settings: SettingsDep, attempts: AttemptsDep) -> Response:
    """One row per student, for a spreadsheet: UTF-8 with a byte-order mark (Excel reads
    the Japanese names), times in GRADER_TIME_ZONE."""
    rows = await _summaries(request, attempts)
    data = students_csv(rows, _base(request), settings.time_zone)
    return Response(
        data,
        media_type="text/csv; charset=utf-8",
        headers={"Content-Disposition": 'attachment; filename="students.csv"', "Cache-Control": "no-store"},
    )


# -- the instructor's pages ---------------------------------------------------------


@router.get(
    "/instructor/students", response_class=HTMLResponse, dependencies=[Session], include_in_schema=False
)
async def students_page(request: Request, lang: LanguageDep, attempts: AttemptsDep) -> HTMLResponse:
    rows = await _summaries(request, attempts)
    return instructor_page(request, "instructor/students.html", lang, students=rows)


@router.get(
    "/instructor/students/attempts",
    response_class=HTMLResponse,
    dependencies=[Session],
    include_in_schema=False,
)
async def student_page(
    request: Request, lang: LanguageDep, attempts: AttemptsDep, key: KeyQuery
) -> HTMLResponse:
    kept = await anyio.to_thread.run_sync(attempts.attempts_of, key)
    if kept is None:
        raise not_found("student")
    return instructor_page(request, "instructor/student.html", lang, student=summaries([kept])[0])
