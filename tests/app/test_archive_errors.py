"""Every way a zip can be damaged is a 400 `bad_archive` naming the entry, never a 500.

Issue 11, item 2: a corrupt deflate stream, an encrypted entry and a corrupt LZMA entry
escaped as zlib.error, RuntimeError and LZMAError.  Each zip here is built for real with
zipfile and then damaged byte by byte the way a broken download or a hostile tool would.
"""

from __future__ import annotations

import bz2
import io
import lzma
import struct
import zipfile
import zlib
from collections.abc import Callable

import pytest
from fastapi.testclient import TestClient

from app.exports.archive import ArchiveError, ArchiveLimits, read_zip
from tests.utils.web import AUTH, EXAMPLES

SOURCE = (EXAMPLES / "ggsample10.vert").read_bytes()
MEMBER = "Alice_1001_assignsubmission_file_/ggsample10.vert"
LIMITS = ArchiveLimits(max_members=100, max_total_bytes=4 << 20, max_file_bytes=64 << 10)


def _zip(compression: int) -> bytearray:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression) as z:
        z.writestr("Bob_1002_assignsubmission_file_/ggsample10.vert", SOURCE)  # a good one first
        z.writestr(MEMBER, SOURCE)
    return bytearray(out.getvalue())


def _info(data: bytearray) -> zipfile.ZipInfo:
    with zipfile.ZipFile(io.BytesIO(bytes(data))) as z:
        return z.getinfo(MEMBER)


def _data_offset(data: bytearray, info: zipfile.ZipInfo) -> int:
    name_length, extra_length = struct.unpack_from("<HH", data, info.header_offset + 26)
    return info.header_offset + 30 + name_length + extra_length


def _central_offset(data: bytearray) -> int:
    """Where the central directory entry of MEMBER starts."""
    at = data.index(b"PK\x01\x02")
    while True:
        name_length = struct.unpack_from("<H", data, at + 28)[0]
        if data[at + 46 : at + 46 + name_length] == MEMBER.encode():
            return at
        at = data.index(b"PK\x01\x02", at + 4)


def _garbage(compression: int, keep: int = 0) -> Callable[[], bytes]:
    """The entry's compressed bytes overwritten with 0xff, after the first `keep`."""

    def make() -> bytes:
        data = _zip(compression)
        info = _info(data)
        start = _data_offset(data, info) + keep
        size = info.compress_size - keep
        data[start : start + size] = b"\xff" * size
        return bytes(data)

    return make


def corrupt_deflate() -> bytes:
    return _garbage(zipfile.ZIP_DEFLATED)()


def corrupt_lzma() -> bytes:
    # zip's LZMA header (version, size of the properties) kept; the properties are garbage
    return _garbage(zipfile.ZIP_LZMA, keep=4)()


def corrupt_bzip2() -> bytes:
    return _garbage(zipfile.ZIP_BZIP2)()


def _flag(data: bytearray, bit: int) -> None:
    info = _info(data)
    for at, field in ((info.header_offset, 6), (_central_offset(data), 8)):
        (flags,) = struct.unpack_from("<H", data, at + field)
        struct.pack_into("<H", data, at + field, flags | bit)


def encrypted() -> bytes:
    data = _zip(zipfile.ZIP_DEFLATED)
    _flag(data, 0x1)  # "traditional PKWARE encryption": zipfile wants a password
    return bytes(data)


def _shorter(compression: int) -> bytes:
    """The entry's compressed stream cut in half (the sizes say so): it ends early."""
    data = _zip(compression)
    info = _info(data)
    half = info.compress_size // 2
    struct.pack_into("<I", data, info.header_offset + 18, half)
    struct.pack_into("<I", data, _central_offset(data) + 20, half)
    return bytes(data)


def cut_bzip2_stream() -> bytes:
    return _shorter(zipfile.ZIP_BZIP2)


def cut_lzma_stream() -> bytes:
    return _shorter(zipfile.ZIP_LZMA)


def bad_crc() -> bytes:
    data = _zip(zipfile.ZIP_DEFLATED)
    at = _central_offset(data) + 16
    (crc,) = struct.unpack_from("<I", data, at)
    struct.pack_into("<I", data, at, crc ^ 0xDEADBEEF)
    return bytes(data)


def unsupported_method() -> bytes:
    data = _zip(zipfile.ZIP_DEFLATED)
    info = _info(data)
    for at, field in ((info.header_offset, 8), (_central_offset(data), 10)):
        struct.pack_into("<H", data, at + field, 9)  # Deflate64: zipfile cannot decompress it
    return bytes(data)


def bad_local_header() -> bytes:
    data = _zip(zipfile.ZIP_DEFLATED)
    data[_info(data).header_offset : _info(data).header_offset + 4] = b"XXXX"
    return bytes(data)


