"""What both runners (the local pool and the queue workers) do the same way: the
configuration a grade uses now, and the report stored when the service itself fails."""

from __future__ import annotations

from app.core.config import Settings
from app.core.setrules import set_problem
from app.services.reports import config_key
from app.storage.models import STATE_DONE
from app.storage.repository import Repository
from grader.config import GradeConfig
from grader.report import Diagnosis
from grader.worker import failure_report


def current_config(settings: Settings, repository: Repository, *, images: bool) -> GradeConfig:
    """Read where a job is graded, so web and queue workers see the same sets.  A stored
    set that breaks the rules (kept from before they existed) is left out: it would make
    every grade non-finite; GET /api/sets shows it as ignored."""
    usable = tuple(
        (name, rows) for name, rows in repository.instructor_sets() if set_problem(name, rows) is None
    )
    return settings.grade_config(images=images, extra_sets=usable)


def store_service_failure(repository: Repository, submission_id: str, config: GradeConfig) -> None:
    """A job the service could not grade (not the shader's fault) gets a report saying so."""
    row = repository.get_submission(submission_id)
    if row is None or row.state == STATE_DONE:
        return
    diagnosis = Diagnosis(
        "internal_error",
        "error",
        "The service could not grade this submission. This is not your mistake: tell your instructor.",
        "サービスがこの提出を採点できませんでした。あなたの誤りではありません。教員に知らせてください。",
    )
    report = failure_report(row.source, row.filename, config, "internal_error", diagnosis)
    repository.store_result(submission_id, report.to_dict(), config_key(config), False)
