"""Probe files: Radiance-exact RGBE, ±Y headers, EXPOSURE, XYZE, PFM, tagged EXR."""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from grader.commands.project_env import main
from grader.probes.mapfiles import read_envmap, write_envmap
from grader.probes.rgbe import XYZ_TO_RGB, encode_rgbe, read_rgbe, write_rgbe
from grader.sh.envmap import EnvMap, EnvMapError, sh_map
from grader.sh.project import project
from tests.utils.probes import (
    angular_probe,
    cross_probe,
    grace_cathedral,
    openexr_cube,
    openexr_latlong,
    strip_probe,
    with_offset,
)

OFFSET = 0.2  # Grace Cathedral's order-2 radiance dips to -0.163; RGBE stores no negatives
ROUND_TRIP = 3e-3


def radiance_value(m: int, e: int) -> float:
    """Radiance's colr_color: (m + ½)·2^(e−136) for e ≠ 0."""
    return (m + 0.5) * 2.0 ** (e - 136) if e else 0.0


def rle_plane(values: list[int]) -> bytes:
    """A new-style run-length plane written by hand: runs of ≥ 3 as (128 + n, v), the rest
    as literal blocks (n, v1 .. vn), the way Radiance's fwritecolrs does it."""
    out, k = bytearray(), 0
    while k < len(values):
        run = 1
        while k + run < len(values) and values[k + run] == values[k] and run < 127:
            run += 1
        if run >= 3:
            out += bytes([128 + run, values[k]])
            k += run
            continue
        start = k
        while k < len(values) and k - start < 128:
            if k + 2 < len(values) and values[k] == values[k + 1] == values[k + 2]:
                break
            k += 1
        out += bytes([k - start, *values[start:k]])
    return bytes(out)


def test_rgbe_is_decoded_the_radiance_way_with_known_values(tmp_path: Path) -> None:
    width = 10
    rng = np.random.default_rng(3)
    rgbe = rng.integers(0, 256, size=(3, width, 4))
    rgbe[..., 3] = rng.integers(120, 140, size=(3, width))
    rgbe[0, 2:7] = (200, 100, 50, 130)  # a run in every plane
    rgbe[1, 4] = (0, 0, 0, 0)  # e = 0 is zero
    body = bytearray()
    for row in rgbe:
        body += bytes([2, 2, width >> 8, width & 255])
        for plane in range(4):
            body += rle_plane([int(v) for v in row[:, plane]])
    path = tmp_path / "known.hdr"
    path.write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 3 +X 10\n" + bytes(body))
    expected = np.array([[[radiance_value(p[c], p[3]) for c in range(3)] for p in row] for row in rgbe])
    pixels, _ = read_rgbe(path)  # 10x3 is no probe's shape: the decoder alone
    assert np.array_equal(pixels, expected.astype(np.float32))
    # The same bytes flat (not run-length) read the same.
    flat = tmp_path / "flat.hdr"
    flat.write_bytes(b"#?RADIANCE\n\n-Y 3 +X 10\n" + rgbe.astype(np.uint8).tobytes())
    assert np.array_equal(read_rgbe(flat)[0], pixels)
    # OpenCV reads the bottom of each step: exactly half a step lower wherever e ≠ 0.
    opencv = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)[..., ::-1]
    half_step = np.where(rgbe[..., 3:] > 0, 0.5 * 2.0 ** (rgbe[..., 3:] - 136.0), 0.0)
    assert np.array_equal(pixels - opencv, np.broadcast_to(half_step, opencv.shape).astype(np.float32))


def test_rgbe_l00_matches_the_float_map_and_opencv_reads_it_low(tmp_path: Path) -> None:
    course = grace_cathedral()
    floats = sh_map(course, 64).pixels + OFFSET
    path = tmp_path / "grace.hdr"
    write_envmap(path, EnvMap(floats))  # OpenCV's writer: run-length, Radiance's encoding
    ours = project(read_envmap(path), 2)[0]
    original = project(EnvMap(floats), 2)[0]
    assert np.all(np.abs(ours / original - 1) < 1e-3)
    opencv = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)[..., ::-1].astype(np.float64)
    low = project(EnvMap(opencv), 2)[0] / original - 1
    assert np.all(low < -1e-3)  # the reason rgbe.py exists: OpenCV is ~0.3 % low


