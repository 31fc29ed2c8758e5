"""Moodle's grading worksheet, filled: `Grade` and `Feedback comments` written for each
graded participant, every other field as it came, in the encoding it came in.

Moodle writes the worksheet as UTF-8 CSV; a teacher who opens it in a spreadsheet and
saves it again may send it back as UTF-8 with a byte-order mark, as Shift_JIS (cp932,
Japanese Excel's "CSV"), as Windows-1252/Latin-1 (a European Excel's "CSV"), or as UTF-16
with a byte-order mark, tab-separated (Excel's "Unicode text").  Moodle's upload form asks
which encoding the file is in, so the file goes back in the encoding it came in, and a
feedback that encoding cannot hold (Japanese in Latin-1) is refused with a reason, never
written as `???`.  The header row is in the teacher's language: the columns are found by
app.exports.worksheet_columns.
"""

from __future__ import annotations

import unicodedata
from collections.abc import Callable
from dataclasses import dataclass

from charset_normalizer import from_bytes

from app.exports.csvsafe import safe_cell
from app.exports.worksheet_columns import find_columns, participant_number
from grader import Text

_BOMS = (
    (b"\xef\xbb\xbf", "utf-8", "UTF-8"),
    (b"\xff\xfe", "utf-16-le", "UTF-16"),
    (b"\xfe\xff", "utf-16-be", "UTF-16"),
)
# The two single- and double-byte encodings a spreadsheet saves "CSV" in here; both decode
# many byte strings, so when both do, charset-normalizer judges which reads as text.
_LEGACY = {"cp932": "Shift_JIS (cp932)", "cp1252": "Windows-1252 (Latin-1)"}
# The answer's Content-Type charset (IANA's names) for each codec.
_CHARSETS = {
    "utf-8": "utf-8",
    "utf-16-le": "utf-16",
    "utf-16-be": "utf-16",
    "cp932": "windows-31j",
    "cp1252": "windows-1252",
    "latin-1": "iso-8859-1",
}


class WorksheetError(ValueError):
    """A worksheet we cannot fill (400): not Moodle's, empty, unreadable."""

    status = 400
    code = "bad_worksheet"

    def __init__(self, text: Text) -> None:
        super().__init__(text.en)
        self.text = text


class FeedbackNotEncodable(WorksheetError):
    """A feedback the worksheet's own encoding cannot hold (422): nothing was filled."""

    status = 422
    code = "feedback_not_encodable"


@dataclass(frozen=True)
class Encoding:
    codec: str  # Python's codec for the body (after the byte-order mark)
    bom: bytes
    label: str  # as a teacher knows it

    @property
    def charset(self) -> str:
        return _CHARSETS[self.codec]


@dataclass(frozen=True)
class Filled:
    data: bytes
    rows: int  # how many rows were filled
    encoding: Encoding


def detect(data: bytes) -> tuple[str, Encoding]:
    """The worksheet's text and the encoding it is in."""
    for bom, codec, label in _BOMS:
        if data.startswith(bom):
            return _decoded(data[len(bom) :], Encoding(codec, bom, label))
    if len(data) >= 4 and data[1::2].count(0) * 4 > len(data):  # UTF-16 without its mark
        return _decoded(data, Encoding("utf-16-le", b"", "UTF-16"))
    if len(data) >= 4 and data[0::2].count(0) * 4 > len(data):
        return _decoded(data, Encoding("utf-16-be", b"", "UTF-16"))
    try:
        return data.decode("utf-8"), Encoding("utf-8", b"", "UTF-8")
    except UnicodeDecodeError:
        pass
    fitting = [codec for codec in _LEGACY if _decodes(data, codec)]
    if len(fitting) > 1:
        best = from_bytes(data, cp_isolation=fitting).best()
        fitting = [best.encoding] if best is not None and best.encoding in fitting else fitting
    codec = fitting[0] if fitting else "latin-1"  # latin-1 reads every byte
    label = _LEGACY.get(codec, "Latin-1 (ISO-8859-1)")
    return data.decode(codec), Encoding(codec, b"", label)


def _decodes(data: bytes, codec: str) -> bool:
    try:
        data.decode(codec)
    except UnicodeDecodeError:
        return False
    return True


