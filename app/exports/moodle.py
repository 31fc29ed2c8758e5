"""Moodle's assignment files: the "Download all submissions" zip and the grading worksheet.

The zip has one folder per participant, `<Full name>_<participant id>_assignsubmission_file_/`
(older Moodle: flat files `<Full name>_<id>_assignsubmission_file_<file>`).  The zip also
has the instructor's own feedback files, `..._assignfeedback_file_/`: they are not
submissions and are skipped.  The grading worksheet ("Download grading worksheet") is
filled by app.exports.worksheet from the grades and feedback lines made here.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from app.exports.archive import ArchiveFile
from app.exports.feedback import feedback_line
from app.exports.public import graded_report
from app.storage.models import Submission

_MOODLE = re.compile(
    r"^(?P<name>.+?)_(?P<id>\d+)_assign(?P<kind>submission|feedback)_(?P<plugin>[a-z]+)_(?P<rest>.*)$"
)


@dataclass(frozen=True)
class Entry:
    path: str
    filename: str
    data: bytes
    participant_id: str | None = None
    participant_name: str | None = None


def entries(files: list[ArchiveFile]) -> tuple[str, list[Entry]]:
    """The submissions in a zip and its kind: `moodle` when it is Moodle's download."""
    moodle: list[Entry] = []
    plain: list[Entry] = []
    for f in files:
        parts = f.path.split("/")
        match = None
        for depth, part in enumerate(parts[:-1] or parts):
            match = _MOODLE.match(part)
            if match:
                rest_parts = parts[depth + 1 :]
                break
        if match and match["kind"] == "feedback":
            continue  # the instructor's feedback files (a marked-up copy is no submission)
        if match and match["plugin"] == "file":
            filename = "/".join(rest_parts) if rest_parts else match["rest"]
            if filename.lower().endswith(".vert"):
                moodle.append(Entry(f.path, filename, f.data, match["id"], match["name"]))
        elif f.path.lower().endswith(".vert"):
            plain.append(Entry(f.path, f.path, f.data))
    if moodle:
        return "moodle", sorted(moodle, key=lambda e: (e.participant_name or "", e.path))
    return "zip", sorted(plain, key=lambda e: e.path)


# -- the grading worksheet ----------------------------------------------------------


def worksheet_grades(items: Iterable[Submission], lang: str) -> dict[str, tuple[float, str]]:
    """Score and feedback per participant id; of several files, the best one counts."""
    grades: dict[str, tuple[float, str]] = {}
    for item in items:
        report = graded_report(item)
        if item.participant_id is None or report is None:
            continue
        if report.status == "internal_error":  # not a grade: the row keeps what it had
            continue
        previous = grades.get(item.participant_id)
        if previous is None or report.score > previous[0]:
            grades[item.participant_id] = (report.score, feedback_line(report, lang))
    return grades
