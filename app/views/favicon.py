"""/favicon.ico, drawn once with Pillow from the same mark as static/favicon.svg: a shaded
disc (the irradiance on a sphere) on the header's dark blue."""

from __future__ import annotations

import io
from functools import lru_cache

import numpy as np
from PIL import Image


@lru_cache(maxsize=1)
def favicon_ico() -> bytes:
    size = 64
    y, x = (np.mgrid[0:size, 0:size] + 0.5) / size * 2.0 - 1.0
    inside = x * x + y * y <= 0.8**2
    z = np.sqrt(np.clip(0.8**2 - x * x - y * y, 0.0, None)) / 0.8
    light = np.clip(0.35 + 0.65 * (-0.5 * x / 0.8 - 0.6 * y / 0.8 + 0.62 * z), 0.0, 1.0)
    pixels = np.zeros((size, size, 4), dtype=np.uint8)
    pixels[...] = (31, 45, 61, 255)
    disc = np.stack([255 * light, 200 * light + 30, 90 * light + 40], axis=-1)
    pixels[inside, :3] = disc[inside].astype(np.uint8)
    buffer = io.BytesIO()
    Image.fromarray(pixels, "RGBA").save(buffer, format="ICO", sizes=[(16, 16), (32, 32), (48, 48)])
    return buffer.getvalue()
