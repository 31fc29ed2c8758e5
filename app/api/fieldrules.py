"""The names a client sends that the service stores (a student's name, a file's name, a
Moodle participant's id and name, an archive's name), checked at the edge by the same
rules whatever the database: no NUL (PostgreSQL's text cannot hold one, SQLite's can),
nothing that is not UTF-8 (a lone surrogate), and no more characters than the column
keeps (PostgreSQL's varchar refuses more, SQLite keeps them).  A name that breaks a rule
is a 422 naming the field (and the archive member it came from), not a 500 on one
database and a silent row on the other.
"""

from __future__ import annotations

from collections.abc import Sequence

from app.core.errors import APIError
from app.storage.repository import NewItem
from grader import Text

# The columns' sizes (app/storage/models.py).
MAX_CHARS = {
    "student": 200,
    "file": 512,
    "participant_id": 64,
    "participant_name": 255,
    "archive": 255,
}


def _refused(field: str, problem: Text, member: str | None) -> APIError:
    where = Text(f" (zip entry {member!r})", f"（zip の項目 {member!r}）") if member else Text("", "")
    return APIError(
        422,
        "invalid_field",
        Text(f"The field '{field}'", f"項目 '{field}'") + where + Text(" ", "") + problem,
        detail={"field": field, **({"member": member} if member else {})},
    )


def checked(field: str, value: str | None, member: str | None = None) -> str | None:
    """`value` when it keeps the rules, else the 422 that names `field`."""
    if value is None:
        return None
    if "\x00" in value:
        problem = Text(
            "contains a NUL character (\\0): remove it and send again.",
            "に NUL 文字 (\\0) が含まれています。取り除いてもう一度送ってください。",
        )
        raise _refused(field, problem, member)
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        problem = Text(
            "is not valid UTF-8 text: rename it and send again.",
            "は正しい UTF-8 の文字列ではありません。名前を直してもう一度送ってください。",
        )
        raise _refused(field, problem, member) from None
    limit = MAX_CHARS[field]
    if len(value) > limit:
        problem = Text(
            f"is {len(value)} characters long; at most {limit} are kept: shorten it and send again.",
            f"が {len(value)} 文字あります。{limit} 文字以内に短くしてもう一度送ってください。",
        )
        raise _refused(field, problem, member)
    return value


def checked_items(items: Sequence[NewItem], archive_name: str | None) -> None:
    """Every name of a batch (the archive's, each item's file and participant)."""
    checked("archive", archive_name)
    for item in items:
        checked("file", item.filename, item.filename if archive_name else None)
        checked("participant_id", item.participant_id, item.filename)
        checked("participant_name", item.participant_name, item.filename)
        checked("student", item.student, item.filename)
