"""Hard numbers never break an answer: non-finite outputs become null, bad sets are refused.

Issue 11, item 1: a shader writing infinities made `?wait=true` answer 500 (JSON has no
spelling for inf), and an instructor set of 1e300 made every later upload fail.
"""

from __future__ import annotations

import io
import json
import math
import zipfile
from collections.abc import Callable
from typing import Any
from urllib.parse import quote

import pytest
from fastapi.testclient import TestClient

from tests.utils.web import AUTH, EXAMPLES

CORRECT = (EXAMPLES / "ggsample10.vert").read_text(encoding="utf-8")
# +inf in every channel of every vertex: the bit pattern of IEEE-754 infinity
INFINITE = CORRECT.replace("idiff = ", "idiff = vec3(intBitsToFloat(0x7f800000)) + ", 1)
NAN = CORRECT.replace("idiff = ", "idiff = vec3(intBitsToFloat(0x7fc00000)) + ", 1)


def _numbers(value: Any) -> list[Any]:
    if isinstance(value, dict):
        return [n for item in value.values() for n in _numbers(item)]
    if isinstance(value, list):
        return [n for item in value for n in _numbers(item)]
    return [value]


def _strict_json(text: str) -> Any:
    """json.loads that refuses NaN/Infinity, as a browser's JSON.parse does."""

    def refuse(token: str) -> None:
        raise AssertionError(f"non-standard JSON token {token}")

    return json.loads(text, parse_constant=refuse)


@pytest.mark.parametrize("source", [INFINITE, NAN], ids=["inf", "nan"])
def test_non_finite_output_is_a_graded_failure_with_nulls(client: TestClient, source: str) -> None:
    answer = client.post("/api/submissions?wait=true", files={"file": ("inf.vert", source.encode())})
    assert answer.status_code == 201, answer.text
    body = _strict_json(answer.text)
    assert body["status"] == "graded" and body["passed"] is False
    frames = [f for f in body["frames"] if not f["hidden"]]  # hidden ones say pass/fail only
    assert frames and all(f["non_finite"] > 0 for f in frames)  # says why the numbers are missing
    assert all(f["max_abs_error"] is None or math.isfinite(f["max_abs_error"]) for f in frames)
    assert None in _numbers(frames)
    assert any(d["code"] == "non_finite" for d in body["diagnoses"])

    again = client.get(f"/api/submissions/{body['id']}")
    assert again.status_code == 200 and _strict_json(again.text)["frames"] == body["frames"]
    gradescope = client.get(f"/api/submissions/{body['id']}/gradescope.json")
    assert gradescope.status_code == 200 and _strict_json(gradescope.text)["score"] < 100
    for url in list(body["links"]["images"].values())[:3]:
        image = client.get(url)
        assert image.status_code == 200 and image.content.startswith(b"\x89PNG")


def test_batch_results_with_a_non_finite_item_encode(client: TestClient) -> None:
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        z.writestr("inf.vert", INFINITE)
        z.writestr("ok.vert", CORRECT)
    created = client.post("/api/batches", files={"archive": ("b.zip", archive.getvalue())}, headers=AUTH)
    assert created.status_code == 202, created.text
    batch = created.json()["id"]
    from tests.utils.web import wait_batch

    wait_batch(client, batch)
    results = client.get(f"/api/batches/{batch}/results.json", headers=AUTH)
    assert results.status_code == 200
    rows = {r["file"]: r for r in _strict_json(results.text)["results"]}
    assert rows["inf.vert"]["passed"] is False and rows["ok.vert"]["passed"] is True
    assert client.get(f"/api/batches/{batch}/results.csv", headers=AUTH).status_code == 200


def _set_file(name: str, value: float) -> bytes:
    rows = [[0.5, 0.5, 0.5]] * 9
    rows[1] = [0.5, value, 0.5]
    return json.dumps({"sets": [{"name": name, "coefficients": rows}]}).encode()


