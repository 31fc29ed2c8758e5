"""The local runner gives a client's place under its cap back when the verdict is stored:
the pictures a worker draws after it do not hold that student's next upload back."""

from __future__ import annotations

import threading
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from app.core.config import Settings
from app.grading.runner import LocalJobRunner
from app.grading.store import StoredGrading
from app.main import create_app
from app.storage.files import ImageStore
from app.storage.repository import Repository
from grader import WorkerPool
from tests.utils.waiting import wait_until
from tests.utils.web import EXAMPLES, settings_for

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()


@dataclass(frozen=True)
class HeldPictures(StoredGrading):
    """The real grading, except that storing pictures waits until `release` is set (a
    bound of a minute, so the old behaviour fails instead of hanging)."""

    release: threading.Event = field(default_factory=threading.Event)

    def _write_images(self, submission_id: str, key: str, images: Mapping[str, bytes]) -> None:
        self.release.wait(60)
        super()._write_images(submission_id, key, images)


@pytest.fixture()
def held(pool: WorkerPool, tmp_path: Path) -> tuple[TestClient, HeldPictures]:
    made: list[HeldPictures] = []

    async def runner(settings: Settings, repository: Repository, files: ImageStore) -> LocalJobRunner:
        made.append(HeldPictures(settings, pool, repository, files))
        return LocalJobRunner(made[0])

    client = TestClient(create_app(settings_for(tmp_path), runner_factory=runner))
    client.__enter__()
    yield client, made[0]  # type: ignore[misc]
    made[0].release.set()
    client.__exit__(None, None, None)


def test_a_students_next_upload_grades_while_the_last_ones_pictures_are_drawn(
    held: tuple[TestClient, HeldPictures],
) -> None:
    client, grading = held
    repository = client.app.state.repository  # type: ignore[attr-defined]
    first = client.post("/api/submissions", files={"file": ("a.vert", CORRECT)}).json()["id"]
    wait_until(lambda: repository.get_submission(first).state == "done", what="the first verdict")
    # Its pictures are held; the same client (one address, cap 1) uploads again.
    second = client.post("/api/submissions?wait=true", files={"file": ("b.vert", CORRECT + b"\n// 2\n")})
    assert second.status_code == 201 and second.json()["passed"] is True
    assert not repository.get_submission(first).images_ready  # still drawing: it did not wait for them
    grading.release.set()
    wait_until(lambda: repository.get_submission(first).images_ready, what="the first pictures")
    wait_until(lambda: repository.get_submission(second.json()["id"]).images_ready, what="the second's")
