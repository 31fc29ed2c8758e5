"""Dependencies of the routes, as Annotated aliases: settings, storage, runner, auth, language."""

from __future__ import annotations

from typing import Annotated

import anyio.to_thread
from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from app.auth.session import from_other_site, has_session
from app.auth.throttle import LoginThrottle
from app.core.config import Settings
from app.core.errors import APIError
from app.core.security import token_matches
from app.grading.runner import JobRunner
from app.http.ratelimit import Limiter
from app.storage.attempts import AttemptBook
from app.storage.files import ImageStore
from app.storage.repository import Repository
from app.views.i18n import choose_language
from grader import Text


# Dependencies that only read the app's state or the request's headers are `async`:
# FastAPI runs a plain `def` dependency in its thread pool, a hop there and back for
# each (an upload took four before its route began; docs/engine-bench.md, "Upload to
# verdict: where the service's part goes").  Those that read the database stay plain.
async def _settings(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


async def _repository(request: Request) -> Repository:
    repository: Repository = request.app.state.repository
    return repository


async def _runner(request: Request) -> JobRunner:
    runner: JobRunner = request.app.state.runner
    return runner


async def _files(request: Request) -> ImageStore:
    files: ImageStore = request.app.state.files
    return files


async def _attempts(request: Request) -> AttemptBook:
    repository: Repository = request.app.state.repository
    return AttemptBook(repository.sessions)  # no state of its own: the repository's sessions


async def _limiter(request: Request) -> Limiter:
    limiter: Limiter = request.app.state.limiter
    return limiter


_bearer = HTTPBearer(auto_error=False, description="GRADER_INSTRUCTOR_TOKEN")


def client_address(request: Request) -> str:
    return request.client.host if request.client else "unknown"


def login_throttled(retry: float) -> APIError:
    """The answer to an instructor token sent while its address is throttled."""
    wait = max(1, round(retry))
    return APIError(
        429,
        "login_throttled",
        Text(
            f"Too many wrong instructor tokens; try again in {wait} s.",
            f"教員用トークンの誤りが多すぎます。{wait} 秒後にもう一度試してください。",
        ),
        headers={"Retry-After": str(wait)},
    )


def instructor_refusal(request: Request) -> APIError | None:
    """Why this request may not use an instructor endpoint, or None.  Reads the headers
    only, so the body limit's guard runs it before any of an upload is read: the bearer
    token of scripts, or the session cookie of the browser's instructor pages.  A session
    is looked up in the database, and wrong tokens are throttled (app.auth.throttle):
    call it from a thread."""
    scheme, _, given = request.headers.get("authorization", "").partition(" ")
    bearer = given.strip() if scheme.lower() == "bearer" else ""
    if not bearer and has_session(request):  # the browser's instructor pages
        if from_other_site(request):
            return APIError(
                403,
                "cross_site",
                Text(
                    "Refused: this request was sent from another site.",
                    "他のサイトから送られたリクエストなので拒否しました。",
                ),
            )
        return None
    if not bearer:
        return APIError(
            401,
            "unauthorized",
            Text(
                "This endpoint is for instructors: send 'Authorization: Bearer <GRADER_INSTRUCTOR_TOKEN>'.",
                "教員用のエンドポイントです。"
                "'Authorization: Bearer <GRADER_INSTRUCTOR_TOKEN>' を付けてください。",
            ),
            headers={"WWW-Authenticate": "Bearer"},
        )
    throttle: LoginThrottle = request.app.state.login_throttle
    address = client_address(request)
    retry = throttle.wait(address)
    if retry > 0:
        return login_throttled(retry)
    if not token_matches(bearer, request.app.state.instructor_token):
        throttle.failed(address)
        return APIError(
            403, "forbidden", Text("The instructor token is wrong.", "教員用トークンが違います。")
        )
    throttle.succeeded(address)
    return None


async def instructor_guard(request: Request) -> APIError | None:
    return await anyio.to_thread.run_sync(instructor_refusal, request)


async def upload_rate_guard(request: Request) -> APIError | None:
    """A student upload takes a token from its client's bucket (429 when empty), before
    the upload is read."""
    limiter: Limiter = request.app.state.limiter
    client = request.client.host if request.client else "unknown"
    retry = await limiter.acquire(client)
    if retry <= 0:
        return None
    return APIError(
        429,
        "rate_limited",
        Text(
            f"Too many uploads from your address; try again in {retry:.0f} s.",
            f"アップロードが多すぎます。{retry:.0f} 秒後にもう一度試してください。",
        ),
        headers={"Retry-After": str(max(1, round(retry)))},
    )


def _instructor(
    request: Request, _credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)]
) -> None:
    # `_credentials` puts the bearer scheme into the OpenAPI document; the check is shared
    # with the body limit's guard, which runs first for requests with a body.
    refusal = instructor_refusal(request)
    if refusal is not None:
        raise refusal


async def _language(request: Request) -> str:
    return choose_language(
        request.query_params.get("lang"), request.cookies.get("lang"), request.headers.get("accept-language")
    )


SettingsDep = Annotated[Settings, Depends(_settings)]
RepositoryDep = Annotated[Repository, Depends(_repository)]
RunnerDep = Annotated[JobRunner, Depends(_runner)]
FilesDep = Annotated[ImageStore, Depends(_files)]
LimiterDep = Annotated[Limiter, Depends(_limiter)]
AttemptsDep = Annotated[AttemptBook, Depends(_attempts)]
Instructor = Depends(_instructor)
LanguageDep = Annotated[str, Depends(_language)]
