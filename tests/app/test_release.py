"""The hidden sets' release (issue 22): before it a student reads the course sets and
when the hidden ones are shown, in the JSON, the page, its event stream and Gradescope's
results.json, with nothing of the hidden sets' pass/fail or the score; the instructor
reads everything; the instructor sets it per batch over REST; after it, everything."""

from __future__ import annotations

import json
from datetime import UTC, datetime, timedelta, timezone
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.utils.scaled import MakeClient
from tests.utils.web import AUTH, upload, wait_batch

LATER = datetime(2099, 1, 20, 9, 0, tzinfo=timezone(timedelta(hours=9)))  # JST


def _hidden_leaks(body: dict[str, Any]) -> list[str]:
    """What in a student's JSON would tell how the hidden sets did."""
    found = []
    if any(f.get("hidden") for f in body.get("frames", [])):
        found.append("a hidden frame")
    if any(p["key"] == "hidden_sets" for p in body.get("score_parts", [])):
        found.append("the hidden sets' part")
    if body.get("passed") is not None or body.get("score") is not None:
        found.append("a verdict or a score")
    return found


@pytest.fixture(scope="module")
def held_client(make_client: MakeClient) -> TestClient:
    """An installation whose default holds the hidden sets until 2099-01-20 09:00 JST."""
    return make_client(release_hidden_at=LATER)


def test_before_the_installation_release_a_student_reads_the_course_sets_only(
    held_client: TestClient, correct_source: bytes
) -> None:
    sent = upload(held_client, correct_source, wait=True)
    assert sent.status_code == 201, sent.text
    body = sent.json()
    assert _hidden_leaks(body) == []
    assert body["frames"] and all(f["passed"] for f in body["frames"])  # the course sets are there
    assert body["release"]["hidden_sets"] == "withheld"
    assert body["release"]["shown_after"] == "2099-01-20T09:00+09:00"
    assert "2099-01-20 09:00" in body["release"]["ja"] and "以降に表示" in body["release"]["ja"]
    sid = body["id"]
    again = held_client.get(f"/api/submissions/{sid}").json()
    assert _hidden_leaks(again) == [] and again["release"] == body["release"]
    # the instructor reads it all: the hidden frames and the verdict
    full = held_client.get(f"/api/submissions/{sid}", headers=AUTH).json()
    assert full["passed"] is True and full["score"] == 100 and "release" not in full
    assert any(f["hidden"] for f in full["frames"])
    # the page: the course frames, the release sentence, no hidden card, no total score
    page = held_client.get(f"/s/{sid}?lang=ja").text
    assert 'data-verdict="withheld"' in page and "非公開セット: 採点済み。" in page
    assert 'datetime="2099-01-20T09:00+09:00"' in page and 'data-hidden="true"' not in page
    assert 'id="score"' not in page and "合格" not in page.split('id="verdict"')[1].split("</section>")[0]
    assert "指摘は非公開セットの結果と一緒に表示します。" in page  # not "no finding: it matches"
    english = held_client.get(f"/s/{sid}?lang=en").text
    assert "Hidden sets: graded, shown after " in english
    assert 'data-verdict="passed"' in held_client.get(f"/s/{sid}", headers=AUTH).text
    # its event stream sends the same withheld part
    with held_client.stream("GET", f"/s/{sid}/events?lang=en") as stream:
        text = "".join(stream.iter_text())
    done = json.loads(text.split("event: done\ndata: ")[1].split("\n")[0])
    assert done["verdict"] == "withheld" and 'data-hidden="true"' not in done["html"]
    assert "Hidden sets: graded" in done["html"]
    # Gradescope's results.json: a student's copy has no score and no hidden test
    student = held_client.get(f"/api/submissions/{sid}/gradescope.json").json()
    assert student["score"] is None and "Hidden sets: graded" in student["output"]
    assert not any("Hidden" in t["name"] for t in student["tests"])
    instructor = held_client.get(f"/api/submissions/{sid}/gradescope.json", headers=AUTH).json()
    hidden = [t for t in instructor["tests"] if "Hidden" in t["name"]]
    assert instructor["score"] == 100 and hidden and {t["visibility"] for t in hidden} == {"after_published"}
    assert instructor["visibility"] == "after_published"  # the score and verdict wait for publishing too


def test_fail_on_error_judges_the_course_sets_before_the_release(
    held_client: TestClient, correct_source: bytes, cosine_source: bytes
) -> None:
    """curl -f in a student's CI: a correct shader is no failure while the hidden sets are held."""
    assert upload(held_client, correct_source, wait=True, fail_on_error=True).status_code == 201
    assert upload(held_client, cosine_source, wait=True, fail_on_error=True).status_code == 422


