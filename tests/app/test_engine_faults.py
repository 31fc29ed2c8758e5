"""Faults of the engine as the service shows them (issue 11, items 3 and 10): a slow
preview is not "does not compile"; an internal error is not a grade."""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from grader.scenes.mesh import icosphere
from tests.utils.scaled import MakeClient
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, ROOT, runaway_source, wait_batch

STAGES = ["queued", "compiling", "running", "scoring"]
SLOW = (ROOT / "tests" / "grader" / "corpus" / "slow_loop.vert").read_bytes()
CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()


def stages_announced(client: TestClient, submission_id: str, lang: str) -> list[str]:
    """The `state` events of a result page's event stream, until its `done`."""
    states: list[str] = []
    with client.stream("GET", f"/s/{submission_id}/events?lang={lang}") as events:
        name = ""
        for line in events.iter_lines():
            if line.startswith("event: "):
                name = line[len("event: ") :]
            elif line.startswith("data: ") and name == "state":
                states.append(json.loads(line[len("data: ") :])["state"])
            elif name == "done":
                return states
    return states


def test_the_preview_of_a_slow_shader_says_slow_not_does_not_compile(make_client: MakeClient) -> None:
    client: TestClient = make_client(timeout_s=2.0)
    made = client.post("/api/submissions", files={"file": ("slow.vert", runaway_source())})
    assert made.status_code == 201
    submission_id = made.json()["id"]
    # the worker's stages reach the waiting page (local pool or Celery worker alike)
    states = stages_announced(client, submission_id, "en")
    assert "running" in states and states == sorted(states, key=STAGES.index), states
    assert client.get(f"/api/submissions/{submission_id}").json()["status"] == "timeout"
    preview = client.get(f"/api/submissions/{submission_id}/preview")
    assert preview.status_code == 404
    error = preview.json()
    text = str(error)
    assert "does not compile" not in text and "コンパイルできない" not in text
    assert "slow" in text and "2 s" in text  # the grading limit it ran past


def write_sphere_obj(path: Path) -> None:
    mesh = icosphere(2, 0.5)
    lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in mesh.positions]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.triangles]
    path.write_text("\n".join(lines) + "\n")


def body(client: TestClient, submission_id: str) -> dict[str, Any]:
    answer: dict[str, Any] = client.get(f"/api/submissions/{submission_id}").json()
    return answer


def test_an_internal_error_is_retried_and_then_graded(make_local_client: MakeClient, tmp_path: Path) -> None:
    """A real transient fault of ours: the mesh to grade on is missing, then appears."""
    mesh = tmp_path / "late.obj"
    client = make_local_client(mesh=mesh)
    made = client.post("/api/submissions", files={"file": ("ok.vert", CORRECT)})
    submission_id = made.json()["id"]
    retrying = wait_until(lambda: body(client, submission_id).get("note"), what="the retry note")
    assert "retry" in retrying["en"] and "やり直します" in retrying["ja"]
    assert body(client, submission_id)["state"] != "done"  # not a grade, not stored as one
    write_sphere_obj(mesh)
    wait_until(lambda: body(client, submission_id)["state"] == "done", what="the retry to grade")
    graded = body(client, submission_id)
    assert graded["status"] == "graded" and graded["passed"] is True and "note" not in graded


def test_a_batch_with_internal_errors_counts_them_neither_passed_nor_failed(
    make_local_client: MakeClient, tmp_path: Path
) -> None:
    client = make_local_client(mesh=tmp_path / "never.obj")
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        z.writestr("a.vert", CORRECT)
        z.writestr("b.vert", CORRECT)
    made = client.post("/api/batches", files={"archive": ("b.zip", archive.getvalue())}, headers=AUTH)
    assert made.status_code == 202
    done = wait_batch(client, made.json()["id"])
    assert done["total"] == 2 and done["done"] == 2
    assert done["passed"] == 0 and done["failed"] == 0 and done["not_graded"] == 2
    rows = client.get(f"/api/batches/{made.json()['id']}/results.json", headers=AUTH).json()["results"]
    assert [(r["status"], r["passed"], r["score"]) for r in rows] == [("internal_error", None, None)] * 2
    assert all("Not graded" in r["feedback"] for r in rows)
    csv_text = client.get(f"/api/batches/{made.json()['id']}/results.csv", headers=AUTH).content.decode(
        "utf-8-sig"
    )
    for line in csv_text.splitlines()[1:]:
        assert ",internal_error,,," in line  # passed and score empty: no grade
    report = body(client, rows[0]["submission_id"])
    assert (
        report["passed"] is None
        and report["score"] is None
        and "Tell your instructor" in report["note"]["en"]
    )


def test_students_see_only_pass_or_fail_of_hidden_frames(make_local_client: MakeClient) -> None:
    client = make_local_client()
    wrong = (ROOT / "tests" / "grader" / "corpus" / "term_swapped_x_y.vert").read_bytes()
    graded = client.post("/api/submissions?wait=true", files={"file": ("w.vert", wrong)}).json()
    hidden = [f for f in graded["frames"] if f["hidden"]]
    course = [f for f in graded["frames"] if not f["hidden"]]
    assert hidden and all(set(f) == {"set", "set_index", "hidden", "angle", "passed"} for f in hidden)
    assert all("max_abs_error" in f and "max_abs_error_rgb" in f for f in course)
    page = client.get(f"/s/{graded['id']}").text
    assert page.count('class="card-error"') == len(course)  # no error number on a hidden card
