"""How `python -m app` runs uvicorn: slow clients are cut off, forwarded addresses are
believed only from trusted proxies (issue 11, item 10).  Real servers, raw sockets."""

from __future__ import annotations

import select
import socket
import time
from pathlib import Path

from tests.utils.web import HTTP, LiveServer


def _closed_by_server(sock: socket.socket, within_s: float = 60.0) -> bool:
    """Wait (on the condition, with a generous bound) until the server closes."""
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        readable, _, _ = select.select([sock], [], [], 1.0)
        if readable:
            try:
                if sock.recv(4096) == b"":
                    return True
            except ConnectionResetError:
                return True
    return False


def test_a_client_that_never_finishes_its_headers_is_cut_off(tmp_path: Path) -> None:
    server = LiveServer(tmp_path / "slow", GRADER_WORKERS="1", GRADER_HEADER_TIMEOUT_S="1").start()
    try:
        idle = socket.create_connection(("127.0.0.1", server.port))
        dribbling = socket.create_connection(("127.0.0.1", server.port))
        dribbling.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")  # and never the empty line
        # meanwhile the service answers others
        assert HTTP.get(f"{server.url}/healthz", timeout=10).status_code == 200
        assert _closed_by_server(dribbling)
        assert _closed_by_server(idle)  # a connection that sends nothing at all
        idle.close()
        dribbling.close()

        # a keep-alive connection: the next request's headers are held to the same rule
        with socket.create_connection(("127.0.0.1", server.port)) as kept:
            kept.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
            first = kept.recv(65536)
            assert first.startswith(b"HTTP/1.1 200")
            kept.sendall(b"GET /healthz HTTP/1.1\r\n")
            assert _closed_by_server(kept)
    finally:
        server.stop()


def test_a_client_whose_headers_arrive_in_pieces_in_time_is_served(tmp_path: Path) -> None:
    server = LiveServer(tmp_path / "pieces", GRADER_WORKERS="1", GRADER_HEADER_TIMEOUT_S="30").start()
    try:
        with socket.create_connection(("127.0.0.1", server.port), timeout=30) as sock:
            for piece in (b"GET /hea", b"lthz HTTP/1.1\r\n", b"Host: x\r\n", b"\r\n"):
                sock.sendall(piece)
            assert sock.recv(65536).startswith(b"HTTP/1.1 200")
    finally:
        server.stop()


def _burst_of_two(server: LiveServer, forwarded: tuple[str, str]) -> list[int]:
    codes = []
    for address in forwarded:
        answer = HTTP.post(
            f"{server.url}/api/submissions",
            files={"file": ("a.vert", b"void main() {}")},
            headers={"X-Forwarded-For": address},
            timeout=30,
        )
        codes.append(answer.status_code)
    return codes


def test_forwarded_for_is_not_believed_by_default(tmp_path: Path) -> None:
    server = LiveServer(
        tmp_path / "direct", GRADER_WORKERS="1", GRADER_RATE_LIMIT_BURST="1", GRADER_RATE_LIMIT_PER_MINUTE="1"
    ).start()
    try:
        # two made-up addresses from one client: one bucket, the second upload is refused
        assert _burst_of_two(server, ("203.0.113.1", "203.0.113.2")) == [201, 429]
    finally:
        server.stop()


def test_forwarded_for_is_believed_from_a_trusted_proxy(tmp_path: Path) -> None:
    server = LiveServer(
        tmp_path / "proxied",
        GRADER_WORKERS="1",
        GRADER_RATE_LIMIT_BURST="1",
        GRADER_RATE_LIMIT_PER_MINUTE="1",
        GRADER_TRUSTED_PROXIES="127.0.0.1, ::1",
    ).start()
    try:
        # the proxy (this test, at 127.0.0.1) speaks for two clients: a bucket each
        assert _burst_of_two(server, ("203.0.113.1", "203.0.113.2")) == [201, 201]
        assert _burst_of_two(server, ("203.0.113.1", "203.0.113.1")) == [429, 429]
    finally:
        server.stop()
