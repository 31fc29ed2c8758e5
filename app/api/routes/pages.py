"""The pages students see: the upload page and the result page (Jinja2, no build step).

The result page is drawn on the server: verdict, the score's parts, the diagnoses on the
student's highlighted source.  While a submission is still being graded the page says
which stage it is in, and `/s/{id}/events` (server-sent events) sends the graded part
of the page the moment the report is stored, then says when the pictures are there.
Scripts and styles are files of their own (no inline script or style: strict CSP).
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import time
from collections.abc import AsyncIterator
from datetime import UTC
from functools import lru_cache
from typing import Any

import anyio.to_thread
from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse, Response

from app.api.deps import LanguageDep, RepositoryDep, RunnerDep, SettingsDep
from app.api.holds import student_hold
from app.core.errors import not_found
from app.exports.public import graded_report, public_report
from app.exports.release import Hold
from app.http.bounded_work import off_loop
from app.http.headers import framed_by
from app.http.streams import HeldStream, take_stream_slot
from app.lti.deep_linking import plain_origin
from app.storage.lti_people import LtiPeople
from app.storage.models import STATE_DONE, STATE_RUNNING, Submission
from app.storage.repository import Repository
from app.views.favicon import favicon_ico
from app.views.i18n import UI, strings
from app.views.instructor_text import instructor_strings, owner_of
from app.views.legend import legend_svg
from app.views.result_view import build_view
from app.views.source_view import HIGHLIGHT_BOUND_S, MAX_LINES, highlight_css
from app.views.templating import YEAR_S, page_templates
from grader import RejectedSource, decode_shader

router = APIRouter(include_in_schema=False)
templates = page_templates()
_IMAGES_WAIT_S = 15.0  # how long the event stream waits for the pictures after the verdict


def _context(lang: str, **context: object) -> dict[str, Any]:
    return {"lang": lang, "t": strings(lang), "ui": UI, **context}


def _page(request: Request, name: str, lang: str, status_code: int = 200, **context: object) -> HTMLResponse:
    response = templates.TemplateResponse(request, name, _context(lang, **context), status_code=status_code)
    if request.query_params.get("lang") in ("ja", "en"):
        response.set_cookie("lang", lang, max_age=365 * 86400, samesite="lax")
    return response


def student_source(row: Submission) -> str:
    """The student's file as text, the way the grader read it (BOM and CRLF removed)."""
    try:
        return decode_shader(row.source, max_bytes=max(len(row.source), 1)).text
    except RejectedSource:
        return row.source.decode("utf-8", errors="replace").replace("\r\n", "\n")


def body_context(row: Submission, lang: str, hold: Hold | None = None) -> dict[str, Any]:
    """What the graded part of the page needs (empty while the row is not graded); `hold`:
    the hidden sets' release for a student reader (app.exports.release).

    Up to seconds of work on a pathological source (the highlighting, bounded in
    app.views.source_view): call it from a thread, never on the event loop."""
    graded = graded_report(row)
    if graded is None:
        return {"view": None, "images_ready": False}
    report = public_report(graded)  # the view shows hidden frames as pass or fail only
    source = "" if report.status == "rejected" and not row.source.strip() else student_source(row)
    view = build_view(report, source, lang, hold)
    t = strings(lang)
    return {
        "view": view,
        "images_ready": bool(row.images_ready) or not view.course_frames,
        "legend_svg": legend_svg(view.tolerance, t["tolerance"]),
        "source_bound_s": HIGHLIGHT_BOUND_S,
        "source_max_lines": MAX_LINES,
    }


def waiting_stage(row: Submission) -> str:
    """What a student waits on: queued, then the worker's stage (compiling, running,
    scoring; compiling until the worker has said), done once stored."""
    if row.state == STATE_DONE:
        return "done"
    if row.state == STATE_RUNNING:
        return row.stage if row.stage in ("compiling", "running", "scoring") else "compiling"
    return "queued"


async def _row(repository: Repository, submission_id: str) -> Submission | None:
    if len(submission_id) > 40:
        return None
    return await anyio.to_thread.run_sync(repository.get_submission, submission_id)


@router.get("/", response_class=HTMLResponse)
async def upload_page(request: Request, lang: LanguageDep, settings: SettingsDep) -> HTMLResponse:
    return _page(
        request, "index.html", lang, max_file_bytes=settings.max_file_bytes, it=instructor_strings(lang)
    )


