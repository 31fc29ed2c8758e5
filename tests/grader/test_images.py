from __future__ import annotations

import io

import numpy as np
from PIL import Image

from grader.output.images import difference_map, encode_png, heat_colours, to_display


def test_png_round_trip_is_lossless() -> None:
    pixels = np.random.default_rng(1).integers(0, 256, size=(37, 53, 3), dtype=np.uint8)
    decoded = np.asarray(Image.open(io.BytesIO(encode_png(pixels))).convert("RGB"))
    assert np.array_equal(decoded, pixels)


def test_display_clamps_like_the_window() -> None:
    image = np.array([[[-0.5, 0.5, 2.0], [np.nan, 1.0, 0.0]]], dtype=np.float32)
    assert to_display(image).tolist() == [[[0, 128, 255], [255, 255, 0]]]


def test_heat_map_is_monotonic_and_has_a_legend() -> None:
    errors = np.logspace(-5, 1, 50)
    brightness = heat_colours(errors).astype(int).sum(axis=1)
    assert (np.diff(brightness) >= 0).all() and brightness[0] < brightness[-1]
    picture = difference_map(np.zeros((40, 200), dtype=np.float32), 1e-3)
    assert picture.shape[0] > 40 and picture.shape[1] == 200
