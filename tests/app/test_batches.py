"""Instructors' batches: the Moodle round trip (zip in, worksheet out), progress, regrade."""

from __future__ import annotations

import csv
import io
import json
import zipfile
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.utils.web import AUTH, wait_batch

BOM = b"\xef\xbb\xbf"

# The worksheet as Moodle 4.x writes it ("Download grading worksheet", offline grading
# worksheet and feedback comments enabled): UTF-8 with a byte-order mark, commas,
# fields quoted as PHP's fputcsv quotes them (when they hold a space, comma or quote),
# "\n" line ends.  Participant 106 handed nothing in; 108 has a comma in the name.
WORKSHEET = (
    BOM
    + (
        'Identifier,"Full name","Email address",Status,Grade,"Maximum Grade","Grade can be changed",'
        '"Last modified (submission)","Last modified (grade)","Feedback comments"\n'
        '"Participant 101","Aiko Tanaka",aiko@example.jp,"Submitted for grading",,100.00,Yes,'
        '"Monday, 10 June 2024, 9:00 AM",-,\n'
        '"Participant 102","Ben Carter",ben@example.jp,"Submitted for grading",,100.00,Yes,'
        '"Monday, 10 June 2024, 9:05 AM",-,\n'
        '"Participant 103","Chen Wei",chen@example.jp,"Submitted for grading",,20.00,Yes,'
        '"Monday, 10 June 2024, 9:10 AM",-,\n'
        '"Participant 104","Daichi Sato",daichi@example.jp,"Submitted for grading",,20.00,Yes,'
        '"Monday, 10 June 2024, 9:15 AM",-,\n'
        '"Participant 106","Fumi Kato",fumi@example.jp,"No submission",,100.00,Yes,-,-,\n'
        '"Participant 107","山田 花子",hanako@example.jp,"Submitted for grading",,100.00,Yes,'
        '"Monday, 10 June 2024, 9:20 AM",-,\n'
        '"Participant 108","Smith, John ""JJ""",john@example.jp,"No submission",,100.00,Yes,-,-,\n'
    ).encode()
)


def moodle_zip(correct: bytes, xor: bytes, cosine: bytes) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("Aiko Tanaka_101_assignsubmission_file_/ggsample10.vert", correct)
        z.writestr("Ben Carter_102_assignsubmission_file_/ggsample10.vert", xor)
        z.writestr("Chen Wei_103_assignsubmission_file_/ggsample10.vert", cosine)
        z.writestr("Daichi Sato_104_assignsubmission_file_ggsample10.vert", correct)  # the older flat form
        z.writestr("Emi Ito_105_assignsubmission_onlinetext_/onlinetext.html", "<p>hello</p>")
        z.writestr("山田 花子_107_assignsubmission_file_/ggsample10.vert", correct)
    return out.getvalue()


@pytest.fixture(scope="module")
def moodle_batch(
    client: TestClient, correct_source: bytes, xor_source: bytes, cosine_source: bytes
) -> dict[str, Any]:
    archive = moodle_zip(correct_source, xor_source, cosine_source)
    response = client.post("/api/batches", files={"archive": ("submissions.zip", archive)}, headers=AUTH)
    assert response.status_code == 202
    body: dict[str, Any] = response.json()
    assert body["kind"] == "moodle"
    assert body["total"] == 5
    wait_batch(client, body["id"])
    return body


