"""The REST API with a real SQLite file and real workers."""

from __future__ import annotations

import io
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient
from PIL import Image
from sqlalchemy import update

from app.storage.models import Submission
from grader import WorkerPool, load_scene
from tests.utils.waiting import wait_until
from tests.utils.web import EXAMPLES, graded_body, upload

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def graded(client: TestClient, correct_source: bytes) -> dict[str, Any]:
    response = upload(client, correct_source, wait=True, fail_on_error=True)
    assert response.status_code == 201
    body: dict[str, Any] = response.json()
    return body


def test_wait_returns_the_engine_report_with_id_and_links(graded: dict[str, Any]) -> None:
    assert graded["passed"] is True
    assert graded["score"] == 100.0
    assert graded["status"] == "graded"
    assert graded["state"] == "done"
    assert graded["student"] == "s1234"
    assert len(graded["id"]) >= 20
    for key in ("file", "diagnoses", "frames", "timings_ms", "images"):
        assert key in graded
    links = graded["links"]
    assert links["page"].endswith(f"/s/{graded['id']}")
    assert links["preview"].endswith(f"/api/submissions/{graded['id']}/preview")
    assert set(links["images"]) == set(graded["images"])
    assert "student-0" in links["images"] and "difference-0" in links["images"]


def test_images_listed_in_the_report_are_served_as_png(client: TestClient, graded: dict[str, Any]) -> None:
    for name in ("student-0", "reference-0", "difference-0"):
        response = client.get(f"/api/submissions/{graded['id']}/images/{name}.png")
        assert response.status_code == 200
        assert response.headers["content-type"] == "image/png"
        assert response.content.startswith(PNG)
    hidden = [k for k, f in enumerate(graded["frames"]) if f["hidden"]]
    assert hidden, "the default grades hidden sets"
    assert client.get(f"/api/submissions/{graded['id']}/images/student-{hidden[0]}.png").status_code == 404
    assert client.get(f"/api/submissions/{graded['id']}/images/..%2Fgrader.db.png").status_code == 404


def test_get_returns_the_same_report(client: TestClient, graded: dict[str, Any]) -> None:
    body = client.get(f"/api/submissions/{graded['id']}").json()
    assert body["frames"] == graded["frames"]
    assert body["score"] == graded["score"]


def test_hidden_sets_are_graded_but_never_revealed(client: TestClient, graded: dict[str, Any]) -> None:
    hidden = [f for f in graded["frames"] if f["hidden"]]
    assert len(hidden) == 4
    assert all(f["set"].startswith("hidden #") for f in hidden)
    text = client.get(f"/api/submissions/{graded['id']}").text
    assert "hidden_seed" not in text
    assert "20240610" not in text  # the seed
    gradescope = client.get(f"/api/submissions/{graded['id']}/gradescope.json").text
    assert "20240610" not in gradescope


def test_the_reference_shader_is_never_served(client: TestClient, graded: dict[str, Any]) -> None:
    scene = load_scene("ggsample10")
    reference = scene.read_shader(scene.reference_shader)
    body_line = next(line for line in reference.splitlines() if "sh[" in line and "=" in line)
    paths = (
        "/static/../shaders/ggsample10/reference.vert",
        "/static/%2e%2e/shaders/ggsample10/reference.vert",
        "/shaders/ggsample10/reference.vert",
        f"/api/submissions/{graded['id']}",
    )
    for path in paths:
        response = client.get(path)
        assert body_line not in response.text


def test_source_endpoint_returns_the_students_text(
    client: TestClient, graded: dict[str, Any], correct_source: bytes
) -> None:
    response = client.get(f"/api/submissions/{graded['id']}/source")
    assert response.status_code == 200
    assert response.text == correct_source.decode()


def test_preview_is_an_animated_webp_and_cached(
    client: TestClient, graded: dict[str, Any], tmp_path: Path
) -> None:
    first = client.get(f"/api/submissions/{graded['id']}/preview")
    assert first.status_code == 200
    assert first.headers["content-type"] == "image/webp"
    assert first.content[:4] == b"RIFF" and first.content[8:12] == b"WEBP"
    assert b"ANIM" in first.content[:200]
    second = client.get(f"/api/submissions/{graded['id']}/preview")
    assert second.content == first.content


