"""The queue backend's fairness gate counts a student's job as out for grading until the
database says it ended, not for a time since it was published: a grade that outlasts
its lease (a runaway, then its grading process replaced on a loaded machine) keeps the
client's next job waiting and its row its worker's, because the worker renews the lease
while it grades.  A worker that stops renewing, or a message never claimed, lets the
client go on.  Real PostgreSQL, the real gate and the worker's real lease renewal."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from datetime import datetime, timedelta

import pytest

# The queue's modules import Celery and its AMQP client: without the `scale` extra this
# file skips with the reason instead of leaving the suite uncollectable.
pytest.importorskip("celery", reason="celery is not installed (pip install -e '.[scale]')")

from app.grading.publish_gate import PublishGate
from app.grading.queue import INTERACTIVE
from app.grading.queue_worker import LeaseRenewal
from app.storage.database import init_database
from app.storage.repository import NewItem, Repository
from tests.utils.scaled import need_postgres, postgres_database
from tests.utils.waiting import wait_until

pytestmark = pytest.mark.services

LEASE_S = 2.0  # a job's lease here (2 x GRADER_TIMEOUT_S + 5 in the service)


@pytest.fixture(scope="module")
def repository() -> Iterator[Repository]:
    need_postgres()
    with postgres_database("gate") as url:
        engine, sessions = init_database(url)
        try:
            yield Repository(sessions)
        finally:
            engine.dispose()


class Gate:
    """A gate of one job out per client over the repository: what it published, and how
    often it read the jobs' states."""

    def __init__(self, repository: Repository, unclaimed_after_s: float) -> None:
        self.repository = repository
        self.published: list[str] = []
        self.looks = 0
        self.gate = PublishGate(1, self.publish, self.job_states, unclaimed_after_s)

    def publish(self, ids: list[str], _priority: int) -> None:
        self.published.extend(ids)

    def job_states(self, ids: Sequence[str]) -> dict[str, str]:
        states = self.repository.job_states(ids, grace_s=LEASE_S)  # as the service's gate
        self.looks += 1
        return states

    def __enter__(self) -> Gate:
        self.gate.start()
        return self

    def __exit__(self, *_: object) -> None:
        self.gate.stop()


def two_jobs(repository: Repository) -> list[str]:
    return [repository.create_submission(NewItem(f"s{k}.vert", b"void main() {}\n")).id for k in range(2)]


def lease_until(repository: Repository, submission_id: str) -> datetime:
    row = repository.get_submission(submission_id)
    assert row is not None and row.lease_until is not None
    return row.lease_until


def test_a_job_graded_longer_than_its_lease_keeps_its_clients_next_waiting(repository: Repository) -> None:
    first, second = two_jobs(repository)
    with Gate(repository, unclaimed_after_s=600) as out:
        out.gate.submit([first, second], INTERACTIVE, "student")
        wait_until(lambda: out.published == [first], what="the first job to be published")
        row, _ = repository.claim_leased(first, "w1@test", LEASE_S)
        assert row is not None
        claimed_until = lease_until(repository, first)
        with LeaseRenewal(repository, first, "w1@test", LEASE_S):
            # out for over two leases now (a gate that gave up one lease after publishing
            # had let the second go), and the gate looked again since
            later = claimed_until + timedelta(seconds=2 * LEASE_S)
            wait_until(lambda: lease_until(repository, first) > later, what="the lease to be renewed twice")
            looks = out.looks

            def looked_again() -> bool:  # or let the next job go, as the old gate did
                return out.looks > looks + 1 or out.published != [first]

            wait_until(looked_again, what="the gate to look again")
            assert out.published == [first], "the client's next job went out while its first one graded"
            assert repository.claim_leased(first, "w2@test", LEASE_S)[0] is None  # still w1's
        # w1 died: nothing renews its lease, which runs out; then the client goes on
        wait_until(lambda: out.published == [first, second], what="the next job once the lease ran out")
    row, _ = repository.claim_leased(first, "w2@test", LEASE_S)
    assert row is not None and row.claimed_by == "w2@test" and row.attempts == 2


def test_a_job_never_claimed_stops_counting_after_the_bound(repository: Repository) -> None:
    """Its message was lost (the sweep publishes it again): the client is not blocked."""
    first, second = two_jobs(repository)
    with Gate(repository, unclaimed_after_s=1.0) as out:
        out.gate.submit([first, second], INTERACTIVE, "student")
        wait_until(lambda: out.published == [first, second], what="the next job after the bound")
    assert repository.job_states([first, second]) == {first: "queued", second: "queued"}
