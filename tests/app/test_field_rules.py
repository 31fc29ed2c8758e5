"""Names a client sends are checked at the edge by one rule set (issue 24, item 6): a NUL
in a student's or a file's name, an over-long participant name or id or archive name,
give a 422 naming the field, the same on SQLite and PostgreSQL (where they were 500s),
against a real uvicorn on each database."""

from __future__ import annotations

import io
import zipfile
from collections.abc import Iterator
from typing import Any

import httpx
import pytest

from tests.utils.scaled import need_postgres, postgres_database
from tests.utils.web import AUTH, EXAMPLES, LiveServer

SOURCE = (EXAMPLES / "ggsample10.vert").read_bytes()


@pytest.fixture(params=["sqlite", "postgresql"], scope="module")
def server(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    data = tmp_path_factory.mktemp(f"fields-{request.param}")
    if request.param == "sqlite":
        live = LiveServer(data, GRADER_WORKERS="1").start()
        yield live
        live.stop()
        return
    need_postgres()
    with postgres_database("fields") as url:
        live = LiveServer(data, GRADER_WORKERS="1", GRADER_DATABASE_URL=url).start()
        yield live
        live.stop()


def _zip(members: dict[str, bytes]) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for name, data in members.items():
            archive.writestr(name, data)
    return out.getvalue()


def _raw_upload(client: httpx.Client, path: str, field: str, filename: bytes) -> httpx.Response:
    """A multipart upload whose file name carries raw bytes (httpx would escape a NUL)."""
    boundary = b"grader-test-boundary"
    body = (
        b"--" + boundary + b'\r\nContent-Disposition: form-data; name="' + field.encode()
        + b'"; filename="' + filename + b'"\r\nContent-Type: text/plain\r\n\r\n' + SOURCE
        + b"\r\n--" + boundary + b"--\r\n"
    )  # fmt: skip
    headers = {"Content-Type": f"multipart/form-data; boundary={boundary.decode()}"}
    return client.post(path, content=body, headers=headers)


def _refused(answer: httpx.Response, field: str) -> dict[str, Any]:
    assert answer.status_code == 422, answer.text
    body: dict[str, Any] = answer.json()
    assert f"'{field}'" in body["error"]["message"] and body["error"]["message_ja"]
    assert body["detail"]["field"] == field
    return body


def test_a_nul_in_a_students_name_or_file_name_is_a_422_naming_it(server: LiveServer) -> None:
    with httpx.Client(base_url=server.url, timeout=60) as client:
        upload = {"file": ("a.vert", SOURCE)}
        named = client.post("/api/submissions", files=upload, data={"student": "Ann\x00B"})
        assert "NUL" in _refused(named, "student")["error"]["message"]
        filed = _raw_upload(client, "/api/submissions", "file", b"a\x00.vert")
        _refused(filed, "file")
        long = client.post("/api/submissions", files=upload, data={"student": "x" * 201})
        assert long.status_code == 422 and "student" in long.json()["error"]["message"]
        # and a plain upload still goes in
        assert client.post("/api/submissions", files={"file": ("a.vert", SOURCE)},
                           data={"student": "Ann B"}).status_code == 201  # fmt: skip


def test_over_long_participant_and_archive_names_are_a_422_naming_them(server: LiveServer) -> None:
    folder = "_assignsubmission_file_"
    cases = {
        "participant_name": ("CG.zip", {f"{'N' * 300}_101{folder}/a.vert": SOURCE}),
        "participant_id": ("CG.zip", {f"Ann_{'1' * 70}{folder}/a.vert": SOURCE}),
        "archive": ("A" * 300 + ".zip", {f"Ann_101{folder}/a.vert": SOURCE}),
    }
    with httpx.Client(base_url=server.url, headers=AUTH, timeout=60) as client:
        for field, (name, members) in cases.items():
            answer = client.post("/api/batches", files={"archive": (name, _zip(members))})
            body = _refused(answer, field)
            assert "characters long" in body["error"]["message"], body
        files = _raw_upload(client, "/api/batches", "files", b"b\x00.vert")
        _refused(files, "file")
        fine = client.post("/api/batches", files={"archive": ("CG.zip", _zip(cases["archive"][1]))})
        assert fine.status_code == 202, fine.text
    assert "Traceback" not in server.log.read_text(errors="replace")
