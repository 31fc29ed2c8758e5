"""Instructor sets through the service: project a probe, upload it, every grade uses it."""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
from fastapi.testclient import TestClient

from grader.probes.rgbe import write_rgbe
from tests.utils.probes import angular_probe, grace_cathedral, with_offset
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


def angular_hdr(size: int, offset: float) -> bytes:
    """Grace Cathedral as a prefilter.c angular probe, flat .hdr bytes."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "probe.hdr"
        write_rgbe(path, angular_probe(grace_cathedral(), size, offset))
        return path.read_bytes()


def test_an_instructor_uploads_an_angular_hdr_probe(
    make_client: Callable[..., TestClient], correct_source: bytes
) -> None:
    client = make_client()
    offset = 0.2  # the probe's radiance must be positive for RGBE: + a constant, 2√π·0.2 on L00
    added = client.post(
        "/api/sets", files={"file": ("grace_probe.hdr", angular_hdr(64, offset))}, headers=AUTH
    )
    assert added.status_code == 201, added.text
    body = added.json()
    assert body["added"] == ["grace_probe"]
    probe = body["probe"]
    assert {k: probe[k] for k in ("layout", "width", "height", "order", "exposure")} == {
        "layout": "angular", "width": 64, "height": 64, "order": 2, "exposure": 1.0,
    }  # fmt: skip
    assert any("--layout mirrorball" in n["en"] and "ミラーボール" in n["ja"] for n in probe["notes"])
    (mine,) = [s for s in client.get("/api/sets", headers=AUTH).json()["sets"] if s["origin"] == "instructor"]
    got = np.array(list(mine["coefficients"].values()))
    assert np.abs(got - with_offset(grace_cathedral(), offset)).max() < 3e-3
    report = client.post("/api/submissions?wait=true", files={"file": ("a.vert", correct_source)}).json()
    frame = next(f for f in report["frames"] if f["set"] == "grace_probe")
    assert frame["passed"] and report["passed"] is True


def test_bad_probe_uploads_get_clear_4xx_errors(make_client: Callable[..., TestClient]) -> None:
    client = make_client(max_map_bytes=4096)
    probe = angular_hdr(64, 0.2)  # 16 KiB flat: over this app's limit
    big = client.post("/api/sets", files={"file": ("p.hdr", probe)}, headers=AUTH)
    assert big.status_code == 413 and "GRADER_MAX_MAP_BYTES" in big.json()["error"]["message_ja"]
    junk = client.post(
        "/api/sets", files={"file": ("j.hdr", b"#?RADIANCE\n\n-Y 4 +X 7\n" + bytes(9))}, headers=AUTH
    )
    assert junk.status_code == 400 and junk.json()["error"]["code"] == "bad_map"
    assert "j.hdr" in junk.json()["error"]["message"] and junk.json()["error"]["message_ja"]
    noise = client.post(
        "/api/sets", files={"file": ("n.exr", b"\x76\x2f\x31\x01" + bytes(300))}, headers=AUTH
    )
    assert noise.status_code == 400 and "/tmp" not in noise.text and tempfile.gettempdir() not in noise.text
    small = angular_hdr(16, 0.2)
    layout = client.post(
        "/api/sets", files={"file": ("s.hdr", small)}, data={"layout": "fisheye"}, headers=AUTH
    )
    assert layout.status_code == 400 and layout.json()["error"]["code"] == "bad_layout"
    names = ("latlong", "angular", "mirrorball", "cross", "strip")
    assert all(n in layout.json()["error"]["message"] for n in names)
    lit = b"PF\n16 16\n-1.0\n" + np.ones((16, 16, 3), "<f4").tobytes()  # square, lit corners: ambiguous
    ambiguous = client.post("/api/sets", files={"file": ("lit.pfm", lit)}, headers=AUTH)
    assert ambiguous.status_code == 400 and ambiguous.json()["error"]["code"] == "bad_layout"
    said = ambiguous.json()["error"]
    assert all(n in said["message"] for n in names) and "レイアウト" in said["message_ja"]
    assert "lit.pfm" in said["message"] and tempfile.gettempdir() not in ambiguous.text
    named = client.post(  # a browser on Windows may send the whole path: the set is named "lit"
        "/api/sets", files={"file": ("C:\\probes\\lit.pfm", lit)}, data={"layout": "angular"}, headers=AUTH
    )
    assert named.status_code == 201 and named.json()["probe"]["layout"] == "angular"
    assert named.json()["added"] == ["lit"]
