"""Students' attempts as they are read: each attempt's grade, the latest and the best
per student, and the CSV the instructor downloads.

The grade comes from the submission as it is now (a regrade, a grade stored after the
student left).  A compile error, a link error, a timeout or a rejected file is a grade:
not passed, 0 points.  Only the service's own failure is "not graded".
"""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import UTC, datetime
from zoneinfo import ZoneInfo

from app.exports.csvsafe import safe_cell
from app.exports.public import graded_report
from app.exports.release import Hold, aware, batch_hold, holding
from app.storage.attempts import Kept, StudentAttempts
from app.storage.models import STATE_DONE


@dataclass(frozen=True)
class AttemptRow:
    submission_id: str
    file: str
    created_at: datetime  # aware
    origin: str
    state: str
    status: str  # the engine's status once done, else the state
    verdict: str  # passed | failed | pending | not_graded | withheld
    score: float | None
    max_score: float | None
    release_at: str | None  # withheld: when the hidden sets are shown (ISO in its zone)

    def as_json(self, base_url: str) -> dict[str, object]:
        return {
            "id": self.submission_id,
            "file": self.file,
            "created_at": self.created_at.isoformat(),
            "origin": self.origin,
            "state": self.state,
            "status": self.status,
            "verdict": self.verdict,
            "score": self.score,
            "max_score": self.max_score,
            "release_at": self.release_at,
            "url": f"{base_url}/s/{self.submission_id}",
        }


def attempt_row(kept: Kept, default: Hold | None = None, for_student: bool = False) -> AttemptRow:
    """One attempt as its reader sees it: a student's before the release has no verdict."""
    row = kept.submission
    when = aware(kept.attempt.created_at).astimezone(UTC)  # PostgreSQL answers in its own zone
    base = (row.id, row.filename, when, kept.attempt.origin, row.state)
    if row.state != STATE_DONE:
        return AttemptRow(*base, row.state, "pending", None, None, None)
    report = graded_report(row)
    if report is None or report.status == "internal_error":
        return AttemptRow(*base, row.status or "internal_error", "not_graded", None, None, None)
    held = holding(batch_hold(kept.batch, default), report) if for_student else None
    if held is not None:
        return AttemptRow(*base, report.status, "withheld", None, None, held.iso)
    verdict = "passed" if report.passed else "failed"
    return AttemptRow(*base, report.status, verdict, float(report.score), float(report.max_score), None)


@dataclass(frozen=True)
class StudentSummary:
    key: str
    name: str
    attempts: list[AttemptRow]  # oldest first

    @property
    def latest(self) -> AttemptRow | None:
        return self.attempts[-1] if self.attempts else None

    @property
    def best(self) -> AttemptRow | None:
        """The highest score; of equal ones, the first that reached it."""
        graded = [a for a in self.attempts if a.score is not None]
        return max(graded, key=lambda a: (a.score or 0.0, -a.created_at.timestamp())) if graded else None


def summaries(students: Iterable[StudentAttempts]) -> list[StudentSummary]:
    """The instructor's view: every attempt whole (no release applies to them)."""
    return [
        StudentSummary(s.student.student_key, s.student.display_name, [attempt_row(k) for k in s.attempts])
        for s in students
    ]


CSV_COLUMNS = (
    "student_key", "name", "attempts", "latest_at", "latest_file", "latest_status", "latest_score",
    "best_score", "best_at", "best_url",
)  # fmt: skip


def _when(moment: datetime | None, zone: ZoneInfo) -> str:
    # a spreadsheet reads "2027-01-20 09:00:00" as a date and time; an ISO offset it does not
    return "" if moment is None else moment.astimezone(zone).strftime("%Y-%m-%d %H:%M:%S")


def _number(value: float | None) -> str:
    return "" if value is None else f"{value:g}"


def students_csv(students: Iterable[StudentSummary], base_url: str, zone_name: str) -> bytes:
    """One row per student: UTF-8 with a byte-order mark and CRLF (Excel reads the
    Japanese names, spaces kept), times in the installation's zone (named in the header),
    no cell a spreadsheet would run as a formula."""
    zone = ZoneInfo(zone_name)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\r\n")
    header = list(CSV_COLUMNS)
    for k, name in enumerate(header):
        if name.endswith("_at"):
            header[k] = f"{name} ({zone_name})"
    writer.writerow(header)
    for s in students:
        latest, best = s.latest, s.best
        cells = [
            s.key, s.name, str(len(s.attempts)),
            _when(latest.created_at if latest else None, zone), latest.file if latest else "",
            latest.status if latest else "", _number(latest.score if latest else None),
            _number(best.score if best else None), _when(best.created_at if best else None, zone),
            f"{base_url}/s/{best.submission_id}" if best else "",
        ]  # fmt: skip
        writer.writerow([safe_cell(cell) for cell in cells])
    return ("\ufeff" + out.getvalue()).encode("utf-8")
