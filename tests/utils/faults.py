"""What the storage-fault tests share: a batch to grade through a fault, its check, and a
request on a keep-alive connection that must stay open."""

from __future__ import annotations

import http.client
import io
import time
import zipfile
from typing import Any
from urllib.parse import urlsplit

import httpx

from tests.utils.outage import OutageProxy
from tests.utils.scaled import slow_correct
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, HTTP

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()
WRONG = (EXAMPLES / "wrong-cosine.vert").read_bytes()


def batch_zip(count: int, iterations: int = 3000) -> bytes:
    """Even items: correct and slow to grade (the fault comes while they grade); odd: wrong."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for k in range(count):
            z.writestr(
                f"s{k:02d}.vert", slow_correct(k, iterations) if k % 2 == 0 else WRONG + f"// {k}\n".encode()
            )
    return out.getvalue()


def start_batch(http: httpx.Client, count: int) -> str:
    response = http.post("/api/batches", files={"archive": ("b.zip", batch_zip(count))}, headers=AUTH)
    assert response.status_code == 202, response.text
    return str(response.json()["id"])


def progress(http: httpx.Client, batch_id: str) -> dict[str, Any]:
    body: dict[str, Any] = http.get(f"/api/batches/{batch_id}", headers=AUTH).json()
    return body


def outage_while_grading(
    http: httpx.Client, proxy: OutageProxy, base_url: str, count: int, seconds: float
) -> str:
    """A batch of `count` started, then the database cut for `seconds` once two are graded
    and well before the last: the batch's id."""
    batch_id = start_batch(http, count)
    before = wait_until(
        lambda: (p := progress(http, batch_id))["done"] >= 2 and p, 180, what="the batch to start grading"
    )
    assert before["done"] < count - 4, "the outage must come while the batch grades"
    hold_outage(proxy, base_url, seconds)
    return batch_id


def check_batch_graded(http: httpx.Client, batch_id: str, count: int) -> None:
    """Every item graded once and right: correct ones passed, wrong ones failed, none
    stored as "not graded" (a storage fault is never the shader's failure)."""
    results = http.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
    assert len(results) == count and len({r["submission_id"] for r in results}) == count
    for row in results:
        k = int(row["file"][1:3])
        assert row["state"] == "done", row
        assert row["passed"] is (k % 2 == 0), row
    done = progress(http, batch_id)
    assert done["not_graded"] == 0 and done["passed"] == (count + 1) // 2


def health(base_url: str) -> httpx.Response | None:
    try:
        return HTTP.get(f"{base_url}/healthz", timeout=5)
    except httpx.HTTPError:
        return None


def wait_health(base_url: str, status: int, reason: str | None = None, timeout: float = 60) -> dict[str, Any]:
    """/healthz once it answers `status` (and names `reason`): what a load balancer sees."""

    def seen() -> dict[str, Any] | None:
        answer = health(base_url)
        if answer is None or answer.status_code != status:
            return None
        body: dict[str, Any] = answer.json()
        return body if reason is None or reason in body["reasons"] else None

    return wait_until(seen, timeout, every=0.1, what=f"/healthz {status} {reason or ''}")


def multipart(source: bytes, name: str = "ggsample10.vert") -> tuple[bytes, str]:
    boundary = "shgrader-test-boundary"
    head = (
        f'--{boundary}\r\nContent-Disposition: form-data; name="file"; filename="{name}"\r\n'
        "Content-Type: application/octet-stream\r\n\r\n"
    ).encode()
    return head + source + f"\r\n--{boundary}--\r\n".encode(), f"multipart/form-data; boundary={boundary}"


def upload_on_kept_connection(base_url: str, source: bytes) -> http.client.HTTPResponse:
    """POST an upload on a keep-alive connection, then GET /healthz on the same one: the
    first answer, after checking that the connection was neither reset nor closed."""
    parts = urlsplit(base_url)
    connection = http.client.HTTPConnection(parts.hostname or "127.0.0.1", parts.port, timeout=60)
    try:
        body, content_type = multipart(source)
        connection.request("POST", "/api/submissions", body=body, headers={"Content-Type": content_type})
        answer = connection.getresponse()
        answer.read()
        kept = connection.sock
        assert kept is not None, "the server closed the connection after its answer"
        connection.request("GET", "/healthz")
        after = connection.getresponse()  # RemoteDisconnected here: the connection was reset
        after.read()
        assert connection.sock is kept, "a new connection was opened: the old one was closed"
        return answer
    finally:
        connection.close()


def hold_outage(proxy: OutageProxy, base_url: str, seconds: float) -> None:
    """Take the database away for `seconds`, checking what clients meet meanwhile: /healthz
    503 `storage_unreachable`, an upload 503 with Retry-After on a connection kept open,
    and another route that needs the database 503 too, never a 500."""
    proxy.down()
    went_down = time.monotonic()
    body = wait_health(base_url, 503, "storage_unreachable", timeout=seconds * 4)
    assert body["status"] == "degraded" and body["storage"] == "storage_unreachable"
    answer = upload_on_kept_connection(base_url, CORRECT)
    assert answer.status == 503 and answer.getheader("Retry-After"), answer.status
    batch = HTTP.get(f"{base_url}/api/batches", headers=AUTH, timeout=30)
    assert batch.status_code == 503 and batch.headers["Retry-After"], batch.text
    left = seconds - (time.monotonic() - went_down)
    if left > 0:
        time.sleep(left)  # the outage's length, not an assertion
    proxy.up()
