"""Moodle's assignment files: the "Download all submissions" zip and the grading worksheet.

The zip has one folder per participant, `<Full name>_<participant id>_assignsubmission_file_/`
(older Moodle: flat files `<Full name>_<id>_assignsubmission_file_<file>`).  The
worksheet ("Download grading worksheet") is a CSV whose `Identifier` column reads
`Participant <id>`.  Moodle writes it as UTF-8 with a byte-order mark, comma-separated,
quoting like PHP's fputcsv; we give it back with only `Grade` and `Feedback comments`
changed, every other byte of every other field as it came.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from app.core.archive import ArchiveFile
from app.exports.csvsafe import safe_cell
from app.exports.feedback import feedback_line
from app.exports.public import graded_report
from app.storage.models import Submission
from grader import Text

_MOODLE = re.compile(
    r"^(?P<name>.+?)_(?P<id>\d+)_assign(?:submission|feedback)_(?P<plugin>[a-z]+)_(?P<rest>.*)$"
)
_BOM = b"\xef\xbb\xbf"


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


class WorksheetError(ValueError):
    def __init__(self, text: Text) -> None:
        super().__init__(text.en)
        self.text = text


@dataclass
class _Field:
    raw: str  # exactly as in the file, quotes included
    value: str


@dataclass
class _Row:
    fields: list[_Field]
    separators: list[str]  # between fields (len(fields) - 1)
    end: str  # the line end after the row ("" at the end of the file)


def _parse(text: str, delimiter: str) -> list[_Row]:
    rows: list[_Row] = []
    i, n = 0, len(text)
    while i < n:
        fields: list[_Field] = []
        separators: list[str] = []
        end = ""
        while True:
            start = i
            if i < n and text[i] == '"':
                i += 1
                value: list[str] = []
                while i < n:
                    if text[i] == '"':
                        if i + 1 < n and text[i + 1] == '"':
                            value.append('"')
                            i += 2
                            continue
                        i += 1
                        break
                    value.append(text[i])
                    i += 1
                while i < n and text[i] not in (delimiter, "\r", "\n"):
                    value.append(text[i])  # junk after a closing quote: keep it, as PHP does
                    i += 1
                fields.append(_Field(text[start:i], "".join(value)))
            else:
                while i < n and text[i] not in (delimiter, "\r", "\n"):
                    i += 1
                fields.append(_Field(text[start:i], text[start:i]))
            if i < n and text[i] == delimiter:
                separators.append(delimiter)
                i += 1
                continue
            if text.startswith("\r\n", i):
                end, i = "\r\n", i + 2
            elif i < n:
                end, i = text[i], i + 1
            break
        rows.append(_Row(fields, separators, end))
    return rows


def _quote(value: str, delimiter: str) -> str:
    """PHP fputcsv's rule: quote when the field has the delimiter, a quote, a space or a line end."""
    if any(c in value for c in (delimiter, '"', " ", "\t", "\r", "\n", "\\")):
        return '"' + value.replace('"', '""') + '"'
    return value


def _decode(data: bytes) -> tuple[str, str, bool]:
    bom = data.startswith(_BOM)
    body = data[len(_BOM) :] if bom else data
    for encoding in ("utf-8", "cp932", "latin-1"):
        try:
            return body.decode(encoding), encoding, bom
        except UnicodeDecodeError:
            continue
    raise WorksheetError(
        Text(
            "The worksheet's text encoding is not recognised.",
            "成績ワークシートの文字コードを判別できません。",
        )
    )


def _column(header: list[str], *names: str) -> int | None:
    lowered = [h.strip().lower() for h in header]
    for name in names:
        if name.lower() in lowered:
            return lowered.index(name.lower())
    return None


def fill_worksheet(
    data: bytes, grades: dict[str, tuple[float, str]], fmt_grade: Callable[[float, float], str] | None = None
) -> tuple[bytes, int]:
    """The worksheet with `Grade` (score out of 100 scaled to the row's maximum) and
    `Feedback comments` filled for each participant id in `grades`; how many rows changed."""
    text, encoding, bom = _decode(data)
    first_line = text.split("\n", 1)[0]
    delimiter = max((",", ";", "\t", ":"), key=first_line.count)
    rows = _parse(text, delimiter)
    if not rows:
        raise WorksheetError(Text("The worksheet is empty.", "成績ワークシートが空です。"))
    header = [f.value for f in rows[0].fields]
    ident = _column(header, "Identifier", "識別子")
    grade = _column(header, "Grade", "評点")
    maximum = _column(header, "Maximum Grade", "Maximum grade", "最大評点")
    feedback = _column(header, "Feedback comments", "フィードバックコメント")
    if ident is None or grade is None:
        raise WorksheetError(
            Text(
                "This is not Moodle's grading worksheet: it needs the columns 'Identifier' and 'Grade'. "
                "In Moodle: assignment > View all submissions > Grading action > Download grading worksheet "
                "(with 'Offline grading worksheet' and 'Feedback comments' enabled).",
                "Moodle の成績ワークシートではありません。'Identifier' と 'Grade' の列が必要です。"
                "Moodle の課題 > すべての提出を表示 > 評定操作 > "
                "評定ワークシートをダウンロード で取得してください。",
            ),
        )
    fmt = fmt_grade or (lambda score, top: f"{score * top / 100.0:.2f}")
    changed = 0
    for row in rows[1:]:
        if len(row.fields) <= ident:
            continue
        match = re.search(r"(\d+)\s*$", row.fields[ident].value)
        if not match or match[1] not in grades:
            continue
        score, comment = grades[match[1]]
        top = 100.0
        if maximum is not None and len(row.fields) > maximum:
            try:
                top = float(row.fields[maximum].value.replace(",", ".") or "100")
            except ValueError:
                top = 100.0
        # The grade is a number we format; the comment is text a spreadsheet might run.
        for index, value in ((grade, fmt(score, top)), (feedback, safe_cell(comment))):
            if index is None:
                continue
            while len(row.fields) <= index:
                row.fields.append(_Field("", ""))
                row.separators.append(delimiter)
            row.fields[index] = _Field(_quote(value, delimiter), value)
        changed += 1
    out = "".join(
        "".join(
            f.raw + (row.separators[k] if k < len(row.separators) else "") for k, f in enumerate(row.fields)
        )
        + row.end
        for row in rows
    )
    encoded = out.encode(encoding, errors="replace")
    return (_BOM + encoded if bom else encoded), changed