def test_batch_progress(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    body = client.get(f"/api/batches/{moodle_batch['id']}", headers=AUTH).json()
    assert {k: body[k] for k in ("status", "total", "done", "passed", "failed")} == {
        "status": "done",
        "total": 5,
        "done": 5,
        "passed": 3,
        "failed": 2,
    }


def test_results_json_has_one_row_per_submission(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    rows = client.get(f"/api/batches/{moodle_batch['id']}/results.json", headers=AUTH).json()["results"]
    by_id = {r["participant_id"]: r for r in rows}
    assert set(by_id) == {"101", "102", "103", "104", "107"}
    assert by_id["101"]["name"] == "Aiko Tanaka" and by_id["101"]["passed"] is True
    assert by_id["107"]["name"] == "山田 花子" and by_id["107"]["score"] == 100.0
    assert by_id["102"]["status"] == "compile_error" and by_id["102"]["passed"] is False
    assert by_id["104"]["file"] == "ggsample10.vert"
    assert "line 30" in by_id["102"]["feedback"]
    assert by_id["103"]["url"].endswith(f"/s/{by_id['103']['submission_id']}")


def test_results_csv(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    response = client.get(f"/api/batches/{moodle_batch['id']}/results.csv?lang=en", headers=AUTH)
    assert response.content.startswith(BOM)
    rows = list(csv.DictReader(io.StringIO(response.content[3:].decode("utf-8"))))
    assert [r["participant_id"] for r in rows] == ["101", "102", "103", "104", "107"]
    assert list(rows[0]) == ["participant_id", "name", "file", "status", "passed", "score", "feedback", "url"]
    assert rows[0]["passed"] == "true" and rows[0]["score"] == "100"
    assert rows[1]["feedback"].startswith("Not passed")


def test_events_stream_progress_until_done(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    events = []
    with client.stream("GET", f"/api/batches/{moodle_batch['id']}/events", headers=AUTH) as response:
        assert response.headers["content-type"].startswith("text/event-stream")
        kind = None
        for line in response.iter_lines():
            if line.startswith("event: "):
                kind = line[7:]
            elif line.startswith("data: "):
                events.append((kind, json.loads(line[6:])))
    assert events[-1][0] == "done"
    assert events[-1][1]["done"] == 5 and events[-1][1]["passed"] == 3


def test_moodle_worksheet_round_trip(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    response = client.post(
        f"/api/batches/{moodle_batch['id']}/moodle-worksheet",
        files={"worksheet": ("Grades-ggsample10.csv", WORKSHEET, "text/csv")},
        headers=AUTH,
    )
    assert response.status_code == 200
    out = response.content
    assert out.startswith(BOM)
    original_lines = WORKSHEET.split(b"\n")
    lines = out.split(b"\n")
    assert len(lines) == len(original_lines)
    assert lines[0] == original_lines[0]  # header untouched, same order
    for k in (5, 7):  # participants 106 and 108: nothing handed in, rows byte for byte the same
        assert lines[k] == original_lines[k]
    before = list(csv.reader(io.StringIO(WORKSHEET[3:].decode())))
    after = list(csv.reader(io.StringIO(out[3:].decode())))
    header = before[0]
    grade, feedback = header.index("Grade"), header.index("Feedback comments")
    for old, new in zip(before[1:], after[1:], strict=True):
        assert [v for i, v in enumerate(old) if i not in (grade, feedback)] == [
            v for i, v in enumerate(new) if i not in (grade, feedback)
        ]
    rows = {r[0]: r for r in after[1:]}
    assert rows["Participant 101"][grade] == "100.00"
    assert "合格" in rows["Participant 101"][feedback] and "Passed" in rows["Participant 101"][feedback]
    assert rows["Participant 102"][grade] == "0.00"
    assert "30" in rows["Participant 102"][feedback]
    assert rows["Participant 104"][grade] == "20.00"  # 100 % of a maximum of 20
    assert 0.0 < float(rows["Participant 103"][grade]) < 20.0
    assert rows["Participant 107"][grade] == "100.00"
    assert rows["Participant 106"][grade] == "" and rows["Participant 106"][feedback] == ""


def test_worksheet_that_is_not_moodles_is_400(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    response = client.post(
        f"/api/batches/{moodle_batch['id']}/moodle-worksheet",
        files={"worksheet": ("x.csv", b"a,b\n1,2\n")},
        headers=AUTH,
    )
    assert response.status_code == 400
    assert "Identifier" in response.json()["error"]["message"]


def test_batch_item_images_are_drawn_on_demand(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    rows = client.get(f"/api/batches/{moodle_batch['id']}/results.json", headers=AUTH).json()["results"]
    item = next(r for r in rows if r["participant_id"] == "101")
    report = client.get(f"/api/submissions/{item['submission_id']}").json()
    assert "student-0" in report["links"]["images"]
    image = client.get(report["links"]["images"]["student-0"].split("testserver", 1)[1])
    assert image.status_code == 200 and image.content.startswith(b"\x89PNG")


def test_regrade_gives_the_same_results(client: TestClient, moodle_batch: dict[str, Any]) -> None:
    url = f"/api/batches/{moodle_batch['id']}"
    before = client.get(f"{url}/results.json", headers=AUTH).json()["results"]
    response = client.post(f"{url}/regrade", headers=AUTH)
    assert response.status_code == 202
    restarted = response.json()  # counted before the jobs went out: all five queued again
    assert restarted["queued"] == 5 and restarted["done"] == 0 and restarted["status"] != "done"
    done = wait_batch(client, moodle_batch["id"])
    assert done["regrades"] == 1 and done["done"] == 5
    after = client.get(f"{url}/results.json", headers=AUTH).json()["results"]
    assert [(r["submission_id"], r["score"], r["status"]) for r in after] == [
        (r["submission_id"], r["score"], r["status"]) for r in before
    ]


def test_plain_zip_and_several_files(client: TestClient, correct_source: bytes, xor_source: bytes) -> None:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        z.writestr("group-a/alice.vert", correct_source)
        z.writestr("bob.VERT", xor_source)
        z.writestr("notes.txt", "not a shader")
    response = client.post("/api/batches", files={"archive": ("a.zip", out.getvalue())}, headers=AUTH)
    assert response.status_code == 202
    assert response.json()["kind"] == "zip" and response.json()["total"] == 2
    wait_batch(client, response.json()["id"])
    rows = client.get(f"/api/batches/{response.json()['id']}/results.json", headers=AUTH).json()["results"]
    assert sorted((r["file"], r["passed"]) for r in rows) == [
        ("bob.VERT", False),
        ("group-a/alice.vert", True),
    ]

    files = [("files", ("one.vert", correct_source)), ("files", ("two.vert", correct_source))]
    several = client.post("/api/batches", files=files, headers=AUTH)
    assert several.status_code == 202 and several.json()["total"] == 2
    assert wait_batch(client, several.json()["id"])["passed"] == 2


def test_batch_without_archive_or_files_is_422(client: TestClient) -> None:
    response = client.post("/api/batches", data={"x": "1"}, headers=AUTH)
    assert response.status_code == 422
    assert "archive" in response.json()["error"]["message"]
