"""The API, batch and hostile-input tests, unchanged, on PostgreSQL + Celery over Redis with
a real worker.

The test functions are the ones of `tests/app/test_api.py`, `test_batches.py` and
`test_hostile.py`;
imported here they get this folder's `client` (conftest.py): an app whose state is in
a PostgreSQL database of its own and whose jobs go to a `python -m app.worker` process.
The tests below them check what only this backend has.
"""

from __future__ import annotations

import io
import time
import zipfile
from collections.abc import Callable
from typing import Any

import pytest
from apphelpers import AUTH, EXAMPLES, wait_batch
from conftest import TIMEOUT_S
from fastapi.testclient import TestClient
from scalehelpers import slow_correct
from sqlalchemy import create_engine, text
from test_api import (  # noqa: F401  (imported to run here, on this backend)
    graded,
    test_bom_and_crlf_are_graded,
    test_compile_error_fails_with_422_and_a_located_diagnosis,
    test_get_returns_the_same_report,
    test_gradescope_shape,
    test_healthz,
    test_hidden_sets_are_graded_but_never_revealed,
    test_images_listed_in_the_report_are_served_as_png,
    test_instructor_endpoints_need_the_token,
    test_missing_file_field_is_422_in_both_languages,
    test_openapi_lists_the_routes,
    test_oversized_file_is_413,
    test_preview_is_an_animated_webp_and_cached,
    test_rate_limit_answers_429,
    test_source_endpoint_returns_the_students_text,
    test_student_mistakes_are_never_5xx,
    test_the_reference_shader_is_never_served,
    test_unknown_submission_is_404_json,
    test_wait_returns_the_engine_report_with_id_and_links,
    test_without_wait_answers_201_then_the_report_arrives,
    test_wrong_formula_is_diagnosed_and_scored_below_full,
    upload,
)
from test_batches import (  # noqa: F401
    moodle_batch,
    test_batch_item_images_are_drawn_on_demand,
    test_batch_progress,
    test_batch_without_archive_or_files_is_422,
    test_events_stream_progress_until_done,
    test_moodle_worksheet_round_trip,
    test_plain_zip_and_several_files,
    test_regrade_gives_the_same_results,
    test_results_csv,
    test_results_json_has_one_row_per_submission,
    test_worksheet_that_is_not_moodles_is_400,
)
from test_hostile import (  # noqa: F401
    test_headers_that_lie_about_the_size_are_not_trusted,
    test_not_a_zip_is_400,
    test_oversized_archive_is_413,
    test_oversized_member_is_graded_as_rejected_not_a_crash,
    test_path_traversal_is_refused,
    test_symlink_member_is_refused,
    test_too_many_members_is_refused,
    test_zip_bomb_is_refused_while_extracting,
    test_zip_bomb_spread_over_many_members,
)

pytestmark = pytest.mark.services


def test_healthz_describes_the_queue_and_its_workers(client: TestClient, scaled: dict[str, Any]) -> None:
    body = client.get("/healthz").json()
    assert body["status"] == "ok"
    assert body["backend"] == "celery" and body["queue"] == scaled["queue"]
    assert "llvmpipe" in body["gl_renderer"] or body["gl_renderer"]
    workers = body["workers"]
    assert workers["processes"] == 1 and workers["size"] == 2
    assert workers["queued_jobs"] == 0
    assert [h["id"] for h in workers["hosts"]] == [scaled["worker"].name]


def test_the_worker_graded_and_the_images_are_in_the_database(
    client: TestClient,
    graded: dict[str, Any],  # noqa: F811  (the fixture imported above)
    scaled: dict[str, Any],
) -> None:
    engine = create_engine(scaled["database_url"])
    with engine.connect() as connection:
        claimed_by, attempts, config_key = connection.execute(
            text("SELECT claimed_by, attempts, config_key FROM submissions WHERE id = :i"),
            {"i": graded["id"]},
        ).one()
        names = set(
            connection.execute(
                text("SELECT name FROM blobs WHERE submission_id = :i AND config_key = :k"),
                {"i": graded["id"], "k": config_key},
            ).scalars()
        )
    engine.dispose()
    assert claimed_by == scaled["worker"].name and attempts == 1
    assert {f"{n}.png" for n in graded["images"]} <= names
    web_dir = client.app.state.settings.data_dir  # type: ignore[attr-defined]
    assert not (web_dir / "images").exists()  # nothing on the web machine's disk


def test_the_rate_limit_is_shared_by_web_processes(
    make_client: Callable[..., TestClient], scaled: dict[str, Any], xor_source: bytes
) -> None:
    """Two web processes (apps), one bucket in Redis for the address they both see."""
    queue = f"{scaled['queue']}-ratelimit"  # a queue of their own: nothing of theirs is graded
    first = make_client(rate_limit_per_minute=1, rate_limit_burst=3, queue_name=queue)
    second = make_client(rate_limit_per_minute=1, rate_limit_burst=3, queue_name=queue)
    codes = [upload(app, xor_source).status_code for app in (first, second, first, second)]
    assert codes == [201, 201, 201, 429]


def test_a_runaway_shader_stops_at_the_limit_in_the_worker(client: TestClient) -> None:
    """The engine's time limit holds inside the queue worker: the grading process is
    replaced and the next job is graded."""
    before = client.get("/healthz").json()["workers"]["restarts"]
    # llvmpipe stops a loop after 65535 iterations; two nested ones run for hours.
    slow = (
        (EXAMPLES / "ggsample10.vert")
        .read_bytes()
        .replace(
            b"  idiff = kdiff * e;",
            b"  float w = 0.0;\n  for (int i = 0; i < 60000; ++i)\n"
            b"    for (int j = 0; j < 60000; ++j) w += sin(w + n.x);\n"
            b"  idiff = kdiff * e + vec3(w * 1e-30);",
        )
    )
    started = time.monotonic()
    response = upload(client, slow, name="slow.vert", wait=True)
    assert response.status_code == 201
    body = response.json()
    assert body["status"] == "timeout" and body["passed"] is False
    assert time.monotonic() - started < TIMEOUT_S + 5.0
    assert upload(client, (EXAMPLES / "ggsample10.vert").read_bytes(), wait=True).json()["passed"] is True
    deadline = time.monotonic() + 15  # the heartbeat (every 5 s) brings the restart to /healthz
    while time.monotonic() < deadline:
        if client.get("/healthz").json()["workers"]["restarts"] > before:
            break
        time.sleep(0.5)
    assert client.get("/healthz").json()["workers"]["restarts"] == before + 1


def test_a_student_waiting_goes_before_a_queued_batch(client: TestClient, correct_source: bytes) -> None:
    """Student uploads and batch items share the queue; the student's message has the
    higher priority, so it is graded as soon as a grading process is free."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for k in range(24):
            z.writestr(f"b{k:02d}.vert", slow_correct(k, 2000))  # about 0.4 s each: 5 s for the lot
    batch = client.post("/api/batches", files={"archive": ("b.zip", out.getvalue())}, headers=AUTH).json()
    started = time.monotonic()
    response = upload(client, correct_source, wait=True, fail_on_error=True)
    waited = time.monotonic() - started
    progress = client.get(f"/api/batches/{batch['id']}", headers=AUTH).json()
    assert response.status_code == 201
    assert progress["done"] < 20, "graded before most of the batch"
    assert waited < 3.0
    wait_batch(client, batch["id"])
