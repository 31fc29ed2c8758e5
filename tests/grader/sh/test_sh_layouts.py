"""Light-probe layouts: conventions, exact solid angles, round trips, detection."""

from __future__ import annotations

import math

import numpy as np
import pytest

from grader.sh.basis import sh_index
from grader.sh.envmap import EnvMap, EnvMapError, sh_map
from grader.sh.layouts import LAYOUT_CHOICES, choose_layout, detect_layout, layout_pixels, resolve_layout
from grader.sh.project import project
from tests.utils.probes import (
    angular_probe,
    cross_probe,
    grace_cathedral,
    openexr_cube,
    openexr_latlong,
    strip_probe,
)

# Midpoint sampling of an order-2 radiance on these small maps errs by a few 1e-4.
ROUND_TRIP = 3e-3


def band_energy(coefficients: np.ndarray) -> np.ndarray:
    """Σ_m L_lm² per band l and channel: (3, 3)."""
    return np.array([np.sum(coefficients[l * l : (l + 1) ** 2] ** 2, axis=0) for l in range(3)])  # noqa: E741


@pytest.mark.parametrize(
    ("layout", "pixels"),
    [
        ("angular", lambda c: angular_probe(c, 96)),
        ("vertical-cross", lambda c: cross_probe(c, 24, vertical=True)),
        ("horizontal-cross", lambda c: cross_probe(c, 24, vertical=False)),
        ("strip-6x1", lambda c: strip_probe(c, 24, horizontal=True)),
        ("strip-1x6", lambda c: strip_probe(c, 24, horizontal=False)),
        ("openexr-latlong", lambda c: openexr_latlong(c, 49, 97)),
        ("openexr-cube", lambda c: openexr_cube(c, 24)),
        ("latlong", lambda c: sh_map(c, 48).pixels),
    ],
)
def test_grace_cathedral_comes_back_from_every_layout(layout: str, pixels) -> None:  # type: ignore[no-untyped-def]
    course = grace_cathedral()
    got = project(EnvMap(pixels(course), layout, {}, layout), 2)
    assert np.abs(got - course).max() < ROUND_TRIP
    assert np.allclose(band_energy(got), band_energy(course), rtol=ROUND_TRIP)


def test_solid_angles_add_up_to_the_sphere_and_match_brute_force() -> None:
    for layout, (h, w) in {
        "vertical-cross": (64, 48),
        "horizontal-cross": (48, 64),
        "strip-6x1": (8, 48),
        "openexr-cube": (48, 8),
        "openexr-latlong": (9, 17),
        "latlong": (8, 16),
    }.items():
        _, omega = layout_pixels(layout, h, w)
        assert omega.sum() == pytest.approx(4 * math.pi, rel=1e-13), layout
    size = 64
    _, omega = layout_pixels("angular", size, size)
    # Only the rim slivers of pixels centred outside the disc are missing: < 0.5/N² of 4π.
    assert 0 < 4 * math.pi - omega.sum() < 0.5 / size**2 * 4 * math.pi
    # One pixel, integrated by brute force: dω = π sin(πr)/r du dv.
    i, j, k = 10, 21, 1000
    u = -1 + 2 * (j + (np.arange(k) + 0.5) / k) / size
    v = 1 - 2 * (i + (np.arange(k) + 0.5) / k) / size
    r = np.hypot(*np.meshgrid(u, v))
    brute = np.mean(np.pi * np.sin(np.pi * r) / r) * (2 / size) ** 2
    assert omega[i, j] == pytest.approx(brute, rel=1e-6)
    # A cube-face pixel by brute force: dω = dA / (1 + x² + y²)^(3/2) on the face plane.
    s = 8
    _, omega = layout_pixels("strip-6x1", s, 6 * s)
    x = -1 + 2 * (3 + (np.arange(k) + 0.5) / k) / s
    y = -1 + 2 * (0 + (np.arange(k) + 0.5) / k) / s
    xx, yy = np.meshgrid(x, y)
    brute = np.mean((1 + xx * xx + yy * yy) ** -1.5) * (2 / s) ** 2
    assert omega[0, 3] == pytest.approx(brute, rel=1e-6)


def spot(pixels_shape: tuple[int, int], row: int, col: int) -> np.ndarray:
    out = np.zeros((*pixels_shape, 3))
    out[row, col] = 1.0
    return out