def test_bottom_up_exposure_and_column_major_headers(tmp_path: Path) -> None:
    pixels = np.random.default_rng(4).uniform(0.1, 10, size=(6, 12, 3))
    pixels[0] = 50.0  # a bright top row
    write_rgbe(tmp_path / "down.hdr", pixels)
    write_rgbe(tmp_path / "up.hdr", pixels, bottom_up=True, header_lines=("EXPOSURE=2", "EXPOSURE=1.5"))
    down = read_envmap(tmp_path / "down.hdr").pixels
    up = read_envmap(tmp_path / "up.hdr")
    assert up.pixels[0].min() > 10  # the top row (50 / 3) stays on top
    assert np.allclose(up.pixels * 3.0, down, rtol=1e-6)  # stored values were multiplied by 2 × 1.5
    assert up.meta["resolution"] == "+Y +X"
    # Column-major, right to left: '+X 12 -Y 6' stores columns, leftmost first, top down.
    encoded = encode_rgbe(pixels)
    columns = np.ascontiguousarray(encoded.transpose(1, 0, 2))
    (tmp_path / "cols.hdr").write_bytes(b"#?RADIANCE\n\n+X 12 -Y 6\n" + columns.tobytes())
    assert np.array_equal(read_envmap(tmp_path / "cols.hdr").pixels, down)
    mirrored = np.ascontiguousarray(encoded[:, ::-1])
    (tmp_path / "rtl.hdr").write_bytes(b"#?RADIANCE\n\n-Y 6 -X 12\n" + mirrored.tobytes())
    assert np.array_equal(read_envmap(tmp_path / "rtl.hdr").pixels, down)


def test_xyze_is_converted_with_radiance_primaries(tmp_path: Path) -> None:
    # Equal-energy white X = Y = Z is RGB white; the red primary (x, y) = (0.64, 0.33) is pure red.
    red_xyz = np.array([0.64 / 0.33, 1.0, (1 - 0.64 - 0.33) / 0.33])
    xyz = np.zeros((4, 8, 3))
    xyz[..., :] = 1.0
    xyz[0, 0] = red_xyz
    write_rgbe(tmp_path / "xyz.hdr", xyz, header_lines=("FORMAT=32-bit_rle_xyze",))
    rgb = read_envmap(tmp_path / "xyz.hdr").pixels
    assert np.allclose(rgb[1, 1], 1.0, rtol=4e-3)
    assert rgb[0, 0, 0] > 1 and np.allclose(rgb[0, 0, 1:], 0, atol=0.03)
    assert np.allclose(XYZ_TO_RGB @ np.ones(3), 1.0)


def test_broken_radiance_files_get_reasons(tmp_path: Path) -> None:
    cases = {
        b"P6\n": "not a Radiance file",
        b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Z 4 +X 8\n": "bad resolution string",
        b"#?RADIANCE\nFORMAT=48-bit_rgb\n\n-Y 4 +X 8\n": "FORMAT=48-bit_rgb",
        b"#?RADIANCE\n\n-Y 1 +X 8\n"
        + bytes([2, 2, 0, 8, 8, *range(8), 8, 1, 2]): "ends inside its run-length",
        b"#?RADIANCE\n\n-Y 1 +X 8\n" + bytes([2, 2, 0, 8, 140, 1, *bytes(6)]): "overruns the scanline",
        b"#?RADIANCE\n\n-Y 1 +X 2\n" + bytes([1, 1, 1, 5, 9, 9, 9, 9]): "old-style run-length",
        b"#?RADIANCE\n\n-Y 4 +X 8\n" + bytes([9] * 60): "ends inside its pixels",
        b"#?RADIANCE\n\n-Y 30000 +X 30000\n" + bytes([2, 2, 117, 48]) + bytes(64): "claims 30000x30000",
    }
    for index, (data, reason) in enumerate(cases.items()):
        path = tmp_path / f"bad{index}.hdr"
        path.write_bytes(data)
        with pytest.raises(EnvMapError, match=reason):
            read_envmap(path)


def write_pfm(path: Path, pixels: np.ndarray, little: bool) -> None:
    """PFM by hand: 'PF' colour or 'Pf' grey, negative scale = little-endian, rows bottom first."""
    grey = pixels.ndim == 2
    height, width = pixels.shape[:2]
    head = f"{'Pf' if grey else 'PF'}\n{width} {height}\n{'-1.0' if little else '1.0'}\n".encode()
    path.write_bytes(head + pixels[::-1].astype("<f4" if little else ">f4").tobytes())


def test_pfm_colour_and_grey_in_both_byte_orders(tmp_path: Path) -> None:
    colour = np.random.default_rng(5).uniform(-1, 100, size=(8, 16, 3)).astype(np.float32)
    for little in (True, False):
        write_pfm(tmp_path / "c.pfm", colour, little)
        assert np.array_equal(read_envmap(tmp_path / "c.pfm").pixels, colour)
        write_pfm(tmp_path / "g.pfm", colour[..., 1], little)
        grey = read_envmap(tmp_path / "g.pfm").pixels
        assert np.array_equal(grey, np.repeat(colour[..., 1:2], 3, axis=2))
    (tmp_path / "s.pfm").write_bytes(b"PF\n2 1\n-2.0\n" + bytes(24))
    with pytest.raises(EnvMapError, match="scale -2: only ±1"):
        read_envmap(tmp_path / "s.pfm")
    (tmp_path / "big.pfm").write_bytes(b"PF\n40000 40000\n-1.0\n" + bytes(24))
    with pytest.raises(EnvMapError, match="needs more bytes than the file has"):
        read_envmap(tmp_path / "big.pfm")


