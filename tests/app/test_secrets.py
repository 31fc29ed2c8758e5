"""Secrets and the hidden part of the grade (issue 24, item 4), against a real uvicorn:
nothing derived from the hidden seed is published, weak secrets are refused at start
with the reason, and a participant's grade of record cannot be shopped by salting the file.
"""

from __future__ import annotations

import io
import os
import sqlite3
import subprocess
import sys
import zipfile
from pathlib import Path
from typing import Any

import httpx
import pytest

from app.core.security import MIN_SECRET_BITS, SEED_FILE, TOKEN_FILE, token_problem
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, HTTP, ROOT, LiveServer, graded_body, wait_batch

EXAMPLE_ENV = ROOT / "deploy" / "grader.env.example"
CLAMPED = "  idiff = kdiff * min(e, vec3(1.6));"  # wrong only where a set is bright: set-dependent


def _start_refused(tmp_path: Path, **env: str) -> str:
    """Start `python -m app` with `env`; it must exit at once (status 2): its stderr."""
    full = {**os.environ, "GRADER_DATA_DIR": str(tmp_path / "refused"), "PYTHONPATH": str(ROOT), **env}
    done = subprocess.run(
        [sys.executable, "-m", "app", "--port", "1"], cwd=ROOT, env=full, capture_output=True, timeout=120
    )
    assert done.returncode == 2, done.stderr.decode(errors="replace")
    return done.stderr.decode(errors="replace")


def _example_values() -> dict[str, str]:
    pairs = (line.split("=", 1) for line in EXAMPLE_ENV.read_text().splitlines() if "=" in line)
    return {k.strip(): v.strip() for k, v in pairs if not k.startswith("#")}


def test_the_deploy_examples_placeholders_do_not_start(tmp_path: Path) -> None:
    example = _example_values()
    seed_error = _start_refused(tmp_path, GRADER_HIDDEN_SEED=example["GRADER_HIDDEN_SEED"])
    assert "GRADER_HIDDEN_SEED must be a whole number" in seed_error and "secrets.randbits(128)" in seed_error
    token_error = _start_refused(tmp_path, GRADER_INSTRUCTOR_TOKEN=example["GRADER_INSTRUCTOR_TOKEN"])
    assert "GRADER_INSTRUCTOR_TOKEN is the example's placeholder" in token_error
    assert "Traceback" not in seed_error + token_error  # the reason, not a stack


@pytest.mark.parametrize(
    ("name", "value", "said"),
    [
        ("GRADER_HIDDEN_SEED", "123456", "has 17 bits; it needs at least 128"),
        ("GRADER_HIDDEN_SEED", str(2**127 - 1), "has 127 bits"),
        ("GRADER_INSTRUCTOR_TOKEN", "instructor-test-token", "about 123 bits"),
        ("GRADER_INSTRUCTOR_TOKEN", "0123456789abcdef0123456789abcde", "about 124 bits"),  # 31 hex
        ("GRADER_INSTRUCTOR_TOKEN", "ab" * 40, "repeats 2 characters"),
    ],
)
def test_short_hand_set_secrets_are_refused_with_the_reason(
    tmp_path: Path, name: str, value: str, said: str
) -> None:
    assert said in _start_refused(tmp_path, **{name: value})


def test_strong_hand_set_secrets_are_taken() -> None:
    assert token_problem("0123456789abcdef0123456789abcdef") is None  # openssl rand -hex 16
    assert token_problem("Yt6pW3nQ8zLr2Kx5-_aB9c") is None  # 22 base64url characters


