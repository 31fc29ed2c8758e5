"""`create_app`: the FastAPI application, its storage and its job runner.

The runner's worker pool starts with the app and stops with it.  Tests may hand in a
pool of their own (shared between apps, so it starts once per test session).  With
`GRADER_BROKER_URL` set, the runner is the queue backend's instead: this process then
publishes jobs and never grades (docs/scale-out.md).
"""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from pathlib import Path

import anyio.to_thread
from fastapi import FastAPI
from fastapi.staticfiles import StaticFiles

from app.api.bodyrules import body_rules
from app.api.routes import batches, health, pages, sets, submissions
from app.core.bodylimit import BodyLimit
from app.core.config import Settings, get_settings
from app.core.errors import install_error_handlers
from app.core.headers import HeaderedFastAPI
from app.core.jsonsafe import FiniteJSONResponse
from app.core.ratelimit import Limiter, RateLimiter, RedisRateLimiter
from app.core.security import ensure_hidden_seed, ensure_instructor_token
from app.services.grading import current_config
from app.services.runner import JobRunner, LocalJobRunner
from app.storage.database import init_database
from app.storage.files import ImageStore, make_store
from app.storage.repository import Repository
from grader.worker import PoolConfig, WorkerPool

log = logging.getLogger("app")
STATIC = Path(__file__).resolve().parent / "static"


def _limiter(settings: Settings) -> Limiter:
    """Shared by every web process through Redis when there is one, else this process's own."""
    url = settings.shared_redis_url
    if url:
        return RedisRateLimiter(
            url, settings.rate_limit_per_minute, settings.rate_limit_burst, settings.queue_name
        )
    return RateLimiter(settings.rate_limit_per_minute, settings.rate_limit_burst)


def create_app(
    settings: Settings | None = None,
    pool: WorkerPool | None = None,
    runner_factory: Callable[[Settings, Repository, ImageStore], Awaitable[JobRunner]] | None = None,
) -> FastAPI:
    resolved: Settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        nonlocal resolved
        resolved.data_dir.mkdir(parents=True, exist_ok=True)
        seed = ensure_hidden_seed(resolved.hidden_seed, resolved.data_dir)
        resolved = resolved.model_copy(update={"hidden_seed": seed})
        token, generated = ensure_instructor_token(resolved.instructor_token, resolved.data_dir)
        if generated:
            print(
                f"grader: generated an instructor token (kept in {resolved.data_dir / 'instructor-token'}):\n"
                f"  GRADER_INSTRUCTOR_TOKEN={token}",
                flush=True,
            )
        engine, sessions = init_database(resolved.sqlalchemy_url)
        repository = Repository(sessions)
        files = make_store(resolved.images_in_database, resolved.data_dir, sessions)
        own_pool: WorkerPool | None = None
        if runner_factory is not None:
            runner = await runner_factory(resolved, repository, files)
        elif resolved.queued:
            from app.services.queue import CeleryJobRunner  # needs the `scale` extra

            runner = CeleryJobRunner(resolved, repository, files)
        else:
            worker_pool = pool
            if worker_pool is None:
                pool_config = PoolConfig(
                    workers=resolved.workers,
                    memory_limit_mb=resolved.memory_limit_mb,
                    warm_up=resolved.grade_config(images=True),
                )
                own_pool = worker_pool = await anyio.to_thread.run_sync(WorkerPool, pool_config)
            runner = LocalJobRunner(
                worker_pool,
                repository,
                files,
                lambda images: current_config(resolved, repository, images=images),
                batch_images=resolved.batch_images,
            )
        app.state.settings = resolved
        app.state.instructor_token = token
        app.state.repository = repository
        app.state.files = files
        app.state.runner = runner
        app.state.limiter = limiter = _limiter(resolved)
        await anyio.to_thread.run_sync(runner.start)
        try:
            yield
        finally:
            await anyio.to_thread.run_sync(runner.stop)
            await limiter.close()
            if own_pool is not None:
                await anyio.to_thread.run_sync(own_pool.close)
            engine.dispose()

    app = HeaderedFastAPI(
        title="ggsample10 shader grader",
        summary="Grades GLSL vertex shaders of the SH-irradiance homework.",
        version="0.1.0",
        lifespan=lifespan,
        default_response_class=FiniteJSONResponse,
    )
    install_error_handlers(app)

    rules, default_rule = body_rules(resolved)
    app.add_middleware(BodyLimit, rules=rules, default=default_rule)
    app.include_router(health.router)
    app.include_router(submissions.router)
    app.include_router(batches.router)
    app.include_router(sets.router)
    app.include_router(pages.router)
    app.mount("/static", StaticFiles(directory=STATIC), name="static")
    return app
