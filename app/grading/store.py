"""The one way a job is graded and stored, shared by both runners.

The local runner (threads in the web process) and the queue worker (a Celery process)
differ only in how they claim a job and how they are told about it; what happens to a
claimed row (grade it in the engine's pool, store the images it drew, store the report)
and how images or a preview are drawn later are here, once.
"""

from __future__ import annotations

import hashlib
import json
import logging
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass, replace

from app.core.config import Settings
from app.storage.files import NO_PREVIEW, PREVIEW, ImageStore, image_item
from app.storage.models import STATE_DONE, STATE_RUNNING, Submission
from app.storage.repository import Repository
from grader import (
    Diagnosis,
    GradeConfig,
    GradeOutcome,
    GradeReport,
    Text,
    WorkerPool,
    failure_report,
    preview_frames,
    preview_from_pictures,
    set_problem,
)

log = logging.getLogger("app.grading")
SERVICE_ATTEMPTS = 3  # tries of a job the service fails on before it is stored, not graded


def config_key(config: GradeConfig) -> str:
    """Identifies what a grade depends on (not whether images were drawn): every setting,
    the hidden seed and the instructor sets' coefficients included, so a change of any
    of them is a new key.  Only a hash leaves the process."""
    data = asdict(config)
    data.pop("images", None)
    data.pop("hidden_draw", None)  # per row, from the row itself: not the installation's
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:32]


def current_config(settings: Settings, repository: Repository, *, images: bool) -> GradeConfig:
    """Read where a job is graded, so web and queue workers see the same sets.  A stored
    set that breaks the rules (kept from before they existed) is left out: it would make
    every grade non-finite; GET /api/sets shows it as ignored."""
    usable = tuple(
        (name, rows) for name, rows in repository.instructor_sets() if set_problem(name, rows) is None
    )
    return settings.grade_config(images=images, extra_sets=usable)


def hidden_draw(row: Submission, archive_name: str | None) -> str:
    """What a batch item's hidden sets are drawn from: its assignment (the archive's name,
    so a batch downloaded again from Moodle draws the same; else the batch) and its
    participant (Moodle's id, else the name, else the file's path in the batch).  Never
    the file's bytes: a grade of record cannot be re-rolled by editing a comment.  A
    student's own upload (no batch) draws from its source (docs/grading.md says why that
    cannot be shopped either)."""
    if row.batch_id is None:
        return ""
    participant = row.participant_id or row.participant_name or row.student or row.filename
    return f"{archive_name or row.batch_id}\0{participant}"