def test_a_compile_error_holds_nothing(held_client: TestClient) -> None:
    """No hidden set was graded, so there is nothing to hold: graded 0, said at once."""
    body = upload(held_client, b"void main() { nonsense }\n", wait=True).json()
    assert body["status"] == "compile_error" and body["score"] == 0 and "release" not in body


def test_the_instructor_sets_a_batch_release_over_rest(
    make_client: MakeClient, correct_source: bytes, cosine_source: bytes
) -> None:
    client = make_client()  # no installation default: shown at once
    files = [("files", ("a.vert", correct_source)), ("files", ("b.vert", cosine_source))]
    batch = client.post("/api/batches", files=files, headers=AUTH).json()["id"]
    wait_batch(client, batch)
    rows = client.get(f"/api/batches/{batch}/results.json", headers=AUTH).json()["results"]
    ids = [r["submission_id"] for r in rows]
    assert client.get(f"/api/submissions/{ids[0]}").json()["passed"] is True  # not held
    setting = client.get(f"/api/batches/{batch}/release", headers=AUTH).json()
    assert setting == {"batch_release_at": None, "installation_release_at": None, "release_at": None,
                       "released": True}  # fmt: skip
    assert (
        client.put(f"/api/batches/{batch}/release", json={"release_at": "2099-01-20T09:00"}).status_code
        == 401
    )
    refused = client.put(
        f"/api/batches/{batch}/release", json={"release_at": "2099-01-20T09:00"}, headers=AUTH
    )
    assert refused.status_code == 422  # a time without its zone
    put = client.put(
        f"/api/batches/{batch}/release",
        json={"release_at": "2099-01-20T09:00+09:00", "zone": "Asia/Tokyo"},
        headers=AUTH,
    ).json()
    assert put["batch_release_at"] == "2099-01-20T09:00+09:00" and put["released"] is False
    for sid in ids:
        body = client.get(f"/api/submissions/{sid}").json()
        assert _hidden_leaks(body) == []
        assert "JST" in body["release"]["en"]
    wrong = client.get(f"/api/submissions/{ids[1]}").json()
    assert wrong["diagnoses"]  # a course set failed: its findings are the course sets'
    results = client.get(f"/api/batches/{batch}/results.json", headers=AUTH).json()["results"]
    assert [r["passed"] for r in results] == [True, False]  # the instructor's export is whole
    past = (datetime.now(UTC) - timedelta(minutes=1)).isoformat()
    put = client.put(f"/api/batches/{batch}/release", json={"release_at": past}, headers=AUTH).json()
    assert put["released"] is True
    assert client.get(f"/api/submissions/{ids[0]}").json()["passed"] is True
    now = client.put(f"/api/batches/{batch}/release", json={"now": True, "zone": "Asia/Tokyo"}, headers=AUTH)
    assert now.json()["released"] is True and now.json()["batch_release_at"].endswith("+09:00")
    cleared = client.put(f"/api/batches/{batch}/release", json={"release_at": None}, headers=AUTH).json()
    assert cleared["batch_release_at"] is None and cleared["released"] is True


def test_a_finding_that_names_a_hidden_set_is_held_back() -> None:
    """A wrong output's finding names its worst frame, which may be a hidden set's."""
    from app.exports.release import withheld
    from grader import Diagnosis, FrameResult, GradeReport, Text

    def frame(name: str, hidden: bool, passed: bool) -> FrameResult:
        error = 0.0 if passed else 0.3
        return FrameResult(name, 0, hidden, 0.0, error, (0.0, 0.0, 0.0), 0.0, (0.0, 0.0, 0.0), 0, 0.0, passed)

    frames = [frame("grace", False, False), frame("hidden-7-0", True, False)]
    course = Diagnosis.of("wrong_output", "error", Text("differs (set grace)", "異なります（grace）"),
                          detail={"set": "grace"})  # fmt: skip
    secret = Diagnosis.of("wrong_output", "error", Text("differs (set hidden-7-0)", "（hidden-7-0）"),
                          detail={"set": "hidden-7-0"})  # fmt: skip
    report = GradeReport(file="a.vert", status="graded", frames=frames, diagnoses=[course, secret])
    shown = withheld(report)
    assert [d.detail["set"] for d in shown.diagnoses] == ["grace"]
    assert [f.set for f in shown.frames] == ["grace"] and shown.max_score == 100.0
