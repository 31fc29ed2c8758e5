"""Read an uploaded zip without trusting it.

Every limit is checked while reading: the number of entries, and the bytes actually
decompressed (counted as they come out, never taken from the headers, which a zip
bomb lies in).  Absolute paths, `..`, drive letters and symbolic links are refused.
"""

from __future__ import annotations

import bz2  # noqa: F401  (its OSError/EOFError are what a damaged BZIP2 member raises)
import io
import lzma
import stat
import struct
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import PurePosixPath

from grader import Text

_CHUNK = 64 * 1024

# What zipfile and its decompressors raise on damaged input, by failure mode: a bad
# header or CRC (BadZipFile), a corrupt deflate stream (zlib.error), an encrypted member
# (RuntimeError), a corrupt LZMA stream (LZMAError), a corrupt or cut BZIP2/LZMA stream
# (OSError, EOFError), an unsupported method (NotImplementedError), a header whose
# fields do not parse (struct.error, ValueError).
_DAMAGE = (
    zipfile.BadZipFile,
    zlib.error,
    lzma.LZMAError,
    RuntimeError,
    OSError,
    EOFError,
    NotImplementedError,
    struct.error,
    ValueError,
)


@dataclass(frozen=True)
class ArchiveLimits:
    max_members: int
    max_total_bytes: int
    max_file_bytes: int


@dataclass(frozen=True)
class ArchiveFile:
    path: str  # normalised, '/'-separated, relative
    data: bytes
    oversized: bool = False  # longer than max_file_bytes: kept truncated, graded as rejected


class ArchiveError(ValueError):
    def __init__(self, code: str, text: Text, member: str | None = None) -> None:
        super().__init__(text.en)
        self.code = code
        self.text = text
        self.member = member  # the entry at fault, when one is


def _damaged(name: str, exc: BaseException) -> ArchiveError:
    return ArchiveError(
        "bad_archive",
        Text(
            f"The zip entry {name!r} cannot be read: {_reason(exc)}. The other files were not graded either: "
            "download the zip again (from Moodle: 'Download all submissions') or zip the files again "
            "without a password.",
            f"zip の項目 {name!r} を読めません: {_reason(exc)}。ほかのファイルも採点していません。"
            "zip をもう一度ダウンロードするか（Moodle の「すべての提出をダウンロード」）、"
            "パスワードなしで zip し直してください。",
        ),
        member=name,
    )


def _reason(exc: BaseException) -> str:
    if isinstance(exc, RuntimeError) and "encrypted" in str(exc):
        return "it is encrypted (password-protected)"
    kind = {zlib.error: "corrupt deflate data", lzma.LZMAError: "corrupt LZMA data", EOFError: "cut short"}
    for cls, text in kind.items():
        if isinstance(exc, cls):
            return f"{text} ({exc})"
    return str(exc) or type(exc).__name__


def _decode_name(info: zipfile.ZipInfo) -> str:
    name = info.filename
    if not info.flag_bits & 0x800:  # not flagged UTF-8: Python decoded it as cp437
        raw = name.encode("cp437", errors="replace")
        for encoding in ("utf-8", "cp932"):
            try:
                return raw.decode(encoding)
            except UnicodeDecodeError:
                continue
    return name


def _safe_path(name: str) -> str:
    if "\x00" in name:
        raise ArchiveError(
            "bad_path",
            Text(
                f"A zip entry name contains a NUL byte: {name!r}.",
                f"zip の項目名に NUL 文字があります: {name!r}。",
            ),
            member=name,
        )
    cleaned = name.replace("\\", "/")
    parts = PurePosixPath(cleaned).parts
    if cleaned.startswith("/") or (parts and len(parts[0]) == 2 and parts[0][1] == ":"):
        raise ArchiveError(
            "path_traversal",
            Text(f"The zip has an absolute path: {name!r}.", f"zip に絶対パスがあります: {name!r}。"),
            member=name,
        )
    if any(part == ".." for part in parts):
        raise ArchiveError(
            "path_traversal",
            Text(
                f"The zip has a path leaving its folder: {name!r}.",
                f"zip にフォルダの外を指すパスがあります: {name!r}。",
            ),
            member=name,
        )
    return "/".join(p for p in parts if p not in ("", "."))


def read_zip(data: bytes, limits: ArchiveLimits, wanted: tuple[str, ...] | None = None) -> list[ArchiveFile]:
    """The files of a zip (those whose name ends with one of `wanted`, if given)."""
    try:
        archive = zipfile.ZipFile(io.BytesIO(data))
    except _DAMAGE as exc:
        raise ArchiveError(
            "bad_archive",
            Text(
                f"The upload is not a readable zip file ({exc}).",
                f"アップロードされたファイルは読める zip ではありません ({exc})。",
            ),
        ) from exc
    with archive:
        members = archive.infolist()
        if len(members) > limits.max_members:
            raise ArchiveError(
                "too_many_members",
                Text(
                    f"The zip has {len(members)} entries; at most {limits.max_members} are accepted.",
                    f"zip の項目が {len(members)} 個あります。"
                    f"受け付けるのは {limits.max_members} 個までです。",
                ),
            )
        total = 0
        files: list[ArchiveFile] = []
        for info in members:
            name = _decode_name(info)
            path = _safe_path(name)
            mode = info.external_attr >> 16
            if stat.S_ISLNK(mode):
                raise ArchiveError(
                    "link",
                    Text(
                        f"The zip contains a symbolic link: {name!r}.",
                        f"zip にシンボリックリンクがあります: {name!r}。",
                    ),
                    member=name,
                )
            if info.is_dir() or not path:
                continue
            if wanted is not None and not path.lower().endswith(wanted):
                continue
            chunks: list[bytes] = []
            kept = 0
            try:
                with archive.open(info) as member:
                    while True:
                        chunk = member.read(_CHUNK)
                        if not chunk:
                            break
                        total += len(chunk)
                        if total > limits.max_total_bytes:
                            raise ArchiveError(
                                "too_large_uncompressed",
                                Text(
                                    f"The zip unpacks to more than {limits.max_total_bytes} bytes.",
                                    f"zip を展開すると {limits.max_total_bytes} バイトを超えます。",
                                ),
                            )
                        if kept <= limits.max_file_bytes:
                            chunks.append(chunk)
                            kept += len(chunk)
            except ArchiveError:
                raise
            except _DAMAGE as exc:
                raise _damaged(name, exc) from exc
            body = b"".join(chunks)
            oversized = len(body) > limits.max_file_bytes
            files.append(ArchiveFile(path, body[: limits.max_file_bytes + 1], oversized))
        return files
