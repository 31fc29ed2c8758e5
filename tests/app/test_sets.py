"""Instructor sets through the service: project a probe, upload it, every grade uses it."""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

from fastapi.testclient import TestClient

from tests.utils.web import AUTH

ROOT = Path(__file__).resolve().parents[2]


def projected_sun() -> bytes:
    done = subprocess.run(
        [sys.executable, "-m", "grader", "project-env", "sun:theta=0.6,phi=2.0,radius=0.1,power=4", "--json"],
        cwd=ROOT, capture_output=True, check=True, timeout=120,
    )  # fmt: skip
    return done.stdout


def test_instructor_set_is_added_graded_listed_and_removed(
    make_local_client: Callable[..., TestClient], correct_source: bytes, cosine_source: bytes
) -> None:
    # Its own database: the shared apps' sets stay as they are (the queue backend's
    # apps share one database, so this runs on the local backend only).
    client = make_local_client()
    sun = projected_sun()
    added = client.post(
        "/api/sets", files={"file": ("sun.json", sun)}, data={"name": "lab sun"}, headers=AUTH
    )
    assert added.status_code == 201 and added.json() == {"added": ["lab sun"]}

    listed = client.get("/api/sets", headers=AUTH).json()["sets"]
    assert [s["origin"] for s in listed].count("course") == 10
    (mine,) = [s for s in listed if s["origin"] == "instructor"]
    expected = json.loads(sun)["coefficients"][:9]
    assert mine["name"] == "lab sun" and mine["coefficients"]["L00"] == expected[0]

    report = client.post("/api/submissions?wait=true", files={"file": ("a.vert", correct_source)}).json()
    course = [f for f in report["frames"] if not f["hidden"]]
    assert [f["set"] for f in course][-1] == "lab sun" and len(course) == 11
    assert report["passed"] is True
    wrong = client.post("/api/submissions?wait=true", files={"file": ("b.vert", cosine_source)}).json()
    assert not next(f for f in wrong["frames"] if f["set"] == "lab sun")["passed"]

    assert client.delete("/api/sets/lab sun", headers=AUTH).status_code == 204
    after = client.post("/api/submissions?wait=true", files={"file": ("a.vert", correct_source)}).json()
    assert "lab sun" not in [f["set"] for f in after["frames"]]
    assert client.delete("/api/sets/lab sun", headers=AUTH).status_code == 404


def test_bad_set_files_and_course_names_are_refused(client: TestClient) -> None:
    bad = client.post("/api/sets", files={"file": ("x.json", b"{not json")}, headers=AUTH)
    assert bad.status_code == 400 and bad.json()["error"]["message_ja"]
    order1 = json.dumps({"order": 1, "coefficients": [[1, 1, 1]] * 4}).encode()
    short = client.post("/api/sets", files={"file": ("o1.json", order1)}, headers=AUTH)
    assert short.status_code == 400 and "nine" in short.json()["error"]["message"]
    clash = client.post(
        "/api/sets",
        files={"file": ("s.json", projected_sun())},
        data={"name": "Grace Cathedral"},
        headers=AUTH,
    )
    assert clash.status_code == 409
    assert client.get("/api/sets").status_code == 401  # instructors only
