"""`create_app`: the FastAPI application, its storage and its job runner.

The lifespan runs named steps: prepare the data dir (hidden seed, instructor token),
open the storage, start the runner, and the limiter; it closes them in reverse.
The runner's worker pool starts with the app and stops with it.  Tests may hand in a
pool of their own (shared between apps, so it starts once per test session).  With
`GRADER_BROKER_URL` set, the runner is the queue backend's instead: this process then
publishes jobs and never grades (docs/scale-out.md).
"""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import AsyncExitStack, asynccontextmanager
from pathlib import Path

import anyio.to_thread
from fastapi import FastAPI
from starlette.middleware.gzip import GZipMiddleware

from app.api.bodyrules import SET_FILE_BYTES, body_rules
from app.api.openapi import install_docs, install_openapi
from app.api.routes import (
    batch_insights,
    batches,
    health,
    instructor,
    lti,
    lti_instructor,
    metrics,
    pages,
    sets,
    students,
    submissions,
)
from app.auth.session import MAX_AGE_S
from app.auth.throttle import LoginThrottle
from app.core.config import Settings, get_settings
from app.core.errors import install_error_handlers
from app.core.security import ensure_hidden_seed, ensure_instructor_token, keep_private
from app.grading.runner import JobRunner, LocalJobRunner
from app.grading.store import StoredGrading
from app.http.bodylimit import BodyLimit
from app.http.bounded_work import heavy_work_limiter
from app.http.headers import install_response_layers
from app.http.projection_gate import ProjectionAdmission, ProjectionGate
from app.http.ratelimit import Limiter, RateLimiter
from app.http.server import TrustedProxies, trusted_proxies
from app.http.streams import StreamSlots
from app.loop_watch import watching_the_loop
from app.lti.keys import ensure_tool_keys
from app.lti.launch import LtiTool
from app.lti.outbox import ScoreSender
from app.metrics import AppMetrics, MetricsMiddleware
from app.storage.database import init_database
from app.storage.files import ImageStore, make_store
from app.storage.lti_people import LtiPeople
from app.storage.lti_registry import LaunchCache, PlatformRegistry
from app.storage.lti_scores import ScoreOutbox
from app.storage.repository import Repository
from app.storage.sessions import SessionBook
from app.views.error_pages import install_error_pages, page_for_browser
from app.views.templating import VersionedStatic
from grader import PoolConfig, WorkerPool

log = logging.getLogger("app")
STATIC = Path(__file__).resolve().parent / "static"


def _limiter(settings: Settings) -> Limiter:
    """Shared by every web process through Redis when there is one, else this process's own."""
    return RateLimiter(
        settings.rate_limit_per_minute,
        settings.rate_limit_burst,
        redis_url=settings.shared_redis_url,
        prefix=settings.queue_name,
    )


RunnerFactory = Callable[[Settings, Repository, ImageStore], Awaitable[JobRunner]]


def _prepare_data_dir(settings: Settings) -> tuple[Settings, str]:
    """The data dir, the hidden seed kept in it, and the instructor token (made on first start)."""
    keep_private(settings.data_dir)  # 0700/0600 for everything made from here on
    seed = ensure_hidden_seed(settings.hidden_seed, settings.data_dir)
    settings = settings.model_copy(update={"hidden_seed": seed})
    token, generated = ensure_instructor_token(settings.instructor_token, settings.data_dir)
    if generated:
        print(
            f"grader: generated an instructor token (kept in {settings.data_dir / 'instructor-token'}):\n"
            f"  GRADER_INSTRUCTOR_TOKEN={token}",
            flush=True,
        )
    return settings, token


def _open_storage(settings: Settings, stack: AsyncExitStack) -> tuple[Repository, ImageStore]:
    """The database (migrated) and the image store; the connections close with `stack`."""
    engine, sessions = init_database(settings.sqlalchemy_url)
    stack.callback(engine.dispose)
    return Repository(sessions), make_store(settings.images_in_database, settings.data_dir, sessions)


async def _make_runner(
    settings: Settings,
    repository: Repository,
    files: ImageStore,
    pool: WorkerPool | None,
    runner_factory: RunnerFactory | None,
    stack: AsyncExitStack,
    app_metrics: AppMetrics,
) -> JobRunner:
    """The factory's runner, the queue backend's, or threads over a pool (the given one or
    one of this app's own, which closes with `stack`)."""
    if runner_factory is not None:
        return await runner_factory(settings, repository, files)
    if settings.queued:
        from app.grading.queue import CeleryJobRunner  # needs the `scale` extra

        return CeleryJobRunner(settings, repository, files)
    if pool is None:
        pool_config = PoolConfig(
            workers=settings.workers,
            memory_limit_mb=settings.memory_limit_mb,
            warm_up=settings.grade_config(images=True),
        )
        pool = await anyio.to_thread.run_sync(WorkerPool, pool_config)
        stack.push_async_callback(anyio.to_thread.run_sync, pool.close)
    return LocalJobRunner(
        StoredGrading(settings, pool, repository, files, on_graded=app_metrics.grades.observe)
    )