def _decoded(body: bytes, encoding: Encoding) -> tuple[str, Encoding]:
    try:
        return body.decode(encoding.codec), encoding
    except UnicodeDecodeError as exc:
        raise WorksheetError(
            Text(
                f"The worksheet starts as {encoding.label} but byte {exc.start} is not {encoding.label}: "
                "save it again from the spreadsheet program (CSV UTF-8) and upload it again.",
                f"成績ワークシートは {encoding.label} のはずですが、{exc.start} バイト目が {encoding.label} "
                "ではありません。表計算ソフトで CSV UTF-8 として保存し直してアップロードしてください。",
            )
        ) from exc


@dataclass
class _Field:
    raw: str  # exactly as in the file, quotes included
    value: str


@dataclass
class _Row:
    fields: list[_Field]
    separators: list[str]  # between fields (len(fields) - 1)
    end: str  # the line end after the row ("" at the end of the file)


def _field(text: str, i: int, delimiter: str) -> tuple[_Field, int]:
    """The field starting at `i` and where it ends (at a delimiter, a line end or the end)."""
    n, start = len(text), i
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
        return _Field(text[start:i], "".join(value)), i
    while i < n and text[i] not in (delimiter, "\r", "\n"):
        i += 1
    return _Field(text[start:i], text[start:i]), i


def _parse(text: str, delimiter: str) -> list[_Row]:
    rows: list[_Row] = []
    i, n = 0, len(text)
    while i < n:
        row = _Row([], [], "")
        while True:
            field, i = _field(text, i, delimiter)
            row.fields.append(field)
            if i < n and text[i] == delimiter:
                row.separators.append(delimiter)
                i += 1
                continue
            if text.startswith("\r\n", i):
                row.end, i = "\r\n", i + 2
            elif i < n:
                row.end, i = text[i], i + 1
            break
        rows.append(row)
    return rows


def _quote(value: str, delimiter: str) -> str:
    """PHP fputcsv's rule: quote when the field has the delimiter, a quote, a space or a line end."""
    if any(c in value for c in (delimiter, '"', " ", "\t", "\r", "\n", "\\")):
        return '"' + value.replace('"', '""') + '"'
    return value


def _not_moodles() -> WorksheetError:
    return WorksheetError(
        Text(
            "This is not Moodle's grading worksheet: no column is the Identifier (values such as "
            "'Participant 1234', in the teacher's language) or no column is the Grade. "
            "In Moodle: assignment > View all submissions > Grading action > Download grading worksheet "
            "(with 'Offline grading worksheet' and 'Feedback comments' enabled).",
            "Moodle の成績ワークシートではありません。参加者の ID（「参加者1234」の形）の列か評点の列が"
            "見つかりません。Moodle の課題 > すべての提出を表示 > 評定操作 > "
            "評定ワークシートをダウンロード で取得してください。",
        ),
    )


def _unencodable(identifier: str, line: int, value: str, encoding: Encoding) -> FeedbackNotEncodable:
    lost = "".join(dict.fromkeys(c for c in value if not _encodes(c, encoding.codec)))[:10]
    return FeedbackNotEncodable(
        Text(
            f"The feedback for {identifier} (line {line} of the worksheet) has characters that the "
            f"worksheet's encoding, {encoding.label}, cannot hold ({lost}); nothing was filled. "
            "Ask for the feedback in one language that fits (lang=en), or save the worksheet as "
            "CSV UTF-8 in the spreadsheet program and upload it again.",
            f"{identifier}（ワークシートの {line} 行目）のフィードバックには、ワークシートの文字コード "
            f"{encoding.label} で書けない文字（{lost}）があります。何も記入していません。"
            "書ける言語だけのフィードバック（lang=en）にするか、表計算ソフトでワークシートを "
            "CSV UTF-8 で保存し直してアップロードしてください。",
        )
    )


# The feedback's mathematics in the characters a legacy encoding has: Shift_JIS has no
# U+00B7 middle dot, superscript two or approximately-equal, Windows-1252 no U+2212 minus,
# and the diagnoses write "0.4290·L22·(x²−y²)".  Spelled with the first form that fits,
# so nothing is lost; a Japanese feedback in Windows-1252 has no such form and is refused.
# Each character's forms, best first, one word each.
_SPELLED = {
    "\u00b7": "\u30fb *",  # middle dot: katakana's, then a product
    "\u2212": "-",
    "\u2013": "-",
    "\u2297": "(x)",
    "\u2265": "\u2267 >=",
    "\u2264": "\u2266 <=",
    "\u2248": "\u2252 ~=",
    "\u2194": "\u21d4 <->",
    "\u00bd": "1/2",
    "\u00bc": "1/4",
    "\u00b5": "\u03bc u",
}


