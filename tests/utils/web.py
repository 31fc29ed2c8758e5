"""Helpers of the web tests (imported by conftest.py and the tests)."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from fastapi.testclient import TestClient

from app.core.config import Settings

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
TOKEN = "instructor-test-token-7kQ2xV9pLm4Rz8Wb"  # long enough: short tokens are refused
AUTH = {"Authorization": f"Bearer {TOKEN}"}


def settings_for(data_dir: Path, **overrides: Any) -> Settings:
    values: dict[str, Any] = {
        "data_dir": data_dir,
        "instructor_token": TOKEN,
        "database_url": None,
        "workers": 2,
        "timeout_s": 10.0,
        "rate_limit_per_minute": 100000,
        "rate_limit_burst": 100000,
        "max_zip_bytes": 4 * 1024 * 1024,
        "max_zip_members": 300,
        "max_archive_bytes": 2 * 1024 * 1024,
    }
    # One spelling per field: given both a field's name and its alias, pydantic versions
    # differ in which wins (2.14 takes the name, so DATABASE_URL would be lost).
    if "DATABASE_URL" in overrides:
        overrides["database_url"] = overrides.pop("DATABASE_URL")
    values.update(overrides)
    return Settings(**values)


def runaway_source() -> bytes:
    """A shader whose grading runs for many minutes on llvmpipe, past any time limit.

    The driver cuts every loop at 65535 iterations (grader.source.loops reports that as
    loop_limit), so a long loop alone finishes early; each of these capped iterations is
    32 unrolled sines, which keeps the program running into the wall-clock limit."""
    source = (EXAMPLES / "ggsample10.vert").read_text()
    spin = (
        "  float w = 0.0;\n"
        "  for (int i = 0; i < 1000000; ++i) { for (int j = 0; j < 32; ++j) w += sin(float(i * j) * n.x); }\n"
        "  idiff = kdiff * e + vec3(w * 1e-30);"
    )
    return source.replace("  idiff = kdiff * e;", spin).encode()


def upload(client: TestClient, source: bytes, name: str = "ggsample10.vert", **params: Any) -> Any:
    """POST a shader as a student would; `params` go to the query (`wait=True`, ...)."""
    query = "&".join(f"{k}={str(v).lower()}" for k, v in params.items())
    return client.post(f"/api/submissions?{query}", files={"file": (name, source)}, data={"student": "s1234"})


def graded_body(client: TestClient | httpx.Client, submission_id: str) -> dict[str, Any] | None:
    """The submission's body once it is graded (None before): for `wait_until`."""
    body: dict[str, Any] = client.get(f"/api/submissions/{submission_id}").json()
    return body if body["state"] == "done" else None


def wait_batch(client: TestClient | httpx.Client, batch_id: str, timeout: float = 120.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        body: dict[str, Any] = client.get(f"/api/batches/{batch_id}", headers=AUTH).json()
        if body["status"] == "done":
            return body
        time.sleep(0.1)
    raise AssertionError(f"batch {batch_id} not done after {timeout} s")


# -- a real server --------------------------------------------------------------------


# One client for the tests' own requests to local servers. httpx.get() makes a client
# per call, and each loads the CA bundle into an SSL context even for http:// (42 ms of
# CPU here against 0.2 ms for a request through a kept client): a server start polled
# every 0.1 s, or a wait_until every 0.05 s, kept a core busy. No keep-alive, so every
# request still opens a connection of its own, as httpx.get() did.
HTTP = httpx.Client(timeout=5.0, limits=httpx.Limits(max_keepalive_connections=0))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class ChildProcess:
    """A process a test started: stopped politely, or killed as in a crash."""

    process: subprocess.Popen[bytes] | None = None
    stop_signal = signal.SIGINT
    stop_wait_s = 10.0

    def kill(self) -> None:
        """SIGKILL: no shutdown handler runs, no acknowledgement is sent, as in a crash."""
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL)
            self.process.wait(timeout=10)

    def stop(self) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(self.stop_signal)
            try:
                self.process.wait(timeout=self.stop_wait_s)
            except subprocess.TimeoutExpired:
                self.kill()


class LiveServer(ChildProcess):
    def __init__(self, data_dir: Path, **env: str) -> None:
        self.data_dir = data_dir
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.env = {
            **os.environ,
            "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
            "GRADER_DATA_DIR": str(data_dir),
            "GRADER_INSTRUCTOR_TOKEN": TOKEN,
            "GRADER_RATE_LIMIT_PER_MINUTE": "100000",
            "GRADER_RATE_LIMIT_BURST": "100000",
            **env,
        }
        self.env.pop("DATABASE_URL", None)
        self.process: subprocess.Popen[bytes] | None = None
        self.log = data_dir / f"server-{self.port}.log"

    def start(self, timeout: float = 180.0) -> LiveServer:  # a warm pool starts slowly on a loaded machine
        self.data_dir.mkdir(parents=True, exist_ok=True)
        with self.log.open("ab") as log:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "app", "--port", str(self.port), "--log-level", "warning"],
                cwd=ROOT,
                env=self.env,
                stdout=log,
                stderr=subprocess.STDOUT,
            )
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise AssertionError(f"the server exited: {self.log.read_text(errors='replace')}")
            try:
                # Up: it answers, ok (200) or degraded (503: a queue backend with no worker yet).
                if HTTP.get(f"{self.url}/healthz", timeout=1.0).status_code in (200, 503):
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        raise AssertionError(f"the server did not start: {self.log.read_text(errors='replace')}")


@pytest.fixture()
def live_server_factory(tmp_path: Path) -> Iterator[Callable[..., LiveServer]]:
    servers: list[LiveServer] = []

    def make(data_dir: Path | None = None, **env: str) -> LiveServer:
        server = LiveServer(data_dir or tmp_path / "data", **env)
        servers.append(server)
        return server.start()

    yield make
    for server in servers:
        server.stop()