def name_differs_from_header() -> bytes:
    data = _zip(zipfile.ZIP_STORED)
    info = _info(data)
    at = info.header_offset + 30 + len(MEMBER.encode()) - 6
    data[at : at + 1] = b"X"  # the local header's name no longer matches the directory's
    return bytes(data)


def patched_compressed_patch_flag() -> bytes:
    data = _zip(zipfile.ZIP_DEFLATED)
    _flag(data, 0x20)  # "compressed patched data": zipfile refuses it
    return bytes(data)


def truncated_data() -> bytes:
    """The entry's data runs past the end of the file: local header says more than there is."""
    data = _zip(zipfile.ZIP_STORED)
    info = _info(data)
    size = len(data) * 4
    struct.pack_into("<I", data, info.header_offset + 18, size)
    struct.pack_into("<I", data, info.header_offset + 22, size)
    struct.pack_into("<I", data, _central_offset(data) + 20, size)
    struct.pack_into("<I", data, _central_offset(data) + 24, size)
    return bytes(data)


# the failure mode, the damaged zip, what zipfile raises inside (the class of the mistake)
MEMBER_DAMAGE = [
    ("corrupt-deflate", corrupt_deflate, zlib.error),
    ("encrypted", encrypted, RuntimeError),
    ("corrupt-lzma", corrupt_lzma, lzma.LZMAError),
    ("corrupt-bzip2", corrupt_bzip2, OSError),
    ("cut-bzip2", cut_bzip2_stream, zipfile.BadZipFile),  # zipfile notices by the CRC
    ("cut-lzma", cut_lzma_stream, zipfile.BadZipFile),
    ("bad-crc", bad_crc, zipfile.BadZipFile),
    ("deflate64", unsupported_method, NotImplementedError),
    ("bad-local-header", bad_local_header, zipfile.BadZipFile),
    ("name-mismatch", name_differs_from_header, zipfile.BadZipFile),
    ("patched-data", patched_compressed_patch_flag, NotImplementedError),
    ("truncated-data", truncated_data, EOFError),
]


def _post(client: TestClient, data: bytes) -> tuple[int, dict[str, object]]:
    answer = client.post("/api/batches", files={"archive": ("moodle.zip", data)}, headers=AUTH)
    return answer.status_code, answer.json()


@pytest.mark.parametrize(
    ("make", "raised"), [(m, r) for _n, m, r in MEMBER_DAMAGE], ids=[n for n, *_ in MEMBER_DAMAGE]
)
def test_damaged_entry_is_400_bad_archive_naming_it(
    client: TestClient, make: Callable[[], bytes], raised: type[BaseException]
) -> None:
    data = make()
    with pytest.raises(ArchiveError) as caught:  # the library says which mode it met
        read_zip(data, LIMITS, (".vert",))
    assert isinstance(caught.value.__cause__, raised), repr(caught.value.__cause__)
    assert caught.value.member == MEMBER

    status, body = _post(client, data)
    assert status == 400, body
    error = body["error"]
    assert isinstance(error, dict) and error["code"] == "bad_archive"
    assert MEMBER in error["message"] and MEMBER in error["message_ja"]
    assert body["detail"] == {"member": MEMBER}


def test_encrypted_entry_says_it_is_encrypted(client: TestClient) -> None:
    _status, body = _post(client, encrypted())
    error = body["error"]
    assert isinstance(error, dict) and "encrypted" in error["message"] and "パスワード" in error["message_ja"]


@pytest.mark.parametrize(
    "data",
    [
        b"",
        b"PK\x05\x06" + b"\x00" * 10,  # an end record cut short
        bytes(_zip(zipfile.ZIP_DEFLATED))[:-30],  # the download stopped before the end
        bytes(_zip(zipfile.ZIP_DEFLATED))[: len(SOURCE) // 3],
        bz2.compress(SOURCE),  # another format altogether
    ],
    ids=["empty", "short-end-record", "cut-end", "cut-middle", "bzip2-file"],
)
def test_a_file_that_is_not_a_whole_zip_is_400_bad_archive(client: TestClient, data: bytes) -> None:
    status, body = _post(client, data)
    assert status == 400, body
    error = body["error"]
    assert isinstance(error, dict) and error["code"] == "bad_archive" and error["message_ja"]


def test_damage_in_a_file_that_is_not_graded_does_not_matter(client: TestClient) -> None:
    data = _zip(zipfile.ZIP_DEFLATED)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("s/ggsample10.vert", SOURCE)
        z.writestr("s/notes.txt", b"x" * 1000)
    data = bytearray(out.getvalue())
    with zipfile.ZipFile(io.BytesIO(bytes(data))) as z:
        notes = z.getinfo("s/notes.txt")
    start = _data_offset(data, notes)
    data[start : start + notes.compress_size] = b"\xff" * notes.compress_size
    answer = client.post("/api/batches", files={"archive": ("z.zip", bytes(data))}, headers=AUTH)
    assert answer.status_code == 202 and answer.json()["total"] == 1
