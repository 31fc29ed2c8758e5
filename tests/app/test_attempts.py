"""Students' attempts kept on the server (issue 22): a named upload is an attempt of that
student's key, the browser that named the student first reads them back (a classmate
typing the same name does not), Moodle participants' batch files are theirs too, the
instructor sees per student the attempts, the latest and the best, and downloads them
as CSV.  On real SQLite, and on PostgreSQL with the queue backend (marked services)."""

from __future__ import annotations

import csv
import io
import zipfile
from typing import Any

import pytest
from fastapi.testclient import TestClient

from app.storage.student_keys import lti_key, typed_key
from tests.utils.scaled import MakeClient
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, TOKEN, wait_batch

BROKEN = b"void main() { nonsense }\n"


def test_a_typed_name_is_one_key_however_it_is_spaced() -> None:
    assert typed_key("田中　太郎") == typed_key("田中 太郎") == typed_key(" 田中太郎 ") == "name:田中太郎"
    assert typed_key("Taro TANAKA") == typed_key("taro tanaka") == "name:tarotanaka"
    assert typed_key("ｓ１２３４") == "name:s1234"  # full-width letters and digits
    assert typed_key("参加者101") == typed_key("Participant 101") == "moodle:101"
    assert typed_key("1234567") == "name:1234567"  # a student number is no participant id
    assert typed_key("  ") is None and typed_key(None) is None
    assert lti_key("https://lms.example.jp", "d1", "c|2", "u1") == "lti:https://lms.example.jp|d1|c%7C2|u1"


def _send(client: TestClient, source: bytes, student: str, wait: bool = True) -> dict[str, Any]:
    answer = client.post(
        f"/api/submissions?wait={str(wait).lower()}",
        files={"file": ("ggsample10.vert", source)},
        data={"student": student},
    )
    assert answer.status_code in (201, 202), answer.text
    body: dict[str, Any] = answer.json()
    return body


def _mine(client: TestClient) -> dict[str, Any]:
    body: dict[str, Any] = client.get("/api/students/me/attempts").json()
    return body


def _student(client: TestClient, key: str) -> dict[str, Any]:
    found = [s for s in client.get("/api/students", headers=AUTH).json()["students"] if s["key"] == key]
    assert len(found) == 1, found
    return found[0]


def test_a_named_students_attempts_are_read_back_by_their_browser_only(
    make_client: MakeClient, correct_source: bytes, cosine_source: bytes
) -> None:
    first = make_client()
    other = TestClient(first.app)  # a classmate's browser on the same service: no cookie
    wrong = _send(first, cosine_source, "田中　太郎")
    assert "grader_student" in first.cookies
    broken = _send(first, BROKEN, "田中 太郎")
    right = _send(first, correct_source, "田中太郎")
    mine = _mine(first)
    assert mine["student"] == "田中　太郎"
    assert [a["id"] for a in mine["attempts"]] == [right["id"], broken["id"], wrong["id"]]  # newest first
    verdicts = [(a["verdict"], a["score"]) for a in mine["attempts"]]
    assert verdicts[0] == ("passed", 100.0) and verdicts[2][0] == "failed"
    assert verdicts[1] == ("failed", 0.0)  # a compile error is graded 0, not "not graded"
    assert mine["attempts"][0]["created_at"].endswith("+00:00")  # stored with its zone
    # the classmate typing the same name: the attempt is kept, nothing is read back
    copied = _send(other, correct_source, "田中 太郎")
    assert "grader_student" not in other.cookies
    assert _mine(other) == {"student": None, "attempts": []}
    assert copied["id"] not in [a["id"] for a in _mine(first)["attempts"]]  # nor theirs to the first
    # the instructor sees all four under one key, the latest and the best
    student = _student(first, "name:田中太郎")
    assert student["attempts"] == 4 and student["latest"]["id"] == copied["id"]
    assert student["best"]["id"] == right["id"] and student["best"]["score"] == 100.0  # the first 100
    one = first.get("/api/students/attempts", params={"key": "name:田中太郎"}, headers=AUTH).json()
    assert [a["id"] for a in one["all"]] == [wrong["id"], broken["id"], right["id"], copied["id"]]
    assert first.get("/api/students").status_code == 401
    assert first.get("/api/students.csv").status_code == 401


