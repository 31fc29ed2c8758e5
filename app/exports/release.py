"""When students see the hidden sets' results: a batch's release time, else the
installation's (GRADER_RELEASE_HIDDEN_AT), else at once.

Before it, everything a student can read (the submission's JSON, its result page and
event stream, Gradescope's results.json, their history) is made from `withheld(report)`:
the report without the hidden sets' frames and score part, with no total score and no
verdict, since either would tell whether the hidden sets passed.  The instructor's own
views (batch results, the worksheet they fill and upload themselves, the students'
attempts) always read the whole report.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from datetime import UTC, datetime, timedelta, timezone
from zoneinfo import ZoneInfo, ZoneInfoNotFoundError

from app.storage.models import Batch
from grader import GradeReport, Text, score_parts_of


@dataclass(frozen=True)
class Hold:
    """The hidden sets' results are held until `until` (aware), given in `zone`."""

    until: datetime
    zone: str

    @property
    def iso(self) -> str:
        """The moment in the zone it was given in, ISO 8601 with its offset."""
        return self.until.astimezone(zone_of(self.zone)).isoformat(timespec="minutes")

    def shown(self) -> str:
        """The moment for a page without script: in the zone it was given in."""
        local = self.until.astimezone(zone_of(self.zone))
        return local.strftime("%Y-%m-%d %H:%M ") + (local.tzname() or self.zone)


def zone_name(moment: datetime) -> str:
    """The zone a given moment carries, as text ("+09:00", or its IANA name)."""
    key = getattr(moment.tzinfo, "key", None)
    if isinstance(key, str):
        return key
    offset = moment.utcoffset() or timedelta(0)
    minutes = int(offset.total_seconds() // 60)
    sign = "+" if minutes >= 0 else "-"
    return f"{sign}{abs(minutes) // 60:02d}:{abs(minutes) % 60:02d}"


def zone_of(name: str) -> timezone | ZoneInfo:
    if len(name) == 6 and name[0] in "+-" and name[3] == ":":
        hours, minutes = int(name[1:3]), int(name[4:6])
        delta = timedelta(hours=hours, minutes=minutes)
        return timezone(delta if name[0] == "+" else -delta)
    try:
        return ZoneInfo(name)
    except (ZoneInfoNotFoundError, ValueError):
        return UTC


def aware(moment: datetime) -> datetime:
    """SQLite hands datetimes back without their zone; they were written in UTC."""
    return moment if moment.tzinfo is not None else moment.replace(tzinfo=UTC)


def installation_hold(release_at: datetime | None) -> Hold | None:
    return None if release_at is None else Hold(aware(release_at), zone_name(release_at))


def batch_hold(batch: Batch | None, default: Hold | None) -> Hold | None:
    """The release that applies to a submission of `batch` (None: a student's own upload)."""
    if batch is not None and batch.release_at is not None:
        return Hold(aware(batch.release_at), batch.release_zone or "UTC")
    return default


def holding(hold: Hold | None, report: GradeReport | None, now: datetime | None = None) -> Hold | None:
    """The hold still running for this report, or None: released, or nothing to hold (no
    hidden frame was graded: a compile error, a timeout, an installation without them)."""
    if hold is None or report is None or hold.until <= (now or datetime.now(UTC)):
        return None
    return hold if any(f.hidden for f in report.frames) else None


def course_frames_passed(report: GradeReport) -> bool:
    frames = [f for f in report.frames if not f.hidden]
    return bool(frames) and all(f.passed for f in frames)


def withheld(report: GradeReport) -> GradeReport:
    """What a student may read before the release: the course frames and their score
    parts.  The findings go too when every course frame passed (then any colour finding
    came from a hidden set: their evidence reads every frame), and so does any finding
    that names a hidden set (the worst frame of a wrong output may be one)."""
    parts = [p for p in score_parts_of(report) if p.key != "hidden_sets"]
    hidden = {f.set for f in report.frames if f.hidden}

    def names_hidden(text: str, detail: dict[str, object]) -> bool:
        return detail.get("set") in hidden or any(name in text for name in hidden)

    diagnoses = [] if course_frames_passed(report) else [
        d for d in report.diagnoses if not names_hidden(d.text.en + d.text.ja, d.detail)
    ]  # fmt: skip
    return replace(
        report,
        frames=[f for f in report.frames if not f.hidden],
        score_parts=parts,
        diagnoses=diagnoses,
        passed=False,
        score=round(sum(p.points for p in parts), 2),
    )


def withheld_text(hold: Hold) -> Text:
    """The sentence a student reads where the hidden sets' results will be."""
    shown = hold.shown()
    return Text(
        f"Hidden sets: graded, shown after {shown}.",
        f"非公開セット: 採点済み。{shown} 以降に表示します。",
    )