@pytest.mark.parametrize("suffix", [".hdr", ".exr", ".pfm"])
@pytest.mark.parametrize(
    ("layout", "make"),
    [
        ("angular", lambda c: angular_probe(c, 96, OFFSET)),
        ("cross", lambda c: cross_probe(c, 24, vertical=True, offset=OFFSET)),
        ("cross", lambda c: cross_probe(c, 24, vertical=False, offset=OFFSET)),
        ("strip", lambda c: strip_probe(c, 24, horizontal=True, offset=OFFSET)),
        ("strip", lambda c: strip_probe(c, 24, horizontal=False, offset=OFFSET)),
        ("latlong", lambda c: sh_map(c, 48).pixels + OFFSET),
    ],
)
def test_grace_cathedral_round_trips_through_every_format(  # type: ignore[no-untyped-def]
    tmp_path: Path, suffix: str, layout: str, make
) -> None:
    course = grace_cathedral()
    path = tmp_path / f"probe{suffix}"
    write_envmap(path, EnvMap(make(course)))
    env = read_envmap(path)  # detected from the shape and the dark empty regions
    concrete = {"cross": ("vertical-cross", "horizontal-cross"), "strip": ("strip-6x1", "strip-1x6")}
    assert env.layout in concrete.get(layout, (layout,))
    assert read_envmap(path, layout).layout == env.layout  # naming it gives the same
    assert np.abs(project(env, 2) - with_offset(course, OFFSET)).max() < ROUND_TRIP


def test_a_latlong_tagged_exr_needs_no_mirror_and_a_cube_tag_reads_a_cube(tmp_path: Path) -> None:
    import OpenEXR

    course = grace_cathedral()
    pixels = openexr_latlong(course, 65, 129).astype(np.float32)
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    planes = {n: np.ascontiguousarray(pixels[..., i]) for i, n in enumerate("RGB")}
    with OpenEXR.File({**header, "envmap": OpenEXR.ENVMAP_LATLONG}, planes) as f:
        f.write(str(tmp_path / "tagged.exr"))
    env = read_envmap(tmp_path / "tagged.exr")
    assert env.layout == "openexr-latlong"
    assert np.abs(project(env, 2) - course).max() < ROUND_TRIP
    with pytest.raises(EnvMapError, match="mirroring is for plain lat-long"):
        env.mirrored()
    assert main([str(tmp_path / "tagged.exr"), "--json", "--mirror"]) == 1
    with pytest.raises(EnvMapError, match="envmap tag says LATLONG"):
        read_envmap(tmp_path / "tagged.exr", "angular")

    # The toolkit's writer tags an openexr-* map (the reader above read a library-tagged one).
    write_envmap(tmp_path / "cube.exr", EnvMap(openexr_cube(course, 24), layout="openexr-cube"))
    env = read_envmap(tmp_path / "cube.exr")
    assert env.layout == "openexr-cube"
    assert np.abs(project(env, 2) - course).max() < ROUND_TRIP


def test_project_env_reads_an_angular_hdr_and_refuses_an_unknown_layout(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import json

    course = grace_cathedral()
    path = tmp_path / "grace_probe.hdr"
    write_envmap(path, EnvMap(angular_probe(course, 96, OFFSET)))
    assert main([str(path), "--json", "--layout", "angular"]) == 0
    out, err = capsys.readouterr()
    coefficients = np.array(json.loads(out)["coefficients"])
    assert "96x96, read as angular" in err
    assert np.abs(coefficients - with_offset(course, OFFSET)).max() < ROUND_TRIP
    assert main([str(path), "--json", "--layout", "fisheye"]) == 2
    err = capsys.readouterr().err
    assert "mirrorball" in err and all(n in err for n in ("latlong", "angular", "cross", "strip"))
    square = tmp_path / "square.hdr"
    write_envmap(square, EnvMap(np.ones((32, 32, 3))))
    assert main([str(square), "--json"]) == 1
    assert "--layout" in capsys.readouterr().err
    assert math.isfinite(float(coefficients[0, 0]))


def test_a_half_float_sun_that_overflowed_can_be_projected_as_a_lower_bound(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import json

    import OpenEXR

    sky = np.full((32, 64, 3), 0.5, dtype=np.float32)
    sky[8, 40] = 1e6  # a sun brighter than half floats hold: stored as +inf
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, {n: sky[..., i].astype(np.float16) for i, n in enumerate("RGB")}) as f:
        f.write(str(tmp_path / "sun.exr"))
    assert main([str(tmp_path / "sun.exr"), "--json"]) == 1
    assert "3 +inf" in (err := capsys.readouterr().err) and "--inf-as 65504" in err
    assert main([str(tmp_path / "sun.exr"), "--json", "--inf-as", "65504"]) == 0
    out, err = capsys.readouterr()
    assert "3 +inf values replaced by 65504" in err
    l00 = json.loads(out)["coefficients"][0][0]
    sky[8, 40] = 65504.0
    assert l00 == pytest.approx(project(EnvMap(sky), 0)[0, 0], rel=1e-6)
