"""The local runner through storage faults (issue 24, item 1), against a real uvicorn.

A 12 s PostgreSQL outage (every connection cut, new ones refused, by a proxy between
the service and the real server) and a data disk that is full for a while (a small
tmpfs, filled and freed) used to end the grading threads: uploads got 201 and were
never graded, and /healthz said ok.  Now the threads wait for the storage and go on,
/healthz says `degraded` (503) with the reason while it lasts, uploads get 503 with
Retry-After on a connection that stays open, and stored pictures are still served.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import httpx
import pytest

from app.storage.database import init_database
from app.storage.repository import NewItem, Repository
from grader import GradeReport
from tests.utils.faults import (
    CORRECT,
    check_batch_graded,
    outage_while_grading,
    start_batch,
    upload_on_kept_connection,
    wait_health,
)
from tests.utils.outage import OutageProxy, fill, proxied_database, small_disk
from tests.utils.web import LiveServer, wait_batch

OUTAGE_S = 12.0  # the outage the issue saw end the grading threads
COUNT = 24


@pytest.fixture()
def proxied_postgres() -> Iterator[tuple[str, OutageProxy]]:
    with proxied_database("outage") as found:
        yield found


@pytest.mark.services
def test_grading_goes_on_after_a_postgresql_outage(
    proxied_postgres: tuple[str, OutageProxy], live_server_factory: Callable[..., LiveServer]
) -> None:
    database_url, proxy = proxied_postgres
    server = live_server_factory(GRADER_DATABASE_URL=database_url, GRADER_WORKERS="2", GRADER_TIMEOUT_S="10")
    with httpx.Client(base_url=server.url, timeout=60) as http:
        batch_id = outage_while_grading(http, proxy, server.url, COUNT, OUTAGE_S)

        healthy = wait_health(server.url, 200, timeout=60)
        assert healthy["status"] == "ok" and healthy["reasons"] == []
        assert healthy["workers"]["threads_alive"] == 2
        wait_batch(http, batch_id, timeout=240)  # a hang bound: it stalled for good before
        check_batch_graded(http, batch_id, COUNT)
        after = http.post("/api/submissions?wait=true", files={"file": ("a.vert", CORRECT)})
        assert after.status_code == 201 and after.json()["passed"] is True


def test_a_full_data_disk_refuses_uploads_serves_pictures_and_recovers(
    tmp_path: Path, live_server_factory: Callable[..., LiveServer]
) -> None:
    disk = tmp_path / "disk"
    with small_disk(disk, size_mb=64):
        server = live_server_factory(disk / "data", GRADER_WORKERS="2", GRADER_TIMEOUT_S="10")
        with httpx.Client(base_url=server.url, timeout=60) as http:
            graded = http.post("/api/submissions?wait=true", files={"file": ("a.vert", CORRECT)})
            assert graded.status_code == 201 and graded.json()["passed"] is True
            api = f"/api/submissions/{graded.json()['id']}"
            paths = (f"{api}/images/student-0.png", f"{api}/images/student-0.webp?size=240", f"{api}/preview")
            drawn = {path: http.get(path).content for path in paths}
            assert all(drawn.values())
            batch_id = start_batch(http, 12)
            filler = fill(disk)
            try:
                body = wait_health(server.url, 503, "disk_full", timeout=60)
                assert body["storage"] == "disk_full"
                answer = upload_on_kept_connection(server.url, CORRECT)
                assert answer.status == 503 and answer.getheader("Retry-After")
                for path, data in drawn.items():  # drawn before: served from what is stored
                    again = http.get(path)
                    assert again.status_code == 200 and again.content == data, path
                # A size not drawn yet: made from the stored PNG; keeping it fails, the answer does not.
                fresh = http.get(f"{api}/images/student-0.webp?size=640")
                assert fresh.status_code == 200 and fresh.headers["content-type"] == "image/webp"
            finally:
                filler.unlink()
            assert wait_health(server.url, 200, timeout=60)["reasons"] == []
            wait_batch(http, batch_id, timeout=240)
            check_batch_graded(http, batch_id, 12)
            after = http.post("/api/submissions?wait=true", files={"file": ("b.vert", CORRECT)})
            assert after.status_code == 201 and after.json()["passed"] is True
        server.stop()


REPORT = GradeReport.from_dict(
    {"file": "a.vert", "status": "graded", "passed": True, "score": 100.0, "diagnoses": [], "frames": []}
)


def test_a_store_under_a_claim_taken_over_since_is_a_no_op(tmp_path: Path) -> None:
    """A job claimed again (a killed process's job restored, a lapsed lease) while the first
    claim still grades: only the newer claim's grade is stored, whichever finishes first."""
    engine, sessions = init_database(f"sqlite:///{tmp_path / 'g.db'}")
    repository = Repository(sessions)
    row = repository.create_submission(NewItem("a.vert", CORRECT))
    first = repository.claim(row.id)
    second = repository.claim(row.id)
    assert first is not None and second is not None and second.attempts == first.attempts + 1
    failed = GradeReport.from_dict({**REPORT.to_dict(), "passed": False, "score": 10.0})
    assert repository.store_result(row.id, failed, "k" * 32, False, first.attempts) is False
    assert repository.get_submission(row.id).state == "running"  # type: ignore[union-attr]
    assert repository.store_result(row.id, REPORT, "k" * 32, False, second.attempts) is True
    assert repository.store_result(row.id, failed, "k" * 32, False, second.attempts) is False  # once
    stored = repository.get_submission(row.id)
    assert stored is not None and stored.state == "done" and stored.score == 100.0
    engine.dispose()


def test_a_worker_takes_its_own_claim_again_after_a_storage_fault(tmp_path: Path) -> None:
    """The queue worker whose store failed (the database away) still holds the job's lease:
    its retry takes the job again at once (`own`), not after the lease; no other worker may."""
    engine, sessions = init_database(f"sqlite:///{tmp_path / 'g.db'}")
    repository = Repository(sessions)
    row = repository.create_submission(NewItem("a.vert", CORRECT))
    first, _ = repository.claim_leased(row.id, "w1", 60.0)
    assert first is not None
    again, wait = repository.claim_leased(row.id, "w1", 60.0)
    assert again is None and wait > 30  # without `own`, even its own worker waits for the lease
    other, wait = repository.claim_leased(row.id, "w2", 60.0, own=True)
    assert other is None and wait > 30  # `own` is only the holder's
    mine, _ = repository.claim_leased(row.id, "w1", 60.0, own=True)
    assert mine is not None and mine.attempts == first.attempts + 1
    assert repository.store_result(row.id, REPORT, "k" * 32, False, first.attempts) is False
    assert repository.store_result(row.id, REPORT, "k" * 32, False, mine.attempts) is True
    engine.dispose()