@router.get("/s/{submission_id}", response_class=HTMLResponse)
async def result_page(
    request: Request, lang: LanguageDep, settings: SettingsDep, repository: RepositoryDep, submission_id: str
) -> HTMLResponse:
    row = await _row(repository, submission_id)
    if row is None:
        return _page(request, "not_found.html", lang, status_code=404)
    hold = await student_hold(request, settings, repository, row)
    created = row.created_at  # SQLite gives it back without its zone, which is UTC
    created = created if created.tzinfo else created.replace(tzinfo=UTC)

    def draw() -> HTMLResponse:  # the highlighting and the page's thousands of lines: off the loop
        return _page(
            request,
            "result.html",
            lang,
            submission_id=row.id,
            filename=row.filename,
            # a batch's file has its Moodle owner, a student's upload the name typed in
            student=owner_of(row.participant_name or row.student, row.participant_id, lang),
            state=row.state,
            stage=waiting_stage(row),
            created_at=created.isoformat(),
            created_display=created.strftime("%Y-%m-%d %H:%M UTC"),
            **body_context(row, lang, hold),
        )

    response = await off_loop(request, draw)
    people: LtiPeople = request.app.state.lti_people
    issuer = await anyio.to_thread.run_sync(people.issuer_of, row.id)
    origin = plain_origin(issuer or "")
    if origin is not None:  # launched from a course: its platform may show it in its frame
        response.headers["Content-Security-Policy"] = framed_by(request, origin)
    return response


def _graded_part(row: Submission, lang: str, hold: Hold | None) -> tuple[dict[str, Any], str]:
    """The graded part of the page as HTML, for the event stream (call it from a thread)."""
    context = body_context(row, lang, hold)
    html = templates.env.get_template("result_body.html").render(
        _context(lang, submission_id=row.id, **context)
    )
    return context, html


def _event(name: str, data: dict[str, Any]) -> str:
    return f"event: {name}\ndata: {json.dumps(data, ensure_ascii=False)}\n\n"


@router.get("/s/{submission_id}/events")
async def result_events(
    request: Request,
    lang: LanguageDep,
    settings: SettingsDep,
    repository: RepositoryDep,
    runner: RunnerDep,
    submission_id: str,
) -> HeldStream:
    """`state` while grading (queued, compiling, running, scoring: each stage once, as it
    begins), `done` with the graded part of the page as HTML, then `images` once the
    pictures are stored."""
    row = await _row(repository, submission_id)
    if row is None:
        raise not_found()
    t = strings(lang)
    hold = await student_hold(request, settings, repository, row)  # the page's own reader's

    async def stream() -> AsyncIterator[str]:
        current: Submission | None = row
        last = ""
        deadline = time.monotonic() + settings.timeout_s + 60.0
        while current is not None and current.state != STATE_DONE:
            stage = waiting_stage(current)
            if stage != last:
                last = stage
                yield _event("state", {"state": last, "text": t.get(f"stage_{last}", last)})
            if time.monotonic() > deadline or await request.is_disconnected():
                yield _event("lost", {"text": t["stage_lost"]})
                return
            await runner.wait(submission_id, 0.25)  # returns at once when the grade is stored
            current = await _row(repository, submission_id)
        if current is None:
            return
        context, html = await off_loop(request, _graded_part, current, lang, hold)
        yield _event("done", {"verdict": context["view"].verdict, "html": html,
                              "headline": context["view"].headline,
                              "images_ready": context["images_ready"]})  # fmt: skip
        ready = context["images_ready"]
        until = time.monotonic() + _IMAGES_WAIT_S
        while not ready and time.monotonic() < until and not await request.is_disconnected():
            await asyncio.sleep(0.1)
            latest = await _row(repository, submission_id)
            ready = latest is not None and bool(latest.images_ready)
        yield _event("images", {"ready": ready})

    headers = {"Cache-Control": "no-store", "X-Accel-Buffering": "no"}
    give_back = take_stream_slot(request)  # 429 past the caps (app.http.streams)
    return HeldStream(stream(), give_back, media_type="text/event-stream", headers=headers)


@lru_cache(maxsize=1)
def _highlight_css() -> bytes:
    rules = [
        line
        for line in highlight_css().splitlines()
        if line.startswith(".source .code ") and not line.startswith(".source .code {")
    ]
    return "\n".join(rules).encode()


def highlight_css_url() -> str:
    """The stylesheet's address, named by its content (cached a year, like /static's)."""
    return f"/assets/highlight.css?v={hashlib.sha256(_highlight_css()).hexdigest()[:12]}"


templates.env.globals["highlight_css_url"] = highlight_css_url


@router.get("/assets/highlight.css")
async def highlight_stylesheet() -> Response:
    cache = f"public, max-age={YEAR_S}, immutable"
    return Response(_highlight_css(), media_type="text/css", headers={"Cache-Control": cache})


@router.get("/favicon.ico")
async def favicon() -> Response:
    return Response(
        favicon_ico(), media_type="image/x-icon", headers={"Cache-Control": "public, max-age=604800"}
    )
