"""Every setting of the service, read from the environment once and injected.

Names are `GRADER_*` except `DATABASE_URL`, the name every hosting platform uses.
"""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache
from pathlib import Path

from pydantic import AliasChoices, Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from grader.config import GradeConfig


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="GRADER_", extra="ignore")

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
    scene: str = Field("ggsample10", description="the scene graded against")
    mesh: Path | None = Field(None, description="Wavefront OBJ to grade on (e.g. the course's bunny.obj)")
    hidden_sets: int = Field(4, ge=0, le=32, description="hidden coefficient sets graded per submission")
    hidden_seed: int | None = Field(
        None,
        description="seed of the hidden sets; generated at first start and kept in the data dir if unset",
    )
    max_file_bytes: int = Field(64 * 1024, ge=1, description="largest shader file accepted (413 above)")
    max_archive_bytes: int = Field(50 * 1024 * 1024, ge=1, description="largest batch upload (413 above)")
    max_zip_members: int = Field(2000, ge=1, description="most entries a zip may have (400 above)")
    max_zip_bytes: int = Field(
        100 * 1024 * 1024, ge=1, description="most uncompressed bytes read from a zip (400 above)"
    )
    rate_limit_per_minute: int = Field(
        30, ge=1, description="student uploads per client address per minute (429 above)"
    )
    rate_limit_burst: int = Field(60, ge=1, description="uploads a client may send at once")
    batch_images: bool = Field(
        False, description="draw images while batch-grading (else drawn when a result page asks)"
    )

    @property
    def sqlalchemy_url(self) -> str:
        if self.database_url:
            url = self.database_url
            if url.startswith("postgres://"):  # the Heroku-style spelling
                url = "postgresql://" + url[len("postgres://") :]
            return url
        return f"sqlite:///{(self.data_dir / 'grader.db').resolve()}"

    def grade_config(self, *, images: bool = True) -> GradeConfig:
        config = GradeConfig(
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