def _spelled(char: str, codec: str) -> tuple[str, str] | None:
    """A form of `char` that `codec` writes, and the mark it is raised or lowered by."""
    kind, _, codes = unicodedata.decomposition(char).partition(" ")
    if kind in ("<super>", "<sub>"):  # x² -> x^2, L₂₂ -> L_22, M⁻¹ -> M^-1
        base = "".join(chr(int(c, 16)) for c in codes.split())
        fitted = base if _encodes(base, codec) else _spelled(base, codec)
        form = fitted if isinstance(fitted, str) else fitted[1] if fitted else None
        return None if form is None else ("^" if kind == "<super>" else "_", form)
    return next((("", c) for c in _SPELLED.get(char, "").split() if _encodes(c, codec)), None)


def written_in(value: str, codec: str) -> str | None:
    """`value` as `codec` can write it (its mathematics respelled), None when it cannot."""
    if _encodes(value, codec):
        return value
    out: list[str] = []
    mark = ""  # the raised or lowered run going on
    for char in value:
        if _encodes(char, codec):
            out.append(char)
            mark = ""
            continue
        spelled = _spelled(char, codec)
        if spelled is None:
            return None
        out.append(spelled[1] if spelled[0] and spelled[0] == mark else spelled[0] + spelled[1])
        mark = spelled[0]
    return "".join(out)


def _encodes(value: str, codec: str) -> bool:
    try:
        value.encode(codec)
    except UnicodeEncodeError:
        return False
    return True


def _maximum_of(row: _Row, column: int | None) -> tuple[float, str]:
    """The row's maximum grade and its decimal mark (a European spreadsheet writes `,`)."""
    if column is None or len(row.fields) <= column:
        return 100.0, "."
    text = row.fields[column].value.strip()
    try:
        return float(text.replace(",", ".") or "100"), ("," if "," in text else ".")
    except ValueError:
        return 100.0, "."


def _set(row: _Row, index: int, value: str, delimiter: str) -> None:
    while len(row.fields) <= index:
        row.fields.append(_Field("", ""))
        row.separators.append(delimiter)
    row.fields[index] = _Field(_quote(value, delimiter), value)


def fill_worksheet(
    data: bytes, grades: dict[str, tuple[float, str]], fmt_grade: Callable[[float, float], str] | None = None
) -> Filled:
    """The worksheet with the grade (score out of 100 scaled to the row's maximum) and the
    feedback filled for each participant id in `grades`, in the encoding it came in."""
    text, encoding = detect(data)
    first_line = text.split("\n", 1)[0]
    delimiter = max((",", ";", "\t", ":"), key=first_line.count)
    rows = _parse(text, delimiter)
    if not rows:
        raise WorksheetError(Text("The worksheet is empty.", "成績ワークシートが空です。"))
    values = [[f.value for f in row.fields] for row in rows]
    columns = find_columns(values[0], values[1:])
    if columns.identifier is None or columns.grade is None:
        raise _not_moodles()
    fmt = fmt_grade or (lambda score, top: f"{score * top / 100.0:.2f}")
    changed = 0
    for line, row in enumerate(rows[1:], start=2):
        if len(row.fields) <= columns.identifier:
            continue
        number = participant_number(row.fields[columns.identifier].value)
        if number is None or number not in grades:
            continue
        score, comment = grades[number]
        top, mark = _maximum_of(row, columns.maximum)
        # The grade is a number we format; the comment is text a spreadsheet might run.
        _set(row, columns.grade, fmt(score, top).replace(".", mark), delimiter)
        if columns.feedback is not None:
            feedback = safe_cell(comment)
            written = written_in(feedback, encoding.codec)
            if written is None:
                raise _unencodable(row.fields[columns.identifier].value, line, feedback, encoding)
            _set(row, columns.feedback, written, delimiter)
        changed += 1
    out = "".join(
        "".join(
            f.raw + (row.separators[k] if k < len(row.separators) else "") for k, f in enumerate(row.fields)
        )
        + row.end
        for row in rows
    )
    # Every other field is text decoded from this encoding, so it encodes back (to the same
    # bytes, but for cp932's few characters with two codes, written back with NEC's).
    return Filled(encoding.bom + out.encode(encoding.codec), changed, encoding)
