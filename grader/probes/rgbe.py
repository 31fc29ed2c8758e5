"""Radiance RGBE/XYZE (.hdr, .pic) files, decoded the way Radiance decodes them.

Why a reader of our own: every kept library decodes RGBE differently from Radiance
(Pillow reads no .hdr, imageio only through OpenCV).  Radiance (colr_color) reads a
mantissa m with exponent e ≠ 0 as (m + ½)·2^(e−136), the middle of the step that the
encoder's truncation put the value in; OpenCV's decoder returns m·2^(e−136), the bottom
of the step, so every value is low by half a step: 0.2–0.4 % for the brightest channel
of each pixel and up to 100 % for dim channels next to a bright one (measured: Grace
Cathedral as an OpenCV-written .hdr, 64 × 128, + 0.2, projects to an L00 0.31–0.42 %
below the float map's with OpenCV's decoder and within 0.005 % with this one;
tests/grader/probes/test_probe_formats.py).  OpenCV 5.1 also refuses +Y (bottom-up) and
column-major headers and XYZE files, and ignores EXPOSURE (checked by hand).

What is read: the "#?" header (FORMAT, EXPOSURE and COLORCORR, each cumulative, the
values are divided by their product as Radiance's header spec says), any of the eight
resolution strings (−Y/+Y and −X/+X, row- or column-major), flat and new-style
run-length scanlines (mixed too).  Old-style run-length pixels (1, 1, 1, n) are refused
with a reason, and XYZE is converted to RGB with Radiance's standard primaries and
equal-energy white (the matrix of Radiance's color.h).  Values are float32 and exactly
Radiance's: (m + ½)·2^(e−136) has nine significant bits.

The writer writes flat scanlines (vectorised) with Radiance's encoder (setcolr: the
largest channel's mantissa in 128..255, each channel truncated); the tests and the
benchmarks use it for +Y headers and EXPOSURE, and OpenCV's writer for run-length files.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from grader.errors import EnvMapError

MAX_HEADER_BYTES = 1 << 16
_RESOLUTION_AXES = ("-Y", "+Y", "-X", "+X")


def _xyz_to_rgb_matrix() -> NDArray[np.float64]:
    """Radiance's XYZ→RGB for its standard primaries (CIE xy) and white E (1/3, 1/3)."""
    primaries = ((0.640, 0.330), (0.290, 0.600), (0.150, 0.060))
    columns = np.array([[x / y, 1.0, (1.0 - x - y) / y] for x, y in primaries]).T
    scale = np.linalg.solve(columns, np.ones(3))  # white X = Y = Z = 1
    result: NDArray[np.float64] = np.linalg.inv(columns * scale[None, :])
    return result


XYZ_TO_RGB = _xyz_to_rgb_matrix()


@dataclass
class _Header:
    format: str = "32-bit_rle_rgbe"
    exposure: float = 1.0
    colorcorr: NDArray[np.float64] = field(default_factory=lambda: np.ones(3))
    lines: list[str] = field(default_factory=list)


def _parse_header(data: bytes) -> tuple[_Header, int]:
    """The header's settings and the offset of the resolution string."""
    if not data.startswith(b"#?"):
        raise EnvMapError("not a Radiance file (it does not start with '#?')")
    end = data.find(b"\n\n", 0, MAX_HEADER_BYTES)
    if end < 0:
        raise EnvMapError(f"no end of the Radiance header in its first {MAX_HEADER_BYTES} bytes")
    header = _Header()
    for raw in data[:end].split(b"\n")[1:]:
        line = raw.decode("latin-1").strip()
        header.lines.append(line)
        key, _, value = line.partition("=")
        try:
            if key == "FORMAT":
                header.format = value.strip()
            elif key == "EXPOSURE":
                header.exposure *= float(value)
            elif key == "COLORCORR":
                header.colorcorr = header.colorcorr * np.array([float(v) for v in value.split()[:3]])
        except ValueError as exc:
            raise EnvMapError(f"unreadable header line {line!r}") from exc
    if header.format not in ("32-bit_rle_rgbe", "32-bit_rle_xyze"):
        raise EnvMapError(f"FORMAT={header.format} is neither 32-bit_rle_rgbe nor 32-bit_rle_xyze")
    factors = [header.exposure, *header.colorcorr]
    if not all(math.isfinite(f) and f > 0 for f in factors):
        raise EnvMapError(f"EXPOSURE/COLORCORR must be positive numbers, got {factors}")
    return header, end + 2


