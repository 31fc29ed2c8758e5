"""Pictures at the size the page shows them: WebP, resized from the stored PNG.

A graded page shows 30 thumbnails; sent as the 320 × 240 PNGs they were ~25 KB each.
Resized to the width a card shows (120 px, 240 px for a 2× screen) and encoded as
WebP they are a few KB.  The difference map's legend strip is cut off (the page has a
captioned legend of its own)."""

from __future__ import annotations

import io

from PIL import Image

SIZES = (120, 240, 320, 640)


def snap_size(size: int | None) -> int:
    """The smallest kept size at least as wide as asked (so the cache stays small)."""
    if size is None:
        return SIZES[-1]
    return next((s for s in SIZES if s >= size), SIZES[-1])


def resized_webp(png: bytes, width: int, crop_height: int | None = None) -> bytes:
    with Image.open(io.BytesIO(png)) as image:
        picture = image.convert("RGB")
    if crop_height is not None and picture.height > crop_height:
        picture = picture.crop((0, 0, picture.width, crop_height))
    if width != picture.width:
        height = max(1, round(picture.height * width / picture.width))
        resample = Image.Resampling.LANCZOS if width < picture.width else Image.Resampling.NEAREST
        picture = picture.resize((width, height), resample)
    buffer = io.BytesIO()
    picture.save(buffer, format="WEBP", quality=82, method=4)
    return buffer.getvalue()
