"""The service's animation, made from a grade's own pictures: no second run.

The course program shows each coefficient set for one second while the model turns;
a grade captures each set at its mid-second angle (`grader.scenes.frames.graded_frames`)
and draws the student's and the reference's picture of each from the captured
per-vertex values (`Engine.draw_pending`).  Played one second each, those frames are the
course program's animation sampled once a set, exactly as graded: putting them side by
side costs two PNG decodes and one WebP frame each, and never compiles or runs the
student's program again.  (`Engine.preview`, five frames a second, stays for the CLI,
which runs the program for it.)
"""

from __future__ import annotations

import io
from collections.abc import Callable, Sequence

import numpy as np
from PIL import Image

from grader.output.images import encode_animation
from grader.report import FrameResult, picture_name

SET_SECONDS = 1.0  # the course program shows each set for one second


def preview_frames(frames: Sequence[FrameResult]) -> list[int]:
    """The frames the animation shows, in the order the sets are cycled: each shown set
    at the first angle it was graded at (its mid-second one); hidden sets never."""
    seen: set[int] = set()
    chosen: list[int] = []
    for k, frame in enumerate(frames):
        if frame.hidden or frame.set_index in seen:
            continue
        seen.add(frame.set_index)
        chosen.append(k)
    return chosen


def _pixels(png: bytes) -> np.ndarray:
    with Image.open(io.BytesIO(png)) as image:
        return np.asarray(image.convert("RGB"))


def preview_from_pictures(
    frames: Sequence[FrameResult], picture: Callable[[str], bytes | None]
) -> tuple[bytes, str] | None:
    """Yours beside the reference for each animation frame, one set a second, from the
    grade's stored pictures (`picture(name)` gives a PNG or None); None when a grade
    has no such frame or a picture is missing."""
    shown: list[np.ndarray] = []
    for k in preview_frames(frames):
        own, reference = picture(picture_name("student", k)), picture(picture_name("reference", k))
        if own is None or reference is None:
            return None
        shown.append(np.hstack([_pixels(own), _pixels(reference)]))
    if not shown:
        return None
    return encode_animation(shown, round(1000 * SET_SECONDS))