def _open_lti(app: FastAPI, settings: Settings, repository: Repository, stack: AsyncExitStack) -> None:
    """LTI 1.3 (docs/lti.md): the tool's keys (made at the first start), the registrations,
    and the sender of the scores owed to platforms, which stops with `stack`."""
    sessions = repository.sessions
    app.state.lti = LtiTool(
        PlatformRegistry(sessions), LaunchCache(sessions), ensure_tool_keys(settings.data_dir)
    )
    app.state.lti_people = LtiPeople(sessions)
    app.state.lti_outbox = ScoreOutbox(sessions)
    sender = ScoreSender(
        app.state.lti, app.state.lti_people, app.state.lti_outbox,
        settings.lti_poll_s, settings.lti_retry_first_s, settings.lti_retry_max_s, settings.release_hidden_at,
    )  # fmt: skip
    sender.start()
    stack.callback(sender.stop)


async def _start_runner(runner: JobRunner, stack: AsyncExitStack) -> None:
    await anyio.to_thread.run_sync(runner.start)
    stack.push_async_callback(anyio.to_thread.run_sync, runner.stop)


def create_app(
    settings: Settings | None = None,
    pool: WorkerPool | None = None,
    runner_factory: RunnerFactory | None = None,
) -> FastAPI:
    resolved: Settings = settings or get_settings()
    app_metrics = AppMetrics(backend="celery" if resolved.queued else "local")

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        nonlocal resolved
        async with AsyncExitStack() as stack:
            resolved, token = _prepare_data_dir(resolved)
            repository, files = _open_storage(resolved, stack)
            runner = await _make_runner(resolved, repository, files, pool, runner_factory, stack, app_metrics)
            limiter = _limiter(resolved)
            stack.push_async_callback(limiter.close)
            app.state.settings = resolved
            app.state.instructor_token = token
            app.state.repository = repository
            app.state.files = files
            app.state.runner = runner
            app.state.limiter = limiter
            # Instructor sessions and failed logins (issue 24, item 5).
            app.state.session_book = SessionBook(repository.sessions, MAX_AGE_S)
            app.state.login_throttle = LoginThrottle(
                resolved.login_failures_per_address, resolved.login_failures_overall
            )
            stack.callback(app.state.login_throttle.close)
            app.state.streams = StreamSlots(resolved.max_streams_per_client, resolved.max_streams)
            app.state.heavy_work = heavy_work_limiter()
            _open_lti(app, resolved, repository, stack)
            app_metrics.watch(repository.job_counts, runner.health)
            await stack.enter_async_context(watching_the_loop(app_metrics.registry))
            await _start_runner(runner, stack)
            yield

    app = FastAPI(
        title="ggsample10 shader grader",
        summary="Grades GLSL vertex shaders of the SH-irradiance homework.",
        version="0.1.0",
        lifespan=lifespan,
        docs_url=None,  # served by install_docs, from this machine
        redoc_url=None,
    )
    app.state.metrics = app_metrics
    install_error_handlers(app)
    install_openapi(app)
    install_docs(app)

    rules, default_rule = body_rules(resolved)
    # Inside the body limit, so a map upload's token is checked first (app/http/projection_gate.py).
    gate = ProjectionGate(resolved.map_projections, resolved.map_projections_waiting)
    app.state.projection_gate = gate
    app.add_middleware(
        ProjectionAdmission, gate=gate, threshold=SET_FILE_BYTES + 64 * 1024, page_for=page_for_browser
    )
    app.add_middleware(BodyLimit, rules=rules, default=default_rule, page_for=page_for_browser)
    app.add_middleware(MetricsMiddleware, metrics=app_metrics)
    # pages, scripts, styles, SVG charts and JSON go compressed (event streams and images don't)
    app.add_middleware(GZipMiddleware, minimum_size=1000, compresslevel=6)
    install_response_layers(app)  # outermost: after every other middleware
    if trusted_proxies(resolved):  # outside even those: the client's address comes first
        app.add_middleware(TrustedProxies, trusted_hosts=trusted_proxies(resolved))
    app.include_router(health.router)
    app.include_router(submissions.router)
    app.include_router(batch_insights.router)
    app.include_router(batches.router)
    app.include_router(sets.router)
    app.include_router(metrics.router)
    app.include_router(pages.router)
    app.include_router(lti.router)
    app.include_router(lti.api)
    instructor.install(app)
    app.include_router(lti_instructor.router)
    app.include_router(students.router)
    app.mount("/static", VersionedStatic(directory=STATIC), name="static")
    install_error_pages(app)  # last: wraps the JSON error handlers installed above
    return app
