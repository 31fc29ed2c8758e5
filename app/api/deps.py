"""Dependencies of the routes, as Annotated aliases: settings, storage, runner, auth, language."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from app.core.config import Settings
from app.core.errors import APIError
from app.core.i18n import choose_language
from app.core.ratelimit import Limiter
from app.core.security import token_matches
from app.core.session import from_other_site, has_session
from app.grading.runner import JobRunner
from app.storage.files import ImageStore
from app.storage.repository import Repository


def _settings(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


def _repository(request: Request) -> Repository:
    repository: Repository = request.app.state.repository
    return repository


def _runner(request: Request) -> JobRunner:
    runner: JobRunner = request.app.state.runner
    return runner


def _files(request: Request) -> ImageStore:
    files: ImageStore = request.app.state.files
    return files


def _limiter(request: Request) -> Limiter:
    limiter: Limiter = request.app.state.limiter
    return limiter


_bearer = HTTPBearer(auto_error=False, description="GRADER_INSTRUCTOR_TOKEN")


def _instructor(
    request: Request, credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)]
) -> None:
    if credentials is None and has_session(request):  # the browser's instructor pages
        if from_other_site(request):
            raise APIError(
                403,
                "cross_site",
                "Refused: this request was sent from another site.",
                "他のサイトから送られたリクエストなので拒否しました。",
            )
        return
    if credentials is None or credentials.scheme.lower() != "bearer":
        raise APIError(
            401,
            "unauthorized",
            "This endpoint is for instructors: send 'Authorization: Bearer <GRADER_INSTRUCTOR_TOKEN>'.",
            "教員用のエンドポイントです。"
            "'Authorization: Bearer <GRADER_INSTRUCTOR_TOKEN>' を付けてください。",
            headers={"WWW-Authenticate": "Bearer"},
        )
    if not token_matches(credentials.credentials, request.app.state.instructor_token):
        raise APIError(403, "forbidden", "The instructor token is wrong.", "教員用トークンが違います。")


def _language(request: Request) -> str:
    return choose_language(
        request.query_params.get("lang"), request.cookies.get("lang"), request.headers.get("accept-language")
    )


SettingsDep = Annotated[Settings, Depends(_settings)]
RepositoryDep = Annotated[Repository, Depends(_repository)]
RunnerDep = Annotated[JobRunner, Depends(_runner)]
FilesDep = Annotated[ImageStore, Depends(_files)]
LimiterDep = Annotated[Limiter, Depends(_limiter)]
Instructor = Depends(_instructor)
LanguageDep = Annotated[str, Depends(_language)]