def test_the_preview_is_made_from_the_grades_pictures_without_running_the_shader_again(
    make_local_client: Callable[..., TestClient], pool: WorkerPool
) -> None:
    """The animation is the graded course frames, yours beside the reference, put
    together from the stored pictures: no job reaches a worker, and a source that no
    longer compiles would not matter (it is not read)."""
    client = make_local_client()
    graded = upload(client, (EXAMPLES / "wrong-cosine.vert").read_bytes(), wait=True).json()
    assert graded["status"] == "graded" and not graded["passed"]
    api = f"/api/submissions/{graded['id']}"
    assert client.get(f"{api}/images/student-0.png").status_code == 200  # waits for the pictures
    repository = client.app.state.repository  # type: ignore[attr-defined]
    with repository.sessions.begin() as session:  # were the shader run again, this would show
        session.execute(update(Submission).where(Submission.id == graded["id"]).values(source=b"\x00"))
    jobs = pool.stats()["completed"]
    preview = client.get(f"{api}/preview")
    assert preview.status_code == 200 and preview.headers["content-type"] == "image/webp"
    assert pool.stats()["completed"] == jobs  # nothing was graded, compiled or run for it
    frames = [f for f in graded["frames"] if not f["hidden"]]
    shown = {f["set_index"] for f in frames}
    animation = Image.open(io.BytesIO(preview.content))
    assert animation.n_frames == len(shown)  # one frame a shown set
    student = Image.open(io.BytesIO(client.get(f"{api}/images/student-0.png").content)).convert("RGB")
    reference = Image.open(io.BytesIO(client.get(f"{api}/images/reference-0.png").content)).convert("RGB")
    width, height = student.size
    animation.seek(0)
    first = np.asarray(animation.convert("RGB"), dtype=np.int16)
    assert first.shape == (height, 2 * width, 3)
    own, right = first[:, :width], first[:, width:]
    # the graded frame 0 beside its reference, up to the lossy encoding of the animation
    assert np.abs(own - np.asarray(student, dtype=np.int16)).mean() < 2.0
    assert np.abs(right - np.asarray(reference, dtype=np.int16)).mean() < 2.0
    assert np.abs(own - right).mean() > 5.0  # and the wrong shader's half is its own


def test_gradescope_shape(client: TestClient, graded: dict[str, Any]) -> None:
    body = client.get(f"/api/submissions/{graded['id']}/gradescope.json").json()
    assert body["score"] == 100.0
    assert isinstance(body["tests"], list) and len(body["tests"]) >= 3
    for test in body["tests"]:
        assert set(test) >= {"name", "score", "max_score", "status", "output", "visibility"}
        assert test["status"] in ("passed", "failed")
    assert sum(t["max_score"] for t in body["tests"]) == pytest.approx(100.0)
    assert sum(t["score"] for t in body["tests"]) == pytest.approx(body["score"])


def test_compile_error_fails_with_422_and_a_located_diagnosis(client: TestClient, xor_source: bytes) -> None:
    response = upload(client, xor_source, name="wrong-xor.vert", wait=True, fail_on_error=True)
    assert response.status_code == 422
    body = response.json()
    assert body["status"] == "compile_error"
    assert body["passed"] is False
    errors = [d for d in body["diagnoses"] if d["code"] == "compile_error"]
    assert errors and errors[0]["line"] == 30
    assert errors[0]["message_ja"] and errors[0]["message"]
    assert body["links"]["images"] == {}
    preview = client.get(f"/api/submissions/{body['id']}/preview")
    assert preview.status_code == 404
    assert preview.json()["error"]["code"] == "no_preview"


def test_wrong_formula_is_diagnosed_and_scored_below_full(client: TestClient, cosine_source: bytes) -> None:
    response = upload(client, cosine_source, wait=True)
    assert response.status_code == 201
    body = response.json()
    assert body["passed"] is False and body["score"] < 100
    assert "point_light_term" in [d["code"] for d in body["diagnoses"]]
    gradescope = client.get(f"/api/submissions/{body['id']}/gradescope.json").json()
    assert gradescope["score"] == body["score"]
    assert any(t["status"] == "failed" for t in gradescope["tests"])


def test_without_wait_answers_201_then_the_report_arrives(client: TestClient, correct_source: bytes) -> None:
    response = upload(client, correct_source)
    assert response.status_code == 201
    body = response.json()
    assert body["status"] in ("queued", "running", "done")
    assert set(body["links"]) >= {"self", "page", "preview", "images"}
    state = wait_until(lambda: graded_body(client, body["id"]), what="the report")
    assert state["passed"] is True


def test_unknown_submission_is_404_json(client: TestClient) -> None:
    response = client.get("/api/submissions/does-not-exist")
    assert response.status_code == 404
    assert response.json()["error"]["message_ja"]


