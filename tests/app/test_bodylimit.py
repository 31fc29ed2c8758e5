"""Body limits against a real uvicorn, with raw sockets: chunked uploads that never end.

Issue 11, item 6: limits read only Content-Length, so a chunked upload streamed 1.5 GB to
/api/submissions and 500 MB to /api/batches without a token, all spooled to disk before
the 413/401; the rate limit was taken after the body.  Here a client streams an endless
chunked body and reads whatever the server says meanwhile; the server must answer (and
stop reading) long before the figures of the issue's "done when".
"""

from __future__ import annotations

import json
import select
import socket
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from tests.utils.web import EXAMPLES, HTTP, TOKEN, LiveServer

MB = 1000 * 1000
BLOCK = b"a" * (64 * 1024)
BOUNDARY = "grader-test-boundary"


def _part_head(field_name: str, filename: str) -> bytes:
    return (
        f'--{BOUNDARY}\r\nContent-Disposition: form-data; name="{field_name}"; filename="{filename}"\r\n'
        "Content-Type: application/octet-stream\r\n\r\n"
    ).encode()


def _chunk(data: bytes) -> bytes:
    return b"%x\r\n" % len(data) + data + b"\r\n"


@dataclass
class Answer:
    status: int | None
    headers: dict[str, str]
    body: bytes
    sent: int  # body bytes the client got into the connection before the answer
    reset: bool = False
    extra: dict[str, object] = field(default_factory=dict)

    def json(self) -> dict[str, object]:
        value: dict[str, object] = json.loads(self.body)
        return value


def _parse(raw: bytes) -> tuple[int, dict[str, str], bytes] | None:
    head, sep, rest = raw.partition(b"\r\n\r\n")
    if not sep:
        return None
    lines = head.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    headers = {k.strip().lower(): v.strip() for k, _, v in (line.partition(":") for line in lines[1:])}
    length = int(headers.get("content-length", "0"))
    if len(rest) < length:
        return None
    return status, headers, rest[:length]


def _connect(server: LiveServer) -> socket.socket:
    sock = socket.create_connection(("127.0.0.1", server.port), timeout=30)
    # a small send buffer: what the client counts as sent is close to what the server took
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, 64 * 1024)
    return sock


def _left_to_read(sock: socket.socket) -> bytes:
    """What arrived before a connection was reset, read until the reset or its end."""
    taken = b""
    while True:
        try:
            data = sock.recv(65536)
        except (BlockingIOError, ConnectionResetError, OSError):
            return taken
        if not data:
            return taken
        taken += data


def stream_upload(
    server: LiveServer, path: str, headers: dict[str, str], first: bytes, give_up_after: int
) -> Answer:
    """POST a chunked body that starts with `first` and then never ends, until the server
    answers, closes, or `give_up_after` body bytes are sent."""
    sock = _connect(server)
    head = f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n"
    head += f"Content-Type: multipart/form-data; boundary={BOUNDARY}\r\n"
    head += "".join(f"{k}: {v}\r\n" for k, v in headers.items()) + "\r\n"
    sock.sendall(head.encode())
    sock.setblocking(False)
    pending = memoryview(_chunk(first))
    sent, raw, reset = 0, b"", False
    deadline = time.monotonic() + 120
    try:
        while time.monotonic() < deadline:
            want_write = sent < give_up_after
            readable, writable, _ = select.select([sock], [sock] if want_write else [], [], 1.0)
            if readable:
                try:
                    data = sock.recv(65536)
                except ConnectionResetError:
                    reset = True
                    break
                if not data:
                    break
                raw += data
                if _parse(raw) is not None:
                    break
            elif writable:
                if not pending:
                    pending = memoryview(_chunk(BLOCK))
                try:
                    n = sock.send(pending)
                except (BrokenPipeError, ConnectionResetError):
                    # The server answered and closed while this was still sending: its
                    # answer may be waiting unread before the reset (Linux keeps it).
                    reset = True
                    raw += _left_to_read(sock)
                    break
                sent += n
                pending = pending[n:]
            elif not want_write:
                break  # sent everything we would and nothing comes back
        parsed = _parse(raw)
        answer = Answer(*(parsed or (None, {}, b"")), sent=sent, reset=reset)
        answer.extra["more_taken"] = _bytes_taken_after(sock) if parsed else None
        return answer
    finally:
        sock.close()


def _bytes_taken_after(sock: socket.socket, try_bytes: int = 50 * MB) -> int:
    """After the answer: how much more the connection takes before it errors or stalls
    (a server that stopped reading fills the buffers and then refuses or resets)."""
    taken = 0
    frame = _chunk(BLOCK)
    while taken < try_bytes:
        _r, writable, _ = select.select([], [sock], [], 3.0)
        if not writable:
            return taken  # stalled: nobody reads
        try:
            taken += sock.send(frame)
        except OSError:
            return taken  # closed by the server
    return taken


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    live = LiveServer(
        tmp_path_factory.mktemp("bodylimit"),
        GRADER_WORKERS="1",
        GRADER_MAX_ARCHIVE_BYTES=str(2 * 1024 * 1024),
        GRADER_MAX_WORKSHEET_BYTES=str(256 * 1024),
    )
    live.start()
    yield live
    live.stop()


def test_strangers_chunked_batch_upload_is_refused_before_its_body(server: LiveServer) -> None:
    answer = stream_upload(server, "/api/batches", {}, _part_head("archive", "all.zip"), 100 * MB)
    assert answer.status == 401, answer
    assert answer.sent < 100 * MB
    assert answer.sent < 8 * MB  # in fact nothing was read: only what socket buffers hold
    assert answer.headers["connection"] == "close"
    assert answer.json()["error"]["code"] == "unauthorized"  # type: ignore[index]
    assert answer.extra["more_taken"] is not None and answer.extra["more_taken"] < 20 * MB  # type: ignore[operator]


