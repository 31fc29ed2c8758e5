"""Lat-long maps: geometry, orientation against the coefficient frame, files, bad pixels."""

from __future__ import annotations

import math
import struct
from pathlib import Path

import numpy as np
import pytest

from grader.probes.mapfiles import read_envmap, write_envmap
from grader.sh.basis import sh_index
from grader.sh.envmap import (
    EnvMap,
    EnvMapError,
    NonFiniteMapError,
    column_longitudes,
    direction_to_pixel,
    inspect_pixels,
    pixel_directions,
    require_finite,
    row_solid_angles,
    sun_direction,
    sun_map,
)
from grader.sh.irradiance import direct_irradiance
from grader.sh.project import project


def test_solid_angles_cover_the_sphere() -> None:
    for h, w in [(1, 1), (7, 13), (256, 512), (2048, 4096)]:
        omega = row_solid_angles(h, w)
        assert math.isclose(float(omega.sum()) * w, 4 * math.pi, rel_tol=1e-14)
        assert np.all(omega > 0)
    # The pole row keeps full relative precision: 2π/W (1 - cos(π/H)) = 4π/W sin²(π/2H).
    h, w = 4096, 8192
    exact = 4 * math.pi / w * math.sin(math.pi / (2 * h)) ** 2
    assert math.isclose(float(row_solid_angles(h, w)[0]), exact, rel_tol=1e-14)


