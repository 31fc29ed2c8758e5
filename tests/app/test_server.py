"""A real uvicorn process: the README's curl line, 50 parallel uploads, a crash mid-batch."""

from __future__ import annotations

import io
import shutil
import sqlite3
import subprocess
import time
import zipfile
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, HTTP, ROOT, LiveServer, wait_batch

CURL = "curl -fsS -F file=@{file} '{url}/api/submissions?wait=true&fail_on_error=true'"


def readme_curl_line() -> str:
    """The CI line exactly as the README gives it."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    line = next(
        line.strip() for line in readme.splitlines() if line.strip().startswith("curl -fsS -F file=@")
    )
    return line


@pytest.mark.skipif(shutil.which("curl") is None, reason="curl is not installed")
def test_readme_curl_line_passes_and_fails(live_server_factory: Callable[..., LiveServer]) -> None:
    server = live_server_factory()
    line = readme_curl_line()
    assert "wait=true&fail_on_error=true" in line
    command = line.replace("http://127.0.0.1:8000", server.url)
    ok = subprocess.run(command, shell=True, cwd=EXAMPLES, capture_output=True, text=True, timeout=60)
    assert ok.returncode == 0, ok.stderr
    assert '"passed":true' in ok.stdout
    wrong = command.replace("ggsample10.vert", "wrong-xor.vert")
    failed = subprocess.run(wrong, shell=True, cwd=EXAMPLES, capture_output=True, text=True, timeout=60)
    assert failed.returncode == 22  # curl -f on an HTTP error (422)
    assert "422" in failed.stderr

    # 50 uploads at once: every one stored and graded, none lost
    sources = [(EXAMPLES / "ggsample10.vert").read_bytes() + f"\n// {k}\n".encode() for k in range(50)]

    def send(source: bytes) -> tuple[int, str]:
        response = HTTP.post(f"{server.url}/api/submissions", files={"file": ("s.vert", source)}, timeout=60)
        return response.status_code, response.json()["id"]

    with ThreadPoolExecutor(max_workers=50) as threads:
        answers = list(threads.map(send, sources))
    assert [code for code, _ in answers] == [201] * 50
    ids = {i for _, i in answers}
    assert len(ids) == 50
    # A bound for a hang, not a speed: one client's 50 uploads grade one at a time
    # (GRADER_MAX_ACTIVE_PER_CLIENT), each with its own hidden sets, on a busy machine.
    deadline = time.monotonic() + 400
    pending = set(ids)
    while pending and time.monotonic() < deadline:
        for submission_id in list(pending):
            body = HTTP.get(f"{server.url}/api/submissions/{submission_id}", timeout=10).json()
            if body["state"] == "done":
                assert body["passed"] is True
                pending.discard(submission_id)
        time.sleep(0.2)
    assert not pending
    with sqlite3.connect(server.data_dir / "grader.db") as db:
        assert db.execute("select count(*) from submissions where state = 'done'").fetchone()[0] == 52


def test_restart_in_the_middle_of_a_batch(
    live_server_factory: Callable[..., LiveServer], tmp_path: Path
) -> None:
    data_dir = tmp_path / "restart"
    correct = (EXAMPLES / "ggsample10.vert").read_bytes()
    wrong = (EXAMPLES / "wrong-cosine.vert").read_bytes()
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for k in range(40):
            z.writestr(f"s{k:02d}.vert", correct if k % 2 == 0 else wrong)
    first = live_server_factory(data_dir, GRADER_BATCH_IMAGES="true")
    response = HTTP.post(
        f"{first.url}/api/batches", files={"archive": ("b.zip", out.getvalue())}, headers=AUTH, timeout=30
    )
    assert response.status_code == 202
    batch_id = response.json()["id"]

    def three_done() -> dict[str, Any] | None:
        progress: dict[str, Any] = HTTP.get(f"{first.url}/api/batches/{batch_id}", headers=AUTH).json()
        return progress if progress["done"] >= 3 else None

    progress = wait_until(three_done, 180, what="three of the batch to be graded")
    first.kill()
    assert 3 <= progress["done"] < 40, "the crash must come in the middle of the batch"

    second = live_server_factory(data_dir)
    with httpx.Client(base_url=second.url, timeout=30) as http:
        done = wait_batch(http, batch_id, timeout=300)  # a hang bound for a busy machine
        assert done["total"] == 40 and done["done"] == 40
        assert done["passed"] == 20 and done["failed"] == 20
        rows = http.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
    assert len(rows) == 40 and len({r["submission_id"] for r in rows}) == 40
    for row in rows:
        k = int(row["file"][1:3])
        assert row["passed"] is (k % 2 == 0)
        assert row["score"] == (100.0 if k % 2 == 0 else rows[1]["score"])
