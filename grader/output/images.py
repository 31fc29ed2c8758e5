"""Pictures for people: the student's render, the reference, a difference heat map.

Colours are shown as the course program's window shows them: linear values clamped
to [0, 1], no sRGB conversion.  The heat map is logarithmic, so an error at the
constants' rounding (1e-6) and a real mistake (0.1) look clearly different.
"""

from __future__ import annotations

import io
import struct
import zlib
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

# Pillow loads with the first legend or animation, not with the engine: a verdict needs
# neither (the PNGs are encoded here), and it was 12 ms of `import grader.engine`.

HEAT_RANGE = (1e-4, 1.0)  # log10 span of the heat map's colours
# A perceptually ordered dark-to-bright ramp (black, purple, red, orange, pale yellow).
_RAMP = np.array(
    [[0, 0, 4], [80, 18, 123], [182, 54, 121], [251, 136, 97], [252, 253, 191]], dtype=np.float64
)


def channel_max(image: NDArray[np.float32]) -> NDArray[np.float32]:
    """The largest of the three channels per pixel (NaN wins), faster than max(axis=2)."""
    return np.maximum(np.maximum(image[..., 0], image[..., 1]), image[..., 2])


def to_display(image: NDArray[np.float32]) -> NDArray[np.uint8]:
    """Clamp to [0, 1] and quantize as an 8-bit window would; NaN shows as white.

    fmin and fmax pass the number over a NaN: NaN becomes 1, as +inf does, and -inf 0,
    in two passes where a clip then a NaN check took four."""
    shown = np.fmin(image, 1.0)
    np.fmax(shown, 0.0, out=shown)
    shown *= 255.0
    shown += 0.5
    return shown.astype(np.uint8)


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def encode_png(pixels: NDArray[np.uint8]) -> bytes:
    """An 8-bit RGB PNG, every row with the 'Sub' filter and fast deflate.

    Kept hand-written against Pillow for a measured reason: a grade writes 30 pictures,
    and `python benchmarks/bench_png.py` (interleaved A/B, 2 cores shared with other
    work, load average about 20) encodes one grade's in 496 ms this way, 790 ms with
    Pillow at compress_level=1 (and 3 % larger files), 2093 ms at Pillow's default;
    Pillow chooses its row filters adaptively, which costs more than it saves on renders
    (flat background, smooth shading).  Pillow still decodes these files in the tests.
    """
    height, width, channels = pixels.shape
    rows = np.empty((height, 1 + width * channels), dtype=np.uint8)
    rows[:, 0] = 1  # filter type 1: each byte minus the byte one pixel to its left
    body = rows[:, 1:].reshape(height, width, channels)
    body[:, 0] = pixels[:, 0]
    np.subtract(pixels[:, 1:], pixels[:, :-1], out=body[:, 1:])  # uint8 wraps modulo 256
    colour_type = {3: 2, 4: 6}[channels]
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + _png_chunk(b"IHDR", header)
        + _png_chunk(b"IDAT", zlib.compress(rows.tobytes(), 1))
        + _png_chunk(b"IEND", b"")
    )


def _ramp_table(steps: int = 256) -> NDArray[np.uint8]:
    t = np.linspace(0.0, len(_RAMP) - 1, steps)
    i = np.minimum(t.astype(np.int64), len(_RAMP) - 2)
    f = (t - i)[:, None]
    return np.rint(_RAMP[i] * (1 - f) + _RAMP[i + 1] * f).astype(np.uint8)


_TABLE = _ramp_table()


def heat_colours(values: NDArray[np.floating]) -> NDArray[np.uint8]:
    """Colours for errors on the log scale HEAT_RANGE, through a 256-entry table.  NaN
    and +inf take the top colour (fmin passes the number over a NaN)."""
    lo, hi = np.log10(HEAT_RANGE[0]), np.log10(HEAT_RANGE[1])
    clipped = np.fmin(values, HEAT_RANGE[1])
    np.fmax(clipped, HEAT_RANGE[0], out=clipped)
    np.log10(clipped, out=clipped)
    t = np.subtract(clipped, lo)  # float64, as the scale's end points are
    t *= (len(_TABLE) - 1) / (hi - lo)
    np.rint(t, out=t)
    return _TABLE[t.astype(np.intp)]


def difference_map(error: NDArray[np.float32], tolerance: float) -> NDArray[np.uint8]:
    """A per-pixel error (its largest channel) as a heat map with a legend strip below;
    a non-finite error shows in the top colour."""
    heat = heat_colours(error)
    return np.vstack([heat, _legend(heat.shape[1], tolerance)])


@lru_cache(maxsize=8)
def _legend(width: int, tolerance: float) -> NDArray[np.uint8]:
    from PIL import Image, ImageDraw, ImageFont

    height = 28
    strip = Image.new("RGB", (width, height), (255, 255, 255))
    margin = 18  # room for the end labels
    ramp_values = np.logspace(np.log10(HEAT_RANGE[0]), np.log10(HEAT_RANGE[1]), width - 2 * margin)
    ramp = heat_colours(ramp_values)[None, :, :].repeat(10, axis=0)
    strip.paste(Image.fromarray(ramp), (margin, 2))
    draw = ImageDraw.Draw(strip)
    font = ImageFont.load_default(size=10)
    lo, hi = np.log10(HEAT_RANGE[0]), np.log10(HEAT_RANGE[1])
    for exponent in range(int(lo), int(hi) + 1):
        x = margin + (exponent - lo) / (hi - lo) * (width - 2 * margin - 1)
        draw.line([(x, 12), (x, 15)], fill=(0, 0, 0))
        draw.text((x, 15), f"1e{exponent}", fill=(0, 0, 0), font=font, anchor="ma")
    x_tol = margin + (np.log10(tolerance) - lo) / (hi - lo) * (width - 2 * margin - 1)
    draw.line([(x_tol, 0), (x_tol, 13)], fill=(0, 160, 0), width=2)
    return np.asarray(strip)


def encode_animation(frames: list[NDArray[np.uint8]], frame_ms: int) -> tuple[bytes, str]:
    """An endlessly looping animation: animated WebP (small, smooth gradients)."""
    from PIL import Image

    images = [Image.fromarray(f) for f in frames]
    buffer = io.BytesIO()
    images[0].save(
        buffer,
        format="WEBP",
        save_all=True,
        append_images=images[1:],
        duration=frame_ms,
        loop=0,
        quality=80,
        method=0,
    )
    return buffer.getvalue(), "image/webp"
