"""Every setting of the service, read from the environment once and injected.

Names are `GRADER_*` except `DATABASE_URL`, the name every hosting platform uses.
Scaled out (docs/scale-out.md): `DATABASE_URL=postgresql+psycopg://...` puts the state
in PostgreSQL and `GRADER_BROKER_URL=redis://...` or `amqp://...` sends grading to
Celery workers (`python -m app.worker`), which read these same settings.
"""

from __future__ import annotations

from dataclasses import replace
from datetime import datetime
from functools import lru_cache
from pathlib import Path
from typing import Literal
from urllib.parse import urlsplit, urlunsplit
from zoneinfo import ZoneInfo, ZoneInfoNotFoundError

from pydantic import AliasChoices, Field, field_validator, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from app.core.security import MAKE_SEED, seed_problem, token_problem
from grader import GradeConfig


class Settings(BaseSettings):
    # populate_by_name: code (and tests) may pass `database_url=`, the environment says
    # DATABASE_URL; without it pydantic-settings versions disagree on which one counts.
    model_config = SettingsConfigDict(env_prefix="GRADER_", extra="ignore", populate_by_name=True)

    data_dir: Path = Field(Path("var"), description="all state: the database, images, previews, token")
    instructor_token: str | None = Field(
        None, description="bearer token of the instructor endpoints; generated at first start if unset"
    )
    database_url: str | None = Field(
        None,
        validation_alias=AliasChoices("DATABASE_URL", "GRADER_DATABASE_URL"),
        description="SQLAlchemy URL; default SQLite (WAL) at $GRADER_DATA_DIR/grader.db",
    )
    workers: int = Field(2, ge=1, le=64, description="grading worker processes (one EGL context each)")
    timeout_s: float = Field(10.0, gt=0, description="wall-clock limit of one grading job")
    memory_limit_mb: int = Field(4096, ge=256, description="address-space limit of a worker")
    max_active_per_client: int = Field(
        1, ge=1, le=64, description="jobs of one client (address) graded at once; the rest wait their turn"
    )
    scene: str = Field("ggsample10", description="the scene graded against")
    mesh: Path | None = Field(None, description="Wavefront OBJ to grade on (e.g. the course's bunny.obj)")
    hidden_sets: int = Field(4, ge=0, le=32, description="hidden coefficient sets graded per submission")
    hidden_seed: int | None = Field(
        None,
        description="seed of the hidden sets; generated at first start and kept in the data dir if unset",
    )
    release_hidden_at: datetime | None = Field(
        None,
        description="students see the hidden sets' results from this moment on (ISO 8601 with its "
        "zone, e.g. 2027-01-20T09:00+09:00); a batch may set its own; default: at once",
    )
    time_zone: str = Field(
        "Asia/Tokyo",
        description="the IANA zone of times in CSV exports (pages show the reader's own zone)",
    )
    max_file_bytes: int = Field(64 * 1024, ge=1, description="largest shader file accepted (413 above)")
    max_archive_bytes: int = Field(50 * 1024 * 1024, ge=1, description="largest batch upload (413 above)")
    max_worksheet_bytes: int = Field(
        10 * 1024 * 1024, ge=1, description="largest Moodle grading worksheet accepted (413 above)"
    )
    max_zip_members: int = Field(2000, ge=1, description="most entries a zip may have (400 above)")
    max_map_bytes: int = Field(
        64 * 1024 * 1024, ge=1, description="largest light-probe file POST /api/sets projects (413 above)"
    )
    map_timeout_s: float = Field(
        120.0, gt=0, description="wall-clock limit of projecting one uploaded light probe"
    )
    # The projection gate (app/http/projection_gate.py): instructors cannot starve students.
    map_projections: int = Field(
        1, ge=1, le=8, description="light-probe projections run at once (POST /api/sets with a map)"
    )
    map_projections_waiting: int = Field(
        4, ge=0, le=64, description="projections kept waiting for their turn beyond those (429 above)"
    )
    max_zip_bytes: int = Field(
        100 * 1024 * 1024, ge=1, description="most uncompressed bytes read from a zip (400 above)"
    )
    rate_limit_per_minute: int = Field(
        30, ge=1, description="student uploads per client address per minute (429 above)"
    )
    rate_limit_burst: int = Field(60, ge=1, description="uploads a client may send at once")
    max_streams_per_client: int = Field(
        16, ge=1, description="open event streams (live progress) per client address (429 above)"
    )
    max_streams: int = Field(
        256, ge=1, description="open event streams of this web process in all (429 above)"
    )
    trusted_proxies: str = Field(
        "",
        description="comma-separated addresses or networks of reverse proxies whose "
        "X-Forwarded-For/-Proto are believed (default: none, the peer is the client)",
    )
    header_timeout_s: float = Field(
        10.0, gt=0, description="a request's line and headers must arrive within this (else closed)"
    )
    keep_alive_s: int = Field(5, ge=1, description="an idle keep-alive connection is closed after this")
    batch_images: bool = Field(
        False, description="draw images while batch-grading (else drawn when a result page asks)"
    )

    broker_url: str | None = Field(
        None,
        description="Celery broker (redis://host:6379/0 or amqp://user:pass@host//); "
        "set, the web process never grades and `python -m app.worker` does",
    )
    queue_name: str = Field(
        "shgrader", pattern=r"^[A-Za-z0-9_.-]{1,64}$", description="the broker's queue (one per installation)"
    )
    redis_url: str | None = Field(
        None,
        description="Redis shared by the web processes (the rate limiter); "
        "default the broker when it is Redis",
    )
    image_store: Literal["auto", "files", "database"] = Field(
        "auto",
        description="where images and previews live; auto: the database when a broker is set, else files",
    )
    visibility_timeout_s: float | None = Field(
        None,
        gt=0,
        description="Redis broker: an unacknowledged job (its worker killed) goes to another worker "
        "after this long; default a job's lease + 5 s (2 x GRADER_TIMEOUT_S + 10)",
    )
    wait_timeout_s: float | None = Field(
        None,
        gt=0,
        description="longest an upload with ?wait=true waits for its grade before 202 (503 with "
        "fail_on_error) and Retry-After; default GRADER_TIMEOUT_S + 60",
    )
    wait_poll_s: float = Field(
        0.05, gt=0, le=5.0, description="queue backend: how often a waiting request looks at the database"
    )

    # Failed instructor logins (form and bearer token): app.auth.throttle.
    login_failures_per_address: int = Field(
        10, ge=1, description="wrong instructor tokens an address may send a minute (429 above)"
    )
    login_failures_overall: int = Field(
        100,
        ge=1,
        description="wrong instructor tokens a minute from all addresses together (429 above, "
        "except for addresses that have proved the token)",
    )

    # LTI 1.3 (docs/lti.md): the scores outbox's sender, and how long a launch's page works.
    lti_poll_s: float = Field(
        1.0, gt=0, le=60, description="LTI: how often newly graded launch submissions are looked for"
    )
    lti_retry_first_s: float = Field(
        5.0, gt=0, description="LTI: wait after a score the platform did not take (doubles each time)"
    )
    lti_retry_max_s: float = Field(600.0, gt=0, description="LTI: the longest wait between two tries")
    lti_ticket_hours: float = Field(
        8.0, gt=0, le=72, description="LTI: how long a student's launched upload page keeps working"
    )

    @field_validator("hidden_seed", mode="before")
    @classmethod
    def _seed_is_a_number(cls, value: object) -> object:
        # Said here, with the way to make one, rather than as pydantic's "not an integer".
        if isinstance(value, str) and value.strip() and not value.strip().isdigit():
            raise ValueError(f"GRADER_HIDDEN_SEED must be a whole number; make one with: {MAKE_SEED}")
        return value

    @field_validator("hidden_seed")
    @classmethod
    def _seed_is_long(cls, value: int | None) -> int | None:
        problem = None if value is None else seed_problem(value)
        if problem:
            raise ValueError(problem)
        return value

    @field_validator("time_zone")
    @classmethod
    def _zone_is_known(cls, value: str) -> str:
        try:
            ZoneInfo(value)
        except (ZoneInfoNotFoundError, ValueError) as exc:
            raise ValueError(f"GRADER_TIME_ZONE must be an IANA zone (Asia/Tokyo), not {value!r}") from exc
        return value

    @field_validator("release_hidden_at")
    @classmethod
    def _release_has_its_zone(cls, value: datetime | None) -> datetime | None:
        if value is not None and value.tzinfo is None:
            raise ValueError(
                "GRADER_RELEASE_HIDDEN_AT needs its zone, e.g. 2027-01-20T09:00+09:00 (a time "
                "without one would be read differently by every machine)"
            )
        return value

    @field_validator("instructor_token")
    @classmethod
    def _token_is_long(cls, value: str | None) -> str | None:
        problem = token_problem(value.strip()) if value and value.strip() else None
        if problem:
            raise ValueError(problem)
        return value

    @model_validator(mode="after")
    def _one_seed_for_every_machine(self) -> Settings:
        if self.broker_url and self.hidden_seed is None:
            raise ValueError(
                "GRADER_HIDDEN_SEED must be set when GRADER_BROKER_URL is: workers on other machines "
                "cannot read the seed generated in this data dir, and every process must grade the "
                "same hidden sets (use the same secret number on the web process and every worker)"
            )
        return self

    @model_validator(mode="after")
    def _visibility_covers_a_job(self) -> Settings:
        if (
            self.broker_url
            and self.broker_url.startswith("redis")
            and self.redis_visibility_s <= self.lease_s
        ):
            raise ValueError(
                f"GRADER_VISIBILITY_TIMEOUT_S ({self.redis_visibility_s:g}) must exceed a job's lease "
                f"({self.lease_s:g} s = 2 x GRADER_TIMEOUT_S + 5), or Redis hands running jobs out twice"
            )
        return self

    @property
    def queued(self) -> bool:
        """True when grading goes through the task queue instead of the local pool."""
        return bool(self.broker_url)

    @property
    def images_in_database(self) -> bool:
        return self.image_store == "database" or (self.image_store == "auto" and self.queued)

    @property
    def shared_redis_url(self) -> str | None:
        if self.redis_url:
            return self.redis_url
        if self.broker_url and self.broker_url.startswith(("redis://", "rediss://")):
            return self.broker_url
        return None

    @property
    def lease_s(self) -> float:
        """How long a claimed job belongs to its worker before another may take it over."""
        return 2.0 * self.timeout_s + 5.0

    @property
    def redis_visibility_s(self) -> float:
        """When Redis hands a dead worker's job to another: the lease, which covers a job
        (its time limit, and the replacement of a grading process it overran), plus a
        margin for a loaded machine; it was 120 s whatever the limit (issue 24)."""
        return self.visibility_timeout_s or self.lease_s + 5.0

    @property
    def upload_wait_s(self) -> float:
        """How long `?wait=true` waits for the grade: a queue's wait and the job."""
        return self.wait_timeout_s or self.timeout_s + 60.0

    @property
    def sqlalchemy_url(self) -> str:
        if self.database_url:
            url = self.database_url
            # The Heroku-style spelling, and the plain one: both mean psycopg 3 (the `scale` extra).
            for plain in ("postgres://", "postgresql://"):
                if url.startswith(plain):
                    url = "postgresql+psycopg://" + url[len(plain) :]
            return url
        return f"sqlite:///{(self.data_dir / 'grader.db').resolve()}"

    @staticmethod
    def redact(url: str | None) -> str | None:
        """A URL without its password, for logs and /healthz."""
        if not url:
            return url
        parts = urlsplit(url)
        if parts.password is None:
            return url
        host = parts.hostname or ""
        if parts.port:
            host = f"{host}:{parts.port}"
        user = f"{parts.username}:***@" if parts.username else ":***@"
        return urlunsplit((parts.scheme, user + host, parts.path, parts.query, parts.fragment))

    def grade_config(
        self,
        *,
        images: bool = True,
        extra_sets: tuple[tuple[str, tuple[tuple[float, float, float], ...]], ...] = (),
    ) -> GradeConfig:
        """The engine's configuration; `extra_sets` are the instructor's (in the database)."""
        config = GradeConfig(
            extra_sets=extra_sets,
            scene=self.scene,
            max_source_bytes=self.max_file_bytes,
            timeout_s=self.timeout_s,
            hidden_sets=self.hidden_sets,
            # The app resolves an unset seed at start (ensure_hidden_seed); only tools that
            # build a config outside the app see the engine's public default.
            hidden_seed=self.hidden_seed if self.hidden_seed is not None else GradeConfig.hidden_seed,
            images=images,
        )
        if self.mesh is not None:
            config = replace(config, mesh=self.mesh.resolve())
        return config


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process's settings: the environment is read here, once."""
    return Settings()