def _parse_resolution(data: bytes, offset: int) -> tuple[list[str], int, int, int]:
    """([major axis, minor axis], scanlines, scanline length, data offset)."""
    end = data.find(b"\n", offset, offset + 64)
    parts = data[offset:end].decode("latin-1").split() if end > 0 else []
    axes = parts[0::2]
    if (
        len(parts) != 4
        or not all(a in _RESOLUTION_AXES for a in axes)
        or {a[1] for a in axes} != {"X", "Y"}
        or not all(p.isdigit() and int(p) > 0 for p in parts[1::2])
    ):
        raise EnvMapError(
            f"bad resolution string {data[offset : offset + 32]!r} (want e.g. '-Y 512 +X 1024')"
        )
    return axes, int(parts[1]), int(parts[3]), end + 1


def _is_rle_start(data: bytes, p: int, length: int) -> bool:
    return (
        8 <= length <= 0x7FFF
        and p + 4 <= len(data)
        and data[p] == 2
        and data[p + 1] == 2
        and data[p + 2] < 128
        and (data[p + 2] << 8 | data[p + 3]) == length
    )


_REPEATS = [memoryview(bytes([value]) * 128) for value in range(256)]


def _rle_scanline(data: bytes, p: int, length: int, out: bytearray, o: int, index: int) -> int:
    """Decode one new-style run-length scanline (4 planes) into out[o:]; the next offset.

    The inner loop is the hot path of reading a big .hdr (one pass per run, about 1 µs),
    so it checks nothing per run: a run that overruns its plane or data that end early
    show up as a wrong position once the plane is done.
    """
    p += 4
    size = len(data)
    for plane in range(4):
        k, end = o + plane * length, o + (plane + 1) * length
        try:
            while k < end:
                count = data[p]
                if count > 128:
                    count -= 128
                    out[k : k + count] = _REPEATS[data[p + 1]][:count]
                    p += 2
                elif count:
                    out[k : k + count] = data[p + 1 : p + 1 + count]
                    p += 1 + count
                else:
                    raise EnvMapError(f"scanline {index}: corrupt run-length data (a run of 0)")
                k += count
        except IndexError:
            p = size + 1
        if p > size:
            raise EnvMapError(f"scanline {index}: the file ends inside its run-length data")
        if k != end:
            raise EnvMapError(f"scanline {index}: a run overruns the scanline")
    return p


def _flat_scanline(data: bytes, p: int, length: int, out: bytearray, o: int, index: int) -> int:
    chunk = np.frombuffer(data, np.uint8, 4 * length, p) if p + 4 * length <= len(data) else None
    if chunk is None:
        raise EnvMapError(f"scanline {index}: the file ends inside its pixels")
    pixels = chunk.reshape(length, 4)
    if np.any((pixels[:, 0] == 1) & (pixels[:, 1] == 1) & (pixels[:, 2] == 1)):
        raise EnvMapError(f"scanline {index}: old-style run-length pixels (1, 1, 1, n) are not supported")
    out[o : o + 4 * length] = pixels.T.tobytes()
    return p + 4 * length