@pytest.mark.parametrize(
    ("layout", "shape", "where", "axis"),
    [
        # The angular map: centre +z, right +x, top +y, the rim −z.
        ("angular", (64, 64), (32, 48), (sh_index(1, 1), +1)),
        ("angular", (64, 64), (16, 32), (sh_index(1, -1), +1)),
        ("angular", (64, 64), (31, 31), (sh_index(1, 0), +1)),
        # The vertical cross: +X right of +Z, +Y above, −Z at the bottom.
        ("vertical-cross", (64, 48), (24, 40), (sh_index(1, 1), +1)),
        ("vertical-cross", (64, 48), (8, 24), (sh_index(1, -1), +1)),
        ("vertical-cross", (64, 48), (56, 24), (sh_index(1, 0), -1)),
        # −Z of the horizontal cross, right of +X; strips in GL order (+Y third).
        ("horizontal-cross", (48, 64), (24, 56), (sh_index(1, 0), -1)),
        ("strip-6x1", (8, 48), (4, 20), (sh_index(1, -1), +1)),
    ],
)
def test_a_bright_spot_lights_the_documented_axis(
    layout: str, shape: tuple[int, int], where: tuple[int, int], axis: tuple[int, int]
) -> None:
    got = project(EnvMap(spot(shape, *where), layout, {}, layout), 1)[:, 0]
    index, sign = axis
    assert sign * got[index] > 0
    assert abs(got[index]) == pytest.approx(np.abs(got[1:]).max())


def test_the_turned_minus_z_face_meets_minus_y() -> None:
    """The top row of the vertical cross's −Z tile looks down and back (−y, −z)."""
    got = project(EnvMap(spot((64, 48), 48, 24), "vertical-cross", {}, "vertical-cross"), 1)[:, 0]
    assert got[sh_index(1, -1)] < 0 and got[sh_index(1, 0)] < 0
    assert abs(got[sh_index(1, -1)]) == pytest.approx(abs(got[sh_index(1, 0)]), rel=0.2)


def test_layouts_are_detected_from_shape_and_content() -> None:
    course = grace_cathedral()
    assert detect_layout(angular_probe(course, 32)) == "angular"
    assert detect_layout(cross_probe(course, 8, vertical=True)) == "vertical-cross"
    assert detect_layout(cross_probe(course, 8, vertical=False)) == "horizontal-cross"
    assert detect_layout(strip_probe(course, 8, horizontal=True)) == "strip-6x1"
    assert detect_layout(strip_probe(course, 8, horizontal=False)) == "strip-1x6"
    assert detect_layout(sh_map(course, 16).pixels + 1.0) == "latlong"


def test_unknown_and_ambiguous_layouts_are_refused_with_the_list() -> None:
    names = ["latlong (2:1)", "angular (1:1", "cross (3:4", "strip (6:1"]
    with pytest.raises(EnvMapError) as unknown:
        detect_layout(np.ones((30, 50, 3)))
    assert all(n in str(unknown.value) for n in names)
    with pytest.raises(EnvMapError, match="outside its inscribed disc are lit"):
        detect_layout(np.ones((32, 32, 3)))  # square, lit corners: not a probe we can trust
    padded = np.zeros((32, 64, 3))
    padded[:, 16:48] = angular_probe(grace_cathedral(), 32, offset=0.2)
    layout, notes = choose_layout(padded, None)  # 2:1 is lat-long; the note says what it looks like
    assert layout == "latlong" and any("padded" in n.en and "--layout angular" in n.en for n in notes)
    lit_cross = np.ones((32, 24, 3))
    with pytest.raises(EnvMapError, match="empty tiles are not dark"):
        detect_layout(lit_cross)
    with pytest.raises(EnvMapError) as named:
        resolve_layout(np.ones((32, 32, 3)), "fisheye")
    assert all(n in str(named.value) for n in [*names, "mirrorball (1:1"])
    assert resolve_layout(np.ones((32, 32, 3)), "angular") == "angular"  # named: no guessing needed
    assert set(LAYOUT_CHOICES) == {"latlong", "angular", "mirrorball", "cross", "strip"}
    with pytest.raises(EnvMapError, match="2:1"):
        resolve_layout(np.ones((32, 32, 3)), "latlong")
