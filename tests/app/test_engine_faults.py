"""Faults of the engine as the service shows them (issue 11, items 3 and 10): a slow
preview is not "does not compile"; an internal error is not a grade."""

from __future__ import annotations

from fastapi.testclient import TestClient

from tests.utils.scaled import MakeClient
from tests.utils.web import ROOT

SLOW = (ROOT / "tests" / "grader" / "corpus" / "slow_loop.vert").read_bytes()


def test_the_preview_of_a_slow_shader_says_slow_not_does_not_compile(make_client: MakeClient) -> None:
    client: TestClient = make_client(timeout_s=2.0)
    graded = client.post("/api/submissions?wait=true", files={"file": ("slow.vert", SLOW)})
    assert graded.status_code == 201 and graded.json()["status"] == "timeout"
    preview = client.get(f"/api/submissions/{graded.json()['id']}/preview")
    assert preview.status_code == 404
    error = preview.json()
    text = str(error)
    assert "does not compile" not in text and "コンパイルできない" not in text
    assert "slow" in text and "2 s" in text