def test_a_huge_coefficient_is_422_naming_the_set_and_entry(make_client: Callable[..., TestClient]) -> None:
    client = make_client()
    refused = client.post("/api/sets", files={"file": ("s.json", _set_file("bright", 1e300))}, headers=AUTH)
    assert refused.status_code == 422
    error = refused.json()["error"]
    assert error["code"] == "invalid_set"
    assert "'bright'" in error["message"] and "L1-1" in error["message"] and "green" in error["message"]
    assert "'bright'" in error["message_ja"] and "L1-1" in error["message_ja"]
    # the limit itself is allowed
    edge = client.post("/api/sets", files={"file": ("s.json", _set_file("edge", -1e4))}, headers=AUTH)
    assert edge.status_code == 201
    # (the queue backend's apps share one database: leave no set for other tests)
    assert client.delete("/api/sets/edge", headers=AUTH).status_code == 204
    # numbers JSON reads as non-finite: an overflow, and the NaN/Infinity Python's JSON accepts
    for token in (b"1e999", b"NaN", b"-Infinity", b'"1e999"'):
        spoilt = _set_file("probe", 1.0).replace(b"1.0", token)
        refused_token = client.post("/api/sets", files={"file": ("s.json", spoilt)}, headers=AUTH)
        assert refused_token.status_code == 422, (token, refused_token.text)
        error = refused_token.json()["error"]
        assert error["code"] == "invalid_set" and refused_token.json()["detail"] == {"set": "probe"}, token
        assert "'probe'" in error["message"] and "sh[1]" in error["message"] and "green" in error["message"]
        assert "sh[1]" in error["message_ja"] and "緑" in error["message_ja"]
    assert "probe" not in _instructor_names(client)


def _instructor_names(client: TestClient) -> set[str]:
    return {
        s["name"] for s in client.get("/api/sets", headers=AUTH).json()["sets"] if s["origin"] != "course"
    }


@pytest.mark.parametrize(
    "name",
    ["../../x", "a/b", "back\\slash", "..", "tab\there", "line\nbreak", "x" * 81, "   "],
    ids=["traversal", "slash", "backslash", "dotdot", "tab", "newline", "81-chars", "blank"],
)
def test_set_names_that_could_not_be_addressed_are_422(
    make_client: Callable[..., TestClient], name: str
) -> None:
    client = make_client()
    answer = client.post(
        "/api/sets", files={"file": ("s.json", _set_file("p", 1.0))}, data={"name": name}, headers=AUTH
    )
    assert answer.status_code == 422, answer.text
    assert answer.json()["error"]["code"] == "invalid_set" and answer.json()["error"]["message_ja"]
    assert name not in _instructor_names(client) and name.strip() not in _instructor_names(client)


def test_eighty_printable_characters_are_a_fine_name(make_client: Callable[..., TestClient]) -> None:
    client = make_client()
    name = "研究室の太陽 " + "x" * 73
    assert len(name) == 80
    answer = client.post(
        "/api/sets", files={"file": ("s.json", _set_file("p", 1.0))}, data={"name": name}, headers=AUTH
    )
    assert answer.status_code == 201 and answer.json() == {"added": [name]}
    assert client.delete(f"/api/sets/{quote(name)}", headers=AUTH).status_code == 204


def test_bad_sets_stored_before_the_rules_never_break_uploads(
    make_client: Callable[..., TestClient],
) -> None:
    client = make_client()
    repository = client.app.state.repository  # type: ignore[attr-defined]
    huge = tuple((0.5, 1e300, 0.5) for _ in range(9))
    repository.add_instructor_sets([("old huge", huge), ("../../x", ((0.5, 0.5, 0.5),) * 9)])

    answer = client.post("/api/submissions?wait=true", files={"file": ("a.vert", CORRECT.encode())})
    assert answer.status_code == 201, answer.text
    body = _strict_json(answer.text)
    assert body["passed"] is True
    assert not {"old huge", "../../x"} & {f["set"] for f in body["frames"]}

    listed = {s["name"]: s for s in client.get("/api/sets", headers=AUTH).json()["sets"]}
    assert "1e+300" in listed["old huge"]["ignored"]["message"]
    assert listed["../../x"]["ignored"]["message_ja"]
    # both can be removed, the one with slashes percent-encoded
    assert client.delete("/api/sets/old huge", headers=AUTH).status_code == 204
    assert client.delete("/api/sets/" + quote("../../x", safe=""), headers=AUTH).status_code == 204
    assert not {"old huge", "../../x"} & _instructor_names(client)