def test_generated_secrets_have_128_bits_and_nothing_derived_from_the_seed_is_published(
    tmp_path: Path,
) -> None:
    data = tmp_path / "fresh"
    server = LiveServer(data, GRADER_WORKERS="1")
    del server.env["GRADER_INSTRUCTOR_TOKEN"]
    server.start()
    try:
        seed = int((data / SEED_FILE).read_text())
        token = (data / TOKEN_FILE).read_text().strip()
        assert seed.bit_length() >= MIN_SECRET_BITS and token_problem(token) is None
        answer = HTTP.post(
            f"{server.url}/api/submissions?wait=true",
            files={"file": ("a.vert", (EXAMPLES / "ggsample10.vert").read_bytes())},
            timeout=120,
        )
        assert answer.status_code == 201, answer.text
        with sqlite3.connect(data / "grader.db") as db:
            (key,) = db.execute("SELECT config_key FROM submissions").fetchone()
        published = "".join(
            HTTP.get(f"{server.url}{path}", timeout=30).text
            for path in ("/healthz", f"/api/submissions/{answer.json()['id']}", f"/s/{answer.json()['id']}")
        )
        assert key and key[:16] not in published and str(seed) not in published
        assert "config_key" not in HTTP.get(f"{server.url}/healthz", timeout=30).text
    finally:
        server.stop()


# -- the grade of record ---------------------------------------------------------------


def _salted(salt: int) -> bytes:
    """The same wrong program, a comment apart: what a student shopping for sets tries."""
    source = (EXAMPLES / "ggsample10.vert").read_text().replace("  idiff = kdiff * e;", CLAMPED)
    assert CLAMPED in source
    return f"// try {salt}\n{source}".encode()


def _hidden(body: dict[str, Any]) -> tuple[bool, ...]:
    return tuple(f["passed"] for f in body["frames"] if f["hidden"])


def _batch(server: LiveServer, members: dict[str, bytes], name: str) -> dict[str, dict[str, Any]]:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for path, data in members.items():
            archive.writestr(path, data)
    with httpx.Client(base_url=server.url, headers=AUTH, timeout=120) as client:
        created = client.post("/api/batches", files={"archive": (name, out.getvalue())})
        assert created.status_code == 202, created.text
        wait_batch(client, created.json()["id"], timeout=600)
        rows = client.get(f"/api/batches/{created.json()['id']}/results.json").json()["results"]
        return {row["file"] + "@" + row["participant_id"]: client.get(
            f"/api/submissions/{row['submission_id']}").json() for row in rows}  # fmt: skip


def test_comment_salts_cannot_change_the_hidden_part_of_a_grade_of_record(tmp_path: Path) -> None:
    server = LiveServer(tmp_path / "shop", GRADER_WORKERS="2", GRADER_HIDDEN_SETS="8").start()
    try:
        salts = range(6)
        # The shopping that worked: each salt's self-check draws other sets.
        with httpx.Client(base_url=server.url, timeout=120) as client:
            ids = [client.post("/api/submissions", files={"file": ("a.vert", _salted(s))}).json()["id"]
                   for s in salts]  # fmt: skip
            checks = [wait_until(lambda i=i: graded_body(client, i), timeout=600) for i in ids]
        assert len({_hidden(b) for b in checks}) > 1, "the salts must draw different self-check sets"

        # One participant handing in every salt: one grade, whatever the comment says.
        folder = "Ben Carter_102_assignsubmission_file_"
        tries = {f"{folder}/try{s}.vert": _salted(s) for s in salts}
        tries[f"{folder}/spaced.vert"] = _salted(0).replace(b";\n", b";   \n")  # trailing spaces
        same = _batch(server, tries, "CG-sh-1.zip")
        assert len({(_hidden(b), b["score"]) for b in same.values()}) == 1
        # Downloaded again from Moodle (same assignment), another salt: still that grade.
        again = _batch(server, {f"{folder}/later.vert": _salted(99)}, "CG-sh-1.zip")
        assert {_hidden(b) for b in again.values()} == {_hidden(b) for b in same.values()}
        # The draw is the participant's: others with the same file get sets of their own.
        others = _batch(
            server,
            {f"P{n}_{200 + n}_assignsubmission_file_/a.vert": _salted(0) for n in range(6)},
            "CG-sh-1.zip",
        )
        assert len({_hidden(b) for b in others.values()}) > 1
    finally:
        server.stop()