def _decode_planes(data: bytes, p: int, count: int, length: int) -> NDArray[np.uint8]:
    """All scanlines as (count, 4, length) bytes: planes R, G, B (or X, Y, Z) and E."""
    # The fewest bytes any scanline can take: a run-length one is 4 header bytes and, per
    # plane, 2 bytes per run of at most 127.  A header claiming more pixels than that is
    # refused before anything is allocated for them.
    smallest = 4 + 8 * -(-length // 127) if 8 <= length <= 0x7FFF else 4 * length
    if count * min(smallest, 4 * length) > len(data) - p:
        raise EnvMapError(
            f"the header claims {length}x{count} pixels, more than the file's {len(data) - p} "
            "bytes of pixel data can hold: it is truncated or not what it says"
        )
    if not _is_rle_start(data, p, length) and len(data) - p >= 4 * count * length:
        flat = np.frombuffer(data, np.uint8, 4 * count * length, p).reshape(count, length, 4)
        first = flat[:, 0].astype(np.int64)  # a scanline that Radiance would read as run-length
        rle_like = (first[:, 0] == 2) & (first[:, 1] == 2) & ((first[:, 2] << 8 | first[:, 3]) == length)
        old_runs = (flat[..., 0] == 1) & (flat[..., 1] == 1) & (flat[..., 2] == 1)
        if not rle_like.any() and not old_runs.any():
            return np.ascontiguousarray(flat.transpose(0, 2, 1))
    out = bytearray(4 * count * length)
    for index in range(count):
        o = 4 * length * index
        if _is_rle_start(data, p, length):
            p = _rle_scanline(data, p, length, out, o, index)
        else:
            p = _flat_scanline(data, p, length, out, o, index)
    if len(out) != 4 * count * length:  # a slice past the data's end shortened a plane
        raise EnvMapError("the file ends inside its run-length data")
    return np.frombuffer(out, np.uint8).reshape(count, 4, length)


def _to_float(planes: NDArray[np.uint8], header: _Header) -> NDArray[np.float32]:
    """(n, 4, L) bytes → (n, L, 3) float32, Radiance's (m + ½)·2^(e−136), corrections applied."""
    exponent = planes[:, 3].astype(np.int32)
    step = np.where(exponent > 0, np.ldexp(np.float32(1.0), exponent - 136), np.float32(0.0))
    values = (planes[:, :3].astype(np.float32) + np.float32(0.5)) * step[:, None, :].astype(np.float32)
    values = values.transpose(0, 2, 1)
    correction = (header.exposure * header.colorcorr).astype(np.float32)
    if np.any(correction != 1.0):
        values = np.divide(values, correction, dtype=np.float32)
    if header.format == "32-bit_rle_xyze":
        values = np.matmul(values, XYZ_TO_RGB.T.astype(np.float32), dtype=np.float32)
    return np.ascontiguousarray(values, dtype=np.float32)


def read_rgbe(path: Path) -> tuple[NDArray[np.float32], dict[str, str]]:
    """(H, W, 3) float32 radiance of a Radiance file, and what its header said."""
    data = path.read_bytes()
    try:
        header, offset = _parse_header(data)
        axes, count, length, p = _parse_resolution(data, offset)
        planes = _decode_planes(data, p, count, length)
    except EnvMapError as exc:
        raise EnvMapError(f"{path.name}: {exc}") from exc
    del data
    out = np.empty((count, length, 3), dtype=np.float32)
    step = max(1, (4 << 20) // max(1, 4 * length))
    for r0 in range(0, count, step):
        out[r0 : r0 + step] = _to_float(planes[r0 : r0 + step], header)
    del planes
    major, minor = axes
    image = out if major[1] == "Y" else out.transpose(1, 0, 2)
    y_axis, x_axis = (major, minor) if major[1] == "Y" else (minor, major)
    if y_axis == "+Y":
        image = image[::-1]
    if x_axis == "-X":
        image = image[:, ::-1]
    meta = {"format": header.format, "exposure": repr(header.exposure), "resolution": " ".join(axes)}
    return np.ascontiguousarray(image), meta


def encode_rgbe(pixels: NDArray[np.floating]) -> NDArray[np.uint8]:
    """(H, W, 3) → (H, W, 4) bytes with Radiance's setcolr (negative channels give 0)."""
    values = np.maximum(np.asarray(pixels, dtype=np.float64), 0.0)
    largest = values.max(axis=-1)
    _, exponent = np.frexp(largest)
    if np.any(exponent[largest > 1e-32] + 128 > 255):
        raise EnvMapError("a value is too large for RGBE (above 1.7e38)")
    scale = np.ldexp(256.0, -exponent)
    out = np.zeros((*values.shape[:-1], 4), dtype=np.uint8)
    lit = largest > 1e-32
    out[..., :3] = np.where(lit[..., None], np.floor(values * scale[..., None]), 0).astype(np.uint8)
    out[..., 3] = np.where(lit, np.clip(exponent + 128, 0, 255), 0).astype(np.uint8)
    return out


def write_rgbe(
    path: Path, pixels: NDArray[np.floating], *, bottom_up: bool = False, header_lines: tuple[str, ...] = ()
) -> None:
    """A flat (not run-length) Radiance file: '-Y H +X W', or '+Y' with rows bottom first."""
    encoded = encode_rgbe(pixels)
    height, width = encoded.shape[:2]
    lines = ["#?RADIANCE", *header_lines]
    if not any(line.startswith("FORMAT=") for line in header_lines):
        lines.append("FORMAT=32-bit_rle_rgbe")
    head = "\n".join(lines) + f"\n\n{'+' if bottom_up else '-'}Y {height} +X {width}\n"
    rows = encoded[::-1] if bottom_up else encoded
    path.write_bytes(head.encode("latin-1") + np.ascontiguousarray(rows).tobytes())