def test_wrong_token_is_refused_before_the_body_too(server: LiveServer) -> None:
    answer = stream_upload(
        server, "/api/sets", {"Authorization": "Bearer not-it"}, _part_head("file", "s.json"), 100 * MB
    )
    assert answer.status == 403 and answer.sent < 8 * MB


def test_students_chunked_upload_is_413_before_10_MB(server: LiveServer) -> None:
    answer = stream_upload(server, "/api/submissions", {}, _part_head("file", "big.vert"), 10 * MB)
    assert answer.status == 413, answer
    assert answer.sent < 10 * MB
    error = answer.json()["error"]
    assert isinstance(error, dict)
    assert "65536 bytes" in error["message"] and "shader" in error["message"]
    assert "GRADER_MAX_FILE_BYTES" in error["message"] and "シェーダ" in error["message_ja"]
    assert answer.json()["detail"] == {"limit_bytes": 65536, "applies_to": "shader"}
    assert answer.extra["more_taken"] is not None and answer.extra["more_taken"] < 20 * MB  # type: ignore[operator]


def test_instructors_chunked_batch_over_its_limit_is_413_that_states_the_batch_limit(
    server: LiveServer,
) -> None:
    answer = stream_upload(
        server, "/api/batches", {"Authorization": f"Bearer {TOKEN}"}, _part_head("archive", "a.zip"), 100 * MB
    )
    assert answer.status == 413, answer
    # the limit (2 MiB) + 1 MiB of framing allowance + at most 1 MiB read on, + buffers
    assert answer.sent < 12 * MB
    error = answer.json()["error"]
    assert isinstance(error, dict)
    assert "batch" in error["message"] and "2 MiB" in error["message"]
    assert "GRADER_MAX_ARCHIVE_BYTES" in error["message"]
    assert "vertex shader" not in error["message"] and "頂点シェーダ" not in error["message_ja"]


def test_worksheet_413_states_the_worksheet_limit(server: LiveServer) -> None:
    answer = stream_upload(
        server,
        "/api/batches/anything/moodle-worksheet",
        {"Authorization": f"Bearer {TOKEN}"},
        _part_head("worksheet", "grades.csv"),
        100 * MB,
    )
    assert answer.status == 413
    error = answer.json()["error"]
    assert isinstance(error, dict) and "worksheet" in error["message"] and "256 KiB" in error["message"]


def test_a_declared_huge_length_is_answered_without_sending_the_body(server: LiveServer) -> None:
    with _connect(server) as sock:
        sock.sendall(
            b"POST /api/submissions HTTP/1.1\r\nHost: x\r\nContent-Length: 1500000000\r\n"
            b"Content-Type: multipart/form-data; boundary=b\r\n\r\n"
        )
        raw = b""
        while (parsed := _parse(raw)) is None:
            data = sock.recv(65536)
            assert data, raw
            raw += data
    assert parsed[0] == 413 and parsed[1]["connection"] == "close"


def test_a_body_slightly_over_the_limit_still_gets_a_readable_413(server: LiveServer) -> None:
    """Read on past the limit (up to 1 MiB) so a client that sends it all reads the answer."""
    body = _part_head("file", "a.vert") + b"x" * (64 * 1024 + 200 * 1024) + f"\r\n--{BOUNDARY}--\r\n".encode()
    answer = HTTP.post(
        f"{server.url}/api/submissions",
        content=iter([body[k : k + 10000] for k in range(0, len(body), 10000)]),  # chunked
        headers={"Content-Type": f"multipart/form-data; boundary={BOUNDARY}"},
        timeout=30,
    )
    assert answer.status_code == 413
    assert answer.json()["detail"]["applies_to"] == "shader"


def test_a_chunked_upload_within_the_limit_is_graded(server: LiveServer) -> None:
    source = (EXAMPLES / "ggsample10.vert").read_bytes()
    body = _part_head("file", "ggsample10.vert") + source + f"\r\n--{BOUNDARY}--\r\n".encode()
    answer = HTTP.post(
        f"{server.url}/api/submissions?wait=true",
        content=iter([body[k : k + 500] for k in range(0, len(body), 500)]),
        headers={"Content-Type": f"multipart/form-data; boundary={BOUNDARY}"},
        timeout=90,
    )
    assert answer.status_code == 201, answer.text
    assert answer.json()["passed"] is True


def test_a_get_with_a_body_is_answered_and_closed_not_drained(server: LiveServer) -> None:
    with _connect(server) as sock:
        sock.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nContent-Length: 1000000000\r\n\r\n")
        raw = b""
        while (parsed := _parse(raw)) is None:
            data = sock.recv(65536)
            assert data, raw
            raw += data
        assert parsed[0] == 200 and parsed[1]["connection"] == "close"
        sock.setblocking(False)
        assert _bytes_taken_after(sock) < 20 * MB


def test_the_rate_limit_is_taken_before_the_body(tmp_path: Path) -> None:
    live = LiveServer(
        tmp_path / "rate", GRADER_WORKERS="1", GRADER_RATE_LIMIT_BURST="1", GRADER_RATE_LIMIT_PER_MINUTE="1"
    ).start()
    try:
        first = HTTP.post(f"{live.url}/api/submissions", files={"file": ("a.vert", b"void main(){}")})
        assert first.status_code == 201
        answer = stream_upload(live, "/api/submissions", {}, _part_head("file", "b.vert"), 10 * MB)
        assert answer.status == 429 and answer.sent < 8 * MB
        assert int(answer.headers["retry-after"]) >= 1
    finally:
        live.stop()
