"""Light probes through POST /api/sets as instructors bring them (issue 20), and the
projection gate that keeps their projections from starving students (issue 24)."""

from __future__ import annotations

import io
import tempfile
import threading
import zipfile
from collections.abc import Callable
from pathlib import Path

import httpx
import numpy as np
import pytest
from fastapi.testclient import TestClient

from grader.probes.rgbe import write_rgbe
from tests.conftest import PROBE_DATA
from tests.utils.probes import face_image, grace_cathedral, with_offset
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH

OFFSET = 0.2  # RGBE holds positive radiance only: the course's Grace Cathedral + a constant
FACES = {"px": "+X", "nx": "-X", "py": "+Y", "ny": "-Y", "pz": "+Z", "nz": "-Z"}


def hdr_bytes(pixels: np.ndarray) -> bytes:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "map.hdr"
        write_rgbe(path, pixels)
        return path.read_bytes()


def face_files(size: int = 16) -> dict[str, bytes]:
    course = grace_cathedral()
    return {f"lab_{n}.hdr": hdr_bytes(face_image(course, f, size, OFFSET)) for n, f in FACES.items()}


def coefficients_of(client: TestClient, name: str) -> np.ndarray:
    listed = client.get("/api/sets", headers=AUTH).json()["sets"]
    (mine,) = [s for s in listed if s["name"] == name]
    return np.array(list(mine["coefficients"].values()))


def test_six_face_files_and_their_zip_are_one_cube_map(make_local_client: Callable[..., TestClient]) -> None:
    client = make_local_client()
    faces = face_files()
    six = [("file", (name, data)) for name, data in faces.items()]
    added = client.post("/api/sets", files=six, data={"name": "six"}, headers=AUTH)
    assert added.status_code == 201, added.text
    assert added.json()["probe"]["layout"] == "strip-6x1"
    expected = with_offset(grace_cathedral(), OFFSET)
    assert np.abs(coefficients_of(client, "six") - expected).max() < 0.01
    packed = io.BytesIO()
    with zipfile.ZipFile(packed, "w") as archive:
        for name, data in faces.items():
            archive.writestr(f"pisa/{name}", data)
    zipped = client.post("/api/sets", files={"file": ("pisa.zip", packed.getvalue())}, headers=AUTH)
    assert zipped.status_code == 201, zipped.text
    assert zipped.json()["added"] == ["pisa"]
    assert np.abs(coefficients_of(client, "pisa") - coefficients_of(client, "six")).max() < 1e-9
    five = client.post("/api/sets", files=six[:5], headers=AUTH)
    assert five.status_code == 400 and "nz" in five.json()["error"]["message"]
    misnamed = [*six[:5], ("file", ("notes.hdr", faces["lab_nz.hdr"]))]
    wrong = client.post("/api/sets", files=misnamed, headers=AUTH)
    assert wrong.status_code == 400 and wrong.json()["error"]["code"] == "bad_faces"
    assert "notes.hdr" in wrong.json()["error"]["message"] and wrong.json()["error"]["message_ja"]


def test_exposure_and_frame_are_applied_and_said(make_local_client: Callable[..., TestClient]) -> None:
    client = make_local_client()
    six = [("file", (name, data)) for name, data in face_files().items()]
    plain = client.post("/api/sets", files=six, data={"name": "plain"}, headers=AUTH)
    halved = client.post("/api/sets", files=six, data={"name": "half", "exposure": "0.5"}, headers=AUTH)
    assert plain.status_code == halved.status_code == 201, halved.text
    probe = halved.json()["probe"]
    assert probe["exposure"] == 0.5 and any("0.5" in n["en"] and "露出" in n["ja"] for n in probe["notes"])
    assert np.allclose(coefficients_of(client, "half"), 0.5 * coefficients_of(client, "plain"))
    course = client.post(
        "/api/sets", files=six, data={"name": "as course", "exposure": "course=Grace Cathedral"}, headers=AUTH
    )
    assert course.status_code == 201, course.text
    l00 = coefficients_of(client, "as course")[0] @ [0.2126, 0.7152, 0.0722]
    assert l00 == pytest.approx(grace_cathedral()[0] @ [0.2126, 0.7152, 0.0722], rel=1e-9)
    turned = client.post("/api/sets", files=six, data={"name": "turned", "yaw": "90"}, headers=AUTH)
    assert turned.status_code == 201 and any("90°" in n["en"] for n in turned.json()["probe"]["notes"])
    assert not np.allclose(coefficients_of(client, "turned"), coefficients_of(client, "plain"))
    for field, value in (("exposure", "bright"), ("axes", "x,y"), ("exposure", "-2")):
        bad = client.post("/api/sets", files=six, data={field: value}, headers=AUTH)
        assert bad.status_code == 400 and bad.json()["error"]["message_ja"], (field, value)


