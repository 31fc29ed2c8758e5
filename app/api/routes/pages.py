"""The two pages students see: the upload page and the result page (Jinja2, no build step)."""

from __future__ import annotations

from pathlib import Path

import anyio.to_thread
from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse
from fastapi.templating import Jinja2Templates

from app.api.deps import LanguageDep, RepositoryDep
from app.core.errors import not_found
from app.core.i18n import UI, strings
from app.core.instructor_text import instructor_strings

router = APIRouter(include_in_schema=False)
templates = Jinja2Templates(directory=str(Path(__file__).resolve().parent.parent.parent / "templates"))


def _page(request: Request, name: str, lang: str, **context: object) -> HTMLResponse:
    response = templates.TemplateResponse(
        request, name, {"lang": lang, "t": strings(lang), "ui": UI, **context}
    )
    if request.query_params.get("lang") in ("ja", "en"):
        response.set_cookie("lang", lang, max_age=365 * 86400, samesite="lax")
    return response


@router.get("/", response_class=HTMLResponse)
async def upload_page(request: Request, lang: LanguageDep) -> HTMLResponse:
    return _page(request, "index.html", lang, it=instructor_strings(lang))


@router.get("/s/{submission_id}", response_class=HTMLResponse)
async def result_page(
    request: Request, lang: LanguageDep, repository: RepositoryDep, submission_id: str
) -> HTMLResponse:
    row = (
        await anyio.to_thread.run_sync(repository.get_submission, submission_id)
        if len(submission_id) <= 40
        else None
    )
    if row is None:
        raise not_found()
    return _page(request, "result.html", lang, submission_id=row.id, filename=row.filename)
