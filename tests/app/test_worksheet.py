"""Filling Moodle's grading worksheet: off the event loop, limited, and honest about what
it filled (issue 11, item 9).  A 43 MB worksheet blocked /healthz for 13 s, and another
course's worksheet was answered 200, unchanged, with no sign."""

from __future__ import annotations

import fcntl
import io
import socket
import struct
import termios
import threading
import time
import zipfile
from collections.abc import Callable
from pathlib import Path

import httpx
from fastapi.testclient import TestClient

from tests.utils.web import AUTH, EXAMPLES, LiveServer, wait_batch

SOURCE = (EXAMPLES / "ggsample10.vert").read_bytes()
HEADER = 'Identifier,"Full name",Grade,"Maximum Grade","Feedback comments"\n'


def _moodle_batch(client: TestClient | httpx.Client, ids: tuple[str, ...] = ("101", "102")) -> str:
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        for k, pid in enumerate(ids):
            z.writestr(f"Student {k}_{pid}_assignsubmission_file_/ggsample10.vert", SOURCE)
    created = client.post("/api/batches", files={"archive": ("m.zip", archive.getvalue())}, headers=AUTH)
    assert created.status_code == 202, created.text
    batch_id: str = created.json()["id"]
    wait_batch(client, batch_id)
    return batch_id


def _worksheet(ids: list[str]) -> bytes:
    rows = "".join(f'"Participant {pid}","Name {pid}",,100.00,\n' for pid in ids)
    return ("\ufeff" + HEADER + rows).encode()


def _post(client: TestClient | httpx.Client, batch_id: str, worksheet: bytes) -> httpx.Response:
    return client.post(
        f"/api/batches/{batch_id}/moodle-worksheet",
        files={"worksheet": ("grades.csv", worksheet, "text/csv")},
        headers=AUTH,
    )


def test_the_answer_says_how_many_rows_were_filled(client: TestClient) -> None:
    batch_id = _moodle_batch(client)
    answer = _post(client, batch_id, _worksheet(["101", "102", "999"]))
    assert answer.status_code == 200
    assert answer.headers["x-rows-filled"] == "2"
    assert b'"Participant 999","Name 999",,100.00,\n' in answer.content  # not in the batch: as it was
    assert b'"Participant 101","Name 101",100.00,100.00,' in answer.content


def test_a_worksheet_with_no_row_of_this_batch_is_422(client: TestClient) -> None:
    batch_id = _moodle_batch(client)
    answer = _post(client, batch_id, _worksheet(["501", "502"]))  # another course's participants
    assert answer.status_code == 422
    error = answer.json()["error"]
    assert error["code"] == "no_matching_rows" and "another" in error["message"] and error["message_ja"]


def test_a_worksheet_over_its_limit_is_413_naming_the_worksheet_limit(
    make_local_client: Callable[..., TestClient],
) -> None:
    client = make_local_client(max_worksheet_bytes=1000)
    batch_id = _moodle_batch(client)
    answer = _post(client, batch_id, _worksheet([str(k) for k in range(200)]))
    assert answer.status_code == 413
    error = answer.json()["error"]
    assert "worksheet" in error["message"] and "1000 bytes" in error["message"]
    assert "GRADER_MAX_WORKSHEET_BYTES" in error["message"] and "ワークシート" in error["message_ja"]


def _send_all(server: LiveServer, request: bytes) -> socket.socket:
    """Send a whole request; return once the server's side has taken every byte (the
    client's send queue is empty), i.e. the upload is over and the fill can begin."""
    sock = socket.create_connection(("127.0.0.1", server.port), timeout=120)
    sock.sendall(request)
    unsent = termios.TIOCOUTQ  # bytes not yet acknowledged by the other side
    while struct.unpack("i", fcntl.ioctl(sock, unsent, b"\0\0\0\0"))[0] > 0:
        time.sleep(0.01)
    return sock


def test_healthz_answers_while_a_large_worksheet_fills(tmp_path: Path) -> None:
    server = LiveServer(
        tmp_path / "sheet", GRADER_WORKERS="1", GRADER_MAX_WORKSHEET_BYTES=str(64 * 1024 * 1024)
    ).start()
    try:
        with httpx.Client(base_url=server.url, timeout=120) as http:
            batch_id = _moodle_batch(http)
        # ~20 MB: 100 000 other participants and the batch's two (pure-Python parsing: seconds)
        worksheet = _worksheet([str(200000 + k) for k in range(100000)] + ["101", "102"])
        boundary = "sheet-boundary"
        body = (
            (
                f'--{boundary}\r\nContent-Disposition: form-data; name="worksheet"; filename="g.csv"\r\n'
                "Content-Type: text/csv\r\n\r\n"
            ).encode()
            + worksheet
            + f"\r\n--{boundary}--\r\n".encode()
        )
        head = (
            f"POST /api/batches/{batch_id}/moodle-worksheet HTTP/1.1\r\nHost: x\r\n"
            f"Authorization: {AUTH['Authorization']}\r\nContent-Length: {len(body)}\r\n"
            f"Content-Type: multipart/form-data; boundary={boundary}\r\nConnection: close\r\n\r\n"
        ).encode()
        answered = threading.Event()
        reply: list[bytes] = []
        sock = _send_all(server, head + body)

        def read_reply() -> None:
            chunks = []
            while data := sock.recv(65536):
                chunks.append(data)
            reply.append(b"".join(chunks))
            answered.set()

        reader = threading.Thread(target=read_reply, daemon=True)
        reader.start()
        # The condition: while the worksheet is not answered yet, /healthz answers again and
        # again, each probe sent after the previous one came back.  A fill on the event loop
        # would hold every one of them until the worksheet's answer.
        probes_while_filling = 0
        with httpx.Client(base_url=server.url, timeout=120) as http:
            while not answered.is_set() and probes_while_filling < 5:
                assert http.get("/healthz").status_code == 200
                if not answered.is_set():
                    probes_while_filling += 1
        reader.join(timeout=120)
        sock.close()
        assert probes_while_filling == 5
        assert reply and reply[0].startswith(b"HTTP/1.1 200")
        assert b"x-rows-filled: 2" in reply[0].lower()
    finally:
        server.stop()