def test_projections_beyond_the_gate_wait_their_turn_or_get_429(
    make_local_client: Callable[..., TestClient],
) -> None:
    client = make_local_client(map_projections=1, map_projections_waiting=1)
    probe = [("file", (name, data)) for name, data in face_files(8).items()]
    assert client.post("/api/sets", files=probe, data={"name": "first"}, headers=AUTH).status_code == 201
    gate = client.app.state.projection_gate  # type: ignore[attr-defined]
    assert client.portal is not None
    client.portal.call(gate.acquire)  # the one slot, held as by a long projection
    answers: list[httpx.Response] = []
    waiter = threading.Thread(
        target=lambda: answers.append(client.post("/api/sets", files=probe, data={"name": "w"}, headers=AUTH))
    )
    waiter.start()
    wait_until(lambda: gate.waiting == 1, what="the second projection waiting its turn")
    refused = client.post("/api/sets", files=probe, data={"name": "third"}, headers=AUTH)
    assert refused.status_code == 429 and refused.headers["retry-after"]
    assert refused.json()["error"]["code"] == "projections_busy" and refused.json()["error"]["message_ja"]
    assert not answers  # still waiting: nothing projected it while the slot was held
    # A map-sized upload is refused before its body is read: this one has no `file` field,
    # which the route would answer 422 had the body been parsed.
    unread = client.post("/api/sets", files={"other": ("big.hdr", bytes(3 << 20))}, headers=AUTH)
    assert unread.status_code == 429 and unread.json()["error"]["code"] == "projections_busy"
    student = client.post("/api/sets", files={"file": ("s.json", b"{not json")}, headers=AUTH)
    assert student.status_code == 400  # what is not a projection does not queue behind them
    client.portal.call(gate.release)
    waiter.join(timeout=300)
    assert [a.status_code for a in answers] == [201]
    assert (gate.running, gate.waiting, gate.admitted) == (0, 0, 0)
    big = client.post("/api/sets", files={"other": ("big.hdr", bytes(3 << 20))}, headers=AUTH)
    assert big.status_code == 422  # with room again, the same upload reaches the route
    names = [s["name"] for s in client.get("/api/sets", headers=AUTH).json()["sets"]]
    assert "w" in names and "third" not in names


@pytest.fixture(scope="module")
def probes() -> Path:
    if not (PROBE_DATA / "grace_probe.hdr").exists():
        pytest.skip("the real light probes are not beside the checkout (../shared/probes)")
    return PROBE_DATA


def test_real_probes_are_read_by_themselves_over_http(
    make_local_client: Callable[..., TestClient], probes: Path
) -> None:
    client = make_local_client()
    upload = {"file": ("grace_probe.hdr", (probes / "grace_probe.hdr").read_bytes())}
    grace = client.post("/api/sets", files=upload, headers=AUTH)
    assert grace.status_code == 201, grace.text
    said = grace.json()["probe"]
    assert said["layout"] == "angular" and said["width"] == 1000
    notes = " ".join(n["en"] for n in said["notes"])
    assert "--layout mirrorball" in notes and "caption" in notes
    cross = client.post(
        "/api/sets",
        files={"file": ("stpeters_cross.hdr", (probes / "stpeters_cross.hdr").read_bytes())},
        data={"exposure": "0.0999"},
        headers=AUTH,
    )
    assert cross.status_code == 201 and cross.json()["probe"]["layout"] == "vertical-cross"
    assert cross.json()["probe"]["exposure"] == 0.0999
    six = [("file", (p.name, p.read_bytes())) for p in sorted((probes / "pisa_faces").iterdir())]
    pisa = client.post("/api/sets", files=six, data={"name": "pisa"}, headers=AUTH)
    assert pisa.status_code == 201 and pisa.json()["probe"]["layout"] == "strip-6x1"