def test_orientation_rows_and_columns() -> None:
    h, w = 64, 128
    d = pixel_directions(h, w)
    assert np.allclose(np.linalg.norm(d, axis=-1), 1.0, atol=1e-15)
    assert np.all(d[0, :, 1] > math.cos(math.pi / h))  # the top row looks up, +y
    assert np.all(d[-1, :, 1] < -math.cos(math.pi / h))  # the bottom row down
    equator = h // 2  # row h/2 starts at the horizon; its centre is half a row below
    half_row = math.pi / (2 * h)
    # Centre column → +z, three quarters → +x, a quarter → -x, edges → -z.
    lam = column_longitudes(w)
    for col, axis in [(w // 2, (0, 0, 1)), (3 * w // 4, (1, 0, 0)), (w // 4, (-1, 0, 0))]:
        # Column centres sit half a column past the exact axis longitude.
        assert abs(lam[col] - math.atan2(axis[0], axis[2])) <= math.pi / w + 1e-15
        assert np.dot(d[equator, col], axis) > math.cos(half_row + math.pi / w) - 1e-12
    assert d[equator, 0, 2] < -0.99 and d[equator, -1, 2] < -0.99


def test_direction_to_pixel_inverts_pixel_directions() -> None:
    h, w = 32, 64
    rows, cols = direction_to_pixel(pixel_directions(h, w), h, w)
    assert np.array_equal(rows, np.repeat(np.arange(h)[:, None], w, axis=1))
    assert np.array_equal(cols, np.repeat(np.arange(w)[None, :], h, axis=0))


@pytest.mark.parametrize(
    ("theta", "phi", "axis", "index"),
    [
        (0.0, 0.0, 1, sh_index(1, -1)),  # top of the map → +y normals, L1-1
        (math.pi / 2, 0.0, 2, sh_index(1, 0)),  # centre column on the horizon → +z, L10
        (math.pi / 2, math.pi / 2, 0, sh_index(1, 1)),  # three quarters → +x, L11
    ],
)
def test_sun_lights_the_axis_of_its_map_position(theta: float, phi: float, axis: int, index: int) -> None:
    """A sun of power P at a map position has L1m = P·0.488603 on exactly one axis."""
    env = sun_map(sun_direction(theta, phi), 0.05, 1.0, 128)
    c = project(env, 1)[:, 0]
    band1 = c[1:4]
    y1 = math.sqrt(3 / (4 * math.pi))
    assert c[index] == pytest.approx(y1, rel=2e-3)  # disc of 0.05 rad: cos ≥ 0.9987
    assert np.all(np.abs(np.delete(band1, index - 1)) < 1e-3 * y1)
    normal = np.zeros((2, 3))
    normal[0, axis], normal[1, axis] = 1.0, -1.0
    e = direct_irradiance(env, normal)[:, 0]
    assert e[0] == pytest.approx(1.0, abs=2e-3)  # mean cos over the disc ≥ cos 0.05
    assert e[1] == 0.0


def test_mirrored_flips_x() -> None:
    env = sun_map(sun_direction(math.pi / 2, math.pi / 2), 0.05, 1.0, 64)  # +x
    c = project(env.mirrored(), 1)[:, 0]
    assert c[sh_index(1, 1)] < -0.48  # now at -x


def _write_flat_rgbe(path: Path, pixels: np.ndarray) -> None:
    """A minimal uncompressed Radiance file, written here only to test the reader."""
    h, w, _ = pixels.shape
    body = bytearray()
    for r, g, b in pixels.reshape(-1, 3):
        v = max(r, g, b)
        if v < 1e-32:
            body += bytes(4)
            continue
        mantissa, exponent = math.frexp(v)
        scale = mantissa * 256.0 / v
        body += struct.pack("4B", int(r * scale), int(g * scale), int(b * scale), exponent + 128)
    header = f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n".encode()
    path.write_bytes(header + bytes(body))


def test_hdr_reader_keeps_rows_columns_and_channel_order(tmp_path: Path) -> None:
    pixels = np.full((4, 8, 3), 0.5, dtype=np.float32)
    pixels[0, 0] = (4.0, 0.25, 1.0)  # first stored pixel: top-left
    pixels[3, 7] = (0.125, 8.0, 0.0)
    path = tmp_path / "flat.hdr"
    _write_flat_rgbe(path, pixels)
    env = read_envmap(path)
    assert env.pixels.dtype == np.float32 and env.pixels.shape == (4, 8, 3)
    # These values are exact mantissas in RGBE; Radiance reads each at the middle of its
    # step, + half a step of the pixel's exponent (4 and 8 → steps 1/32 and 1/16).
    assert env.pixels[0, 0].tolist() == [4.0 + 1 / 64, 0.25 + 1 / 64, 1.0 + 1 / 64]
    assert env.pixels[3, 7].tolist() == [0.125 + 1 / 32, 8.0 + 1 / 32, 0.0 + 1 / 32]
    assert env.pixels[1, 1].tolist() == [0.5 + 1 / 512] * 3


def test_hdr_round_trip_through_the_library_writer(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    pixels = rng.uniform(0.01, 1e4, size=(16, 32, 3))
    path = tmp_path / "map.hdr"
    write_envmap(path, EnvMap(pixels))
    back = read_envmap(path)
    # RGBE keeps 8 mantissa bits of the largest channel: relative error < 2^-8 of it.
    bound = pixels.max(axis=2, keepdims=True) * 2.0**-7
    assert np.all(np.abs(back.pixels - pixels) <= bound)


def test_exr_reads_float_half_and_luminance(tmp_path: Path) -> None:
    import OpenEXR

    pixels = np.random.default_rng(1).uniform(0, 1e5, size=(8, 16, 3)).astype(np.float32)
    pixels[0, 0] = (1.0, 2.0, 3.0)
    path = tmp_path / "float.exr"
    write_envmap(path, EnvMap(pixels))
    env = read_envmap(path)
    assert np.array_equal(env.pixels, pixels)  # float32 and lossless ZIP: exact
    assert env.pixels[0, 0].tolist() == [1.0, 2.0, 3.0]

    header = {"compression": OpenEXR.NO_COMPRESSION, "type": OpenEXR.scanlineimage}
    small = pixels / 4.0  # half floats end at 65504
    half = {name: small[..., i].astype(np.float16) for i, name in enumerate("RGB")}
    half["R"][3, 4] = np.inf  # a stored infinity reads back, then is reported
    with OpenEXR.File(header, half) as f:
        f.write(str(tmp_path / "half.exr"))
    env = read_envmap(tmp_path / "half.exr")
    expected = small.astype(np.float16).astype(np.float32)
    expected[3, 4, 0] = np.inf
    assert np.array_equal(env.pixels, expected)
    with pytest.raises(NonFiniteMapError, match="row 3, column 4, channel 0"):
        project(env, 2)

    with OpenEXR.File(header, {"Y": pixels[..., 1].copy()}) as f:
        f.write(str(tmp_path / "gray.exr"))
    env = read_envmap(tmp_path / "gray.exr")
    assert np.array_equal(env.pixels[..., 0], pixels[..., 1])
    assert np.array_equal(env.pixels[..., 2], pixels[..., 1])


def test_unreadable_and_non_latlong_files_are_refused(tmp_path: Path) -> None:
    (tmp_path / "junk.hdr").write_bytes(b"not an image")
    with pytest.raises(EnvMapError):
        read_envmap(tmp_path / "junk.hdr")
    with pytest.raises(EnvMapError):
        read_envmap(tmp_path / "missing.exr")
    with pytest.raises(EnvMapError):
        read_envmap(tmp_path / "map.png")
    write_envmap(tmp_path / "square.exr", EnvMap(np.ones((8, 8, 3))))
    with pytest.raises(EnvMapError, match="square, but 100 % of the pixels outside its inscribed disc"):
        read_envmap(tmp_path / "square.exr")


def test_non_finite_pixels_are_reported() -> None:
    pixels = np.ones((8, 16, 3))
    pixels[2, 5, 1] = np.nan
    pixels[3, 0, 0] = np.inf
    pixels[7, 15, 2] = -np.inf
    pixels[0, 0, 0] = -1.0
    report = inspect_pixels(pixels)
    assert (report.nan, report.posinf, report.neginf, report.negative) == (1, 1, 1, 2)
    assert report.first_nonfinite == (2, 5, 1)
    assert not report.finite
    assert "row 2, column 5, channel 1" in report.describe()
    with pytest.raises(NonFiniteMapError) as caught:
        require_finite(EnvMap(pixels, "bad"))
    assert caught.value.report == report
    assert inspect_pixels(np.ones((2, 4, 3))).finite


def test_map_shape_is_checked() -> None:
    with pytest.raises(EnvMapError):
        EnvMap(np.ones((4, 8)))
    with pytest.raises(EnvMapError):
        EnvMap(np.ones((4, 8, 3), dtype=np.int32))