def test_missing_file_field_is_422_in_both_languages(client: TestClient) -> None:
    response = client.post("/api/submissions", data={"student": "x"})
    assert response.status_code == 422
    error = response.json()["error"]
    assert "file" in error["message"] and "file" in error["message_ja"]


def test_oversized_file_is_413(client: TestClient) -> None:
    response = client.post("/api/submissions", files={"file": ("big.vert", b"//" + b"x" * 70000)})
    assert response.status_code == 413
    assert response.json()["error"]["code"] == "too_large"
    huge = client.post("/api/submissions", files={"file": ("huge.vert", b"x" * 300000)})
    assert huge.status_code == 413  # refused from Content-Length, before reading


def test_student_mistakes_are_never_5xx(client: TestClient) -> None:
    for data in (b"", b"\xff\xfe\x00garbage", b"void main() {", "// 日本語\n".encode("shift_jis")):
        response = upload(client, data, wait=True)
        assert response.status_code == 201, response.text
        assert response.json()["passed"] is False
        assert response.json()["status"] in ("rejected", "compile_error", "link_error")


def test_bom_and_crlf_are_graded(client: TestClient, correct_source: bytes) -> None:
    windows = b"\xef\xbb\xbf" + correct_source.replace(b"\n", b"\r\n")
    response = upload(client, windows, wait=True, fail_on_error=True)
    assert response.status_code == 201
    assert response.json()["passed"] is True


def test_rate_limit_answers_429(make_client: Callable[..., TestClient], xor_source: bytes) -> None:
    limited = make_client(rate_limit_per_minute=1, rate_limit_burst=2)
    codes = [upload(limited, xor_source).status_code for _ in range(4)]
    assert codes[:2] == [201, 201]
    assert codes[2] == 429
    last = upload(limited, xor_source)
    assert last.status_code == 429
    assert int(last.headers["retry-after"]) >= 1
    assert last.json()["error"]["code"] == "rate_limited"


def test_instructor_endpoints_need_the_token(client: TestClient) -> None:
    files = {"files": ("a.vert", b"void main(){}")}
    assert client.post("/api/batches", files=files).status_code == 401
    wrong = client.post("/api/batches", files=files, headers={"Authorization": "Bearer nope"})
    assert wrong.status_code == 403
    assert wrong.json()["error"]["message_ja"]
    assert client.get("/api/batches/x").status_code == 401


def test_healthz(client: TestClient) -> None:
    body = client.get("/healthz").json()
    assert body["status"] == "ok"
    assert body["gl_renderer"] and body["gl_version"]
    assert body["workers"]["size"] == 2


def test_openapi_lists_the_routes(client: TestClient) -> None:
    paths = client.get("/openapi.json").json()["paths"]
    for path in (
        "/api/submissions",
        "/api/submissions/{submission_id}",
        "/api/batches",
        "/api/batches/{batch_id}/moodle-worksheet",
        "/healthz",
    ):
        assert path in paths
    assert client.get("/docs").status_code == 200


def test_generated_token_is_private_and_stable(tmp_path: Path) -> None:
    from app.core.security import ensure_instructor_token

    token, generated = ensure_instructor_token(None, tmp_path)
    assert generated and len(token) >= 24
    assert (tmp_path / "instructor-token").stat().st_mode & 0o777 == 0o600
    again, generated_again = ensure_instructor_token(None, tmp_path)
    assert again == token and not generated_again
    assert ensure_instructor_token("given", tmp_path) == ("given", False)
    assert json.dumps(token)


def test_hidden_seed_is_generated_per_installation_and_kept(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from app.core.security import SEED_FILE, ensure_hidden_seed

    first = ensure_hidden_seed(None, tmp_path)
    assert ensure_hidden_seed(None, tmp_path) == first  # kept across restarts
    assert (tmp_path / SEED_FILE).stat().st_mode & 0o777 == 0o600
    assert ensure_hidden_seed(None, tmp_path / "other") != first  # another installation
    assert ensure_hidden_seed(42, tmp_path) == 42  # a configured seed wins


def test_database_url_setting_by_name_alias_and_environment(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from app.core.config import Settings

    assert Settings(database_url="postgresql://a/b").database_url == "postgresql://a/b"
    assert Settings(DATABASE_URL="postgresql://c/d").database_url == "postgresql://c/d"
    monkeypatch.setenv("DATABASE_URL", "postgresql://env/db")
    assert Settings().database_url == "postgresql://env/db"
    assert Settings().sqlalchemy_url.startswith("postgresql+psycopg://")
