"""The engine configuration a grade uses now: the settings plus the instructor's sets."""

from __future__ import annotations

from app.core.config import Settings
from app.storage.repository import Repository
from grader.config import GradeConfig


def current_config(settings: Settings, repository: Repository, *, images: bool) -> GradeConfig:
    """Read where a job is graded, so web and queue workers see the same sets."""
    return settings.grade_config(images=images, extra_sets=repository.instructor_sets())