def test_a_submission_left_while_grading_is_graded_in_the_history(
    make_client: MakeClient, correct_source: bytes
) -> None:
    client = make_client()
    sent = _send(client, correct_source, "Sato Hana", wait=False)
    first = _mine(client)["attempts"][0]
    assert first["id"] == sent["id"] and first["verdict"] in ("pending", "passed")

    def graded() -> dict[str, Any] | None:
        attempt: dict[str, Any] = _mine(client)["attempts"][0]
        return attempt if attempt["verdict"] != "pending" else None

    assert wait_until(graded, what="the attempt's grade")["verdict"] == "passed"


def _class_zip(correct: bytes, cosine: bytes) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        z.writestr("山田 花子_101_assignsubmission_file_/ggsample10.vert", cosine)
        z.writestr("=HYPERLINK(1)_102_assignsubmission_file_/ggsample10.vert", correct)
    return out.getvalue()


@pytest.fixture(scope="module")
def moodle_class(
    make_client: MakeClient, correct_source: bytes, cosine_source: bytes
) -> tuple[TestClient, dict[str, Any]]:
    client = make_client()
    archive = _class_zip(correct_source, cosine_source)
    batch = client.post("/api/batches", files={"archive": ("week10.zip", archive)}, headers=AUTH).json()
    wait_batch(client, batch["id"])
    mine = _send(client, correct_source, "参加者101")  # 101's own self-check, later
    return client, mine


def test_a_moodle_participants_batch_file_and_self_checks_are_one_students(
    moodle_class: tuple[TestClient, dict[str, Any]],
) -> None:
    client, mine = moodle_class
    hanako = _student(client, "moodle:101")
    assert hanako["name"] == "山田 花子"  # Moodle's full name, not what was typed
    assert hanako["attempts"] == 2 and hanako["latest"]["id"] == mine["id"]
    assert hanako["best"]["id"] == mine["id"] and hanako["best"]["score"] == 100.0
    # the self-check's browser reads back its own upload, not the batch's file
    assert [a["id"] for a in _mine(client)["attempts"]] == [mine["id"]]


def test_the_students_csv_reads_in_a_spreadsheet(moodle_class: tuple[TestClient, dict[str, Any]]) -> None:
    client, _mine_upload = moodle_class
    answer = client.get("/api/students.csv", headers=AUTH)
    assert answer.status_code == 200 and answer.headers["content-type"].startswith("text/csv")
    data = answer.content
    assert data.startswith(b"\xef\xbb\xbf") and b"\r\n" in data
    rows = list(csv.reader(io.StringIO(data.decode("utf-8-sig"))))
    assert rows[0][:3] == ["student_key", "name", "attempts"] and rows[0][3] == "latest_at (Asia/Tokyo)"
    by_key = {row[0]: row for row in rows[1:]}
    assert by_key["moodle:101"][1] == "山田 花子" and by_key["moodle:101"][2] == "2"
    assert by_key["moodle:101"][7] == "100"
    assert by_key["moodle:102"][1] == "'=HYPERLINK(1)"  # never run as a formula
    assert len(by_key["moodle:101"][3]) == len("2027-01-20 09:00:00")


def test_the_instructors_pages_list_each_student(moodle_class: tuple[TestClient, dict[str, Any]]) -> None:
    client, mine = moodle_class
    assert (
        client.get(
            "/instructor/students", headers={"Accept": "text/html"}, follow_redirects=False
        ).status_code
        == 303
    )
    client.post("/instructor/login", data={"token": TOKEN}, follow_redirects=False)
    page = client.get("/instructor/students?lang=ja").text
    row = page.split('data-key="moodle:101"')[1].split("</tr>")[0]
    assert "山田 花子" in row and '<td class="num attempts-cell">2</td>' in row and mine["id"] in row
    assert "&#39;=HYPERLINK" not in page and "=HYPERLINK(1)" in page  # escaped text, shown as it is
    one = client.get("/instructor/students/attempts", params={"key": "moodle:101", "lang": "en"}).text
    assert "Attempts of 山田 花子" in one and one.count('<tr data-id="') == 2 and "Moodle batch" in one
    assert client.get("/instructor/students/attempts", params={"key": "name:nobody"}).status_code == 404
    client.post("/instructor/logout")


def test_a_missing_key_is_a_422_that_says_where_it_goes(client: TestClient) -> None:
    """A missing query parameter is said as one: not "send the shader as 'file'"."""
    answer = client.get("/api/students/attempts", headers=AUTH)
    assert answer.status_code == 422
    error = answer.json()["error"]
    assert "key" in error["message"] and "address" in error["message"] and "'file'" not in error["message"]
    assert "アドレス" in error["message_ja"]