@dataclass(frozen=True)
class StoredGrading:
    """Grades stored submissions in the engine's pool and stores what comes out."""

    settings: Settings
    pool: WorkerPool
    repository: Repository
    files: ImageStore
    # Told of every report stored (the metrics' grade durations); its failure is only logged.
    on_graded: Callable[[GradeReport], None] | None = None

    def config(self, *, images: bool) -> GradeConfig:
        return current_config(self.settings, self.repository, images=images)

    def row_config(self, row: Submission, *, images: bool) -> GradeConfig:
        """The configuration `row` is graded under: a batch item's hidden sets are its participant's."""
        config = self.config(images=images)
        if row.batch_id is None:
            return config
        batch = self.repository.get_batch(row.batch_id)
        return replace(config, hidden_draw=hidden_draw(row, batch.archive_name if batch else None))

    def current_key(self) -> str:
        """The key of what is graded now (instructor sets can change it)."""
        return config_key(self.config(images=False))

    def grade_stored(
        self,
        row: Submission,
        on_stored: Callable[[], None] | None = None,
        on_stage: Callable[[str], None] | None = None,
        on_pictures: Callable[[], None] | None = None,
    ) -> bool:
        """Grade a claimed row and store the report; with pictures (a student's upload, or
        a batch item when batches draw them) verdict first: the report is stored (and
        `on_stored` called) as soon as it is known, then the same worker draws the frames'
        pictures from the values its capture kept, and they are stored after.  The
        preview is put together from those pictures when the page asks for it.

        False when the engine failed on it (an internal error is not a grade): the row
        went back to the queue, not graded, to be retried, unless it has had its
        `SERVICE_ATTEMPTS`; `on_stored` is not called then.  `on_stage` is told each
        stage a student's job enters instead of the row (the local runner's events; the
        queue worker's readers find it in the row), `on_pictures` that its picture step
        is over."""
        config = self.row_config(row, images=row.batch_id is None or self.settings.batch_images)
        key = config_key(config)
        retried: list[bool] = []
        stale: list[bool] = []

        def store(outcome: GradeOutcome) -> None:
            if outcome.report.status == "internal_error" and row.attempts < SERVICE_ATTEMPTS:
                log.warning("the engine failed on %s (attempt %d): retried", row.id, row.attempts)
                self.repository.retry_later(row.id, outcome.report, attempt=row.attempts)
                retried.append(True)
                return
            if outcome.images:  # drawn with the report (per-pixel scenes)
                self._write_images(row.id, key, outcome.images)
            report = outcome.report
            # Stored under this claim only (its attempt is the token): a job claimed again
            # since, by another worker or after a restart, keeps the newer claim's grade.
            if not self.repository.store_result(row.id, report, key, bool(outcome.images), row.attempts):
                log.warning("%s was claimed again while graded (attempt %d): not kept", row.id, row.attempts)
                stale.append(True)
                return
            if on_stored is not None:
                on_stored()
            if self.on_graded is not None:
                try:
                    self.on_graded(report)
                except Exception:  # counting a grade must never turn it into a failure
                    log.exception("counting the grade of %s failed", row.id)

        def entered(stage: str) -> None:  # shown to whoever waits, and to a page drawn meanwhile
            if on_stage is not None:
                # The caller tells its readers (the local runner's events): no database
                # write on the thread that waits for the report (one took 8 to 28 ms at
                # load 45, and a report that came meanwhile waited for it).
                on_stage(stage)
            elif stage != "compiling":  # what a running row shows until told otherwise: no write
                self.repository.set_stage(row.id, stage)

        # A student waits on the page; a batch item's stages are not worth their writes.
        told = entered if row.batch_id is None else None
        if not config.images:
            store(self.pool.grade(row.source, row.filename, config, on_stage=told))
            return not retried
        images = self.pool.grade_staged(row.source, row.filename, config, store, on_stage=told)
        if images and not retried and not stale:  # else drawn when someone asks for them
            self._write_images(row.id, key, images)
            self.repository.set_images_ready(row.id, key)
        if on_pictures is not None:  # stored, or not coming from this worker: drawn on request
            on_pictures()
        return not retried

    def draw_images(self, submission_id: str, key: str) -> bool:
        """Draw and store the images of a grade stored without them; True once they are stored.

        Only under the configuration graded now: images drawn under other sets would be
        stored beside a report they do not belong to."""
        row = self.repository.get_submission(submission_id)
        if row is None or row.config_key != key:
            return False
        if row.images_ready:
            return True
        if key != self.current_key():
            log.warning("images of %s asked for configuration %s, graded now: another", submission_id, key)
            return False
        config = replace(self.row_config(row, images=True), diagnose=False, strict_compiler=False)
        outcome = self.pool.grade(row.source, row.filename, config)
        if not outcome.images:
            return False
        self._write_images(submission_id, key, outcome.images)
        self.repository.set_images_ready(submission_id, key)
        return True

    def draw_preview(self, submission_id: str, key: str) -> bool:
        """Store the animated preview (or the marker that there is none), made from the
        grade's own stored pictures (`grader.preview_from_pictures`): the student's
        program is neither compiled nor run for it.  True once stored; False while the
        grade or its pictures are not there (a batch item's are drawn on request first)."""
        row = self.repository.get_submission(submission_id)
        if row is None or row.state != STATE_DONE or not row.report or row.config_key != key:
            return False
        if self.files.read(submission_id, key, PREVIEW) is not None:
            return True
        report = GradeReport.from_dict(json.loads(row.report))
        if not preview_frames(report.frames):  # no frame was run to the end: the marker says why
            self.files.write(submission_id, key, {NO_PREVIEW: report.status.encode()})
            return True
        made = preview_from_pictures(
            report.frames, lambda name: self.files.read(submission_id, key, image_item(name))
        )
        if made is None:
            return False
        self.files.write(submission_id, key, {PREVIEW: made[0]})
        return True

    def store_failure(self, submission_id: str, retry: bool = False) -> bool:
        """A job the service could not grade (not the shader's fault) gets a report saying so;
        with `retry` (and attempts left) it goes back to the queue instead: True then."""
        row = self.repository.get_submission(submission_id)
        if row is None or row.state == STATE_DONE:
            return False
        config = self.config(images=False)
        diagnosis = Diagnosis.of(
            "internal_error",
            "error",
            Text(
                "The service could not grade this submission. This is not your mistake: "
                "tell your instructor.",
                "サービスがこの提出を採点できませんでした。あなたの誤りではありません。"
                "教員に知らせてください。",
            ),
        )
        report = failure_report(row.source, row.filename, config, "internal_error", diagnosis)
        # A running row is written under its claim only; a queued one was given back.
        attempt = row.attempts if row.state == STATE_RUNNING else None
        if retry and row.attempts < SERVICE_ATTEMPTS:
            self.repository.retry_later(submission_id, report, attempt)
            return True
        self.repository.store_result(submission_id, report, config_key(config), False, attempt)
        return False

    def _write_images(self, submission_id: str, key: str, images: Mapping[str, bytes]) -> None:
        self.files.write(submission_id, key, {image_item(name): png for name, png in images.items()})
