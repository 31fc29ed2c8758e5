"""A batch's results: one row per submission, as JSON rows or as CSV for a spreadsheet."""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable
from typing import Any

from app.exports.csvsafe import safe_cell
from app.exports.feedback import feedback_line
from app.exports.public import graded_report
from app.storage.models import Submission

CSV_COLUMNS = ["participant_id", "name", "file", "status", "passed", "score", "feedback", "url"]


def result_rows(items: Iterable[Submission], base_url: str, lang: str) -> list[dict[str, Any]]:
    """One row per submission; `base_url` makes each row's link to the result page."""
    rows = []
    for item in items:
        report = graded_report(item)
        graded = report is not None and item.status != "internal_error"  # an error is not a grade
        rows.append(
            {
                "participant_id": item.participant_id or "",
                "name": item.participant_name or "",
                "file": item.filename,
                "submission_id": item.id,
                "state": item.state,
                "status": item.status if report else item.state,
                "passed": bool(item.passed) if graded else None,
                "score": item.score if graded else None,
                "feedback": feedback_line(report, lang),
                "url": f"{base_url}/s/{item.id}",
            }
        )
    return rows


def results_csv(rows: Iterable[dict[str, Any]]) -> bytes:
    """The rows as CSV: UTF-8 with a byte-order mark (so Excel reads it), CRLF line ends."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=CSV_COLUMNS, extrasaction="ignore", lineterminator="\r\n")
    writer.writeheader()
    for row in rows:
        cells = {
            **row,
            "passed": "" if row["passed"] is None else str(row["passed"]).lower(),
            "score": "" if row["score"] is None else f"{row['score']:g}",
        }
        # a student names the folder and the file: no cell may start a formula
        writer.writerow({key: safe_cell(str(value)) for key, value in cells.items()})
    return ("\ufeff" + out.getvalue()).encode("utf-8")
