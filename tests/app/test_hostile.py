"""Hostile uploads: zip bombs, traversal, links, too many members, oversize files."""

from __future__ import annotations

import io
import struct
import zipfile

import pytest
from fastapi.testclient import TestClient

from app.exports.archive import ArchiveError, ArchiveLimits, read_zip
from tests.utils.web import AUTH


def zip_of(*entries: tuple[str, bytes], compression: int = zipfile.ZIP_DEFLATED) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression) as z:
        for name, data in entries:
            z.writestr(name, data)
    return out.getvalue()


def post_zip(client: TestClient, data: bytes) -> tuple[int, str]:
    response = client.post("/api/batches", files={"archive": ("x.zip", data)}, headers=AUTH)
    code = response.json().get("error", {}).get("code", "") if response.status_code >= 400 else ""
    return response.status_code, code


def test_zip_bomb_is_refused_while_extracting(client: TestClient) -> None:
    bomb = zip_of(("bomb.vert", b"\0" * (16 * 1024 * 1024)))
    assert len(bomb) < 100_000  # small on the wire, 16 MiB inside; the test app allows 4 MiB
    assert post_zip(client, bomb) == (400, "too_large_uncompressed")


def test_zip_bomb_spread_over_many_members(client: TestClient) -> None:
    bomb = zip_of(*[(f"m{k}.vert", b"\0" * (60 * 1024)) for k in range(100)])
    assert post_zip(client, bomb) == (400, "too_large_uncompressed")


def _lie_about_size(data: bytes, claimed: int) -> bytes:
    """Rewrite the uncompressed size in the local header and the central directory."""
    raw = bytearray(data)
    local = raw.find(b"PK\x03\x04")
    struct.pack_into("<I", raw, local + 22, claimed)
    central = raw.find(b"PK\x01\x02")
    struct.pack_into("<I", raw, central + 24, claimed)
    return bytes(raw)


def test_headers_that_lie_about_the_size_are_not_trusted(client: TestClient) -> None:
    honest = zip_of(("liar.vert", b"\0" * (16 * 1024 * 1024)))
    lying = _lie_about_size(honest, 100)
    assert zipfile.ZipFile(io.BytesIO(lying)).infolist()[0].file_size == 100
    status, code = post_zip(client, lying)
    assert status == 400 and code in ("bad_archive", "too_large_uncompressed")
    limits = ArchiveLimits(max_members=10, max_total_bytes=1 << 20, max_file_bytes=1 << 16)
    with pytest.raises(ArchiveError):
        read_zip(lying, limits)


def test_path_traversal_is_refused(client: TestClient) -> None:
    assert post_zip(client, zip_of(("../evil.vert", b"x"))) == (400, "path_traversal")
    assert post_zip(client, zip_of(("a/../../evil.vert", b"x"))) == (400, "path_traversal")
    assert post_zip(client, zip_of(("/etc/evil.vert", b"x"))) == (400, "path_traversal")
    assert post_zip(client, zip_of(("..\\evil.vert", b"x"))) == (400, "path_traversal")


def test_symlink_member_is_refused(client: TestClient) -> None:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        info = zipfile.ZipInfo("link.vert")
        info.external_attr = (0o120777 << 16) | 0
        z.writestr(info, "/etc/passwd")
    assert post_zip(client, out.getvalue()) == (400, "link")


def test_too_many_members_is_refused(client: TestClient) -> None:
    many = zip_of(*[(f"f{k}.txt", b"") for k in range(301)], compression=zipfile.ZIP_STORED)
    assert post_zip(client, many) == (400, "too_many_members")


def test_not_a_zip_is_400(client: TestClient) -> None:
    assert post_zip(client, b"PK\x03\x04 this is not really a zip") == (400, "bad_archive")
    assert post_zip(client, zip_of(("readme.txt", b"no shaders"))) == (400, "empty_batch")


def test_oversized_archive_is_413(client: TestClient) -> None:
    big = zip_of(("big.vert", bytes(range(256)) * 12000), compression=zipfile.ZIP_STORED)
    assert len(big) > 2 * 1024 * 1024  # the test app's archive limit
    status, code = post_zip(client, big)
    assert (status, code) == (413, "too_large")


def test_oversized_member_is_graded_as_rejected_not_a_crash(client: TestClient) -> None:
    from tests.utils.web import wait_batch

    response = client.post(
        "/api/batches",
        files={"archive": ("x.zip", zip_of(("huge.vert", b"//" + b"a" * 100_000)))},
        headers=AUTH,
    )
    assert response.status_code == 202
    wait_batch(client, response.json()["id"])
    rows = client.get(f"/api/batches/{response.json()['id']}/results.json", headers=AUTH).json()["results"]
    assert rows[0]["status"] == "rejected" and rows[0]["passed"] is False
