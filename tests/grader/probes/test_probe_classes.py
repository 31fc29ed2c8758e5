"""Made probes of each class issue 20 names: captions, dark maps, tiny maps, mirror
balls, frames, exposure and six-file cubes, through the command line's path."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from grader.commands.project_env import main
from grader.probes.exposure import Exposure
from grader.probes.mapfiles import write_envmap
from grader.probes.probe_reading import ProbeOptions, read_and_project
from grader.sh.envmap import EnvMap, EnvMapError
from grader.sh.layouts import LayoutUndecided, choose_layout, layout_pixels
from tests.utils.probes import (
    angular_probe,
    cross_probe,
    face_image,
    grace_cathedral,
    radiance,
    with_offset,
)

OFFSET = 0.3
FACES = {"px": "+X", "nx": "-X", "py": "+Y", "ny": "-Y", "pz": "+Z", "nz": "-Z"}


def written(folder: Path, name: str, pixels: np.ndarray) -> Path:
    path = folder / name
    write_envmap(path, EnvMap(np.asarray(pixels, dtype=np.float32)))
    return path


def projected(paths: list[Path], **options: object) -> np.ndarray:
    return read_and_project(paths, ProbeOptions(**options)).coefficients  # type: ignore[arg-type]


def test_captions_in_empty_regions_are_tolerated_and_said() -> None:
    probe = angular_probe(grace_cathedral(), 64, OFFSET)
    probe[58:63, 1:20] = 5.0  # a copyright line in the bottom-left corner, outside the disc
    layout, notes = choose_layout(probe, None)
    assert layout == "angular" and any("caption" in n.en and "キャプション" in n.ja for n in notes)
    cross = cross_probe(grace_cathedral(), 16, vertical=True, offset=OFFSET)
    cross[2:5, 1:12] = 3.0  # inside the empty top-left tile
    layout, notes = choose_layout(cross, None)
    assert layout == "vertical-cross" and any("empty tiles" in n.en for n in notes)
    cross[0:16, 0:16] = 3.0  # a whole lit tile is no caption: the map is no cross
    with pytest.raises(LayoutUndecided, match="empty tiles are not dark"):
        choose_layout(cross, None)


def test_dark_maps_all_zero_and_tiny_maps(tmp_path: Path) -> None:
    night = np.zeros((64, 128, 3))
    night[20:22, 70:72] = 5000.0  # one moon in a black sky: a lat-long map like any 2:1
    path = written(tmp_path, "night.hdr", night)
    reading = read_and_project([path], ProbeOptions())
    assert reading.envmap.layout == "latlong" and reading.coefficients[0, 0] > 0
    with pytest.raises(EnvMapError, match="every pixel is 0"):
        read_and_project([written(tmp_path, "zero.hdr", np.zeros((32, 64, 3)))], ProbeOptions())
    small = angular_probe(grace_cathedral(), 10, OFFSET)
    with pytest.raises(EnvMapError, match="at least 12x12"):
        read_and_project([written(tmp_path, "small.pfm", small)], ProbeOptions())
    for shape in ((1, 1, 3), (1, 2, 3), (6, 12, 3)):
        with pytest.raises(EnvMapError, match="too small to resolve band 2"):
            read_and_project([written(tmp_path, "tiny.pfm", np.ones(shape))], ProbeOptions())


def mirror_ball(size: int) -> np.ndarray:
    """A photograph of a mirror ball seen along −z: the normal at (u, v) reflects the view."""
    k = (2.0 * np.arange(size) + 1.0) / size - 1.0
    u, v = np.meshgrid(k, -k)
    r2 = u * u + v * v
    z = np.sqrt(np.clip(1.0 - r2, 0.0, 1.0))
    d = np.stack([2 * u * z, 2 * v * z, 2 * z * z - 1.0], axis=-1)  # reflect (0, 0, −1) about n
    out = radiance(grace_cathedral(), d, OFFSET)
    out[r2 > 1.0] = 0.0
    return out


def test_a_mirror_ball_is_read_as_angular_with_the_hint_and_right_when_named(tmp_path: Path) -> None:
    path = written(tmp_path, "ball.pfm", mirror_ball(256))
    guessed = read_and_project([path], ProbeOptions())
    assert guessed.envmap.layout == "angular"
    assert any("--layout mirrorball" in n.en for n in guessed.notes)
    named = projected([path], layout="mirrorball")
    expected = with_offset(grace_cathedral(), OFFSET)
    assert np.abs(named - expected).max() < 0.01 * np.abs(expected).max()
    assert np.abs(guessed.coefficients - expected).max() > 0.1 * np.abs(expected).max()  # the misreading


def test_a_turned_map_projects_to_the_turned_light(tmp_path: Path) -> None:
    course, height = grace_cathedral(), 64
    directions, _ = layout_pixels("latlong", height, 2 * height)
    plain = written(tmp_path, "plain.pfm", radiance(course, directions, OFFSET))
    for yaw, axes in ((90.0, None), (-90.0, None), (0.0, "x,-z,y"), (30.0, "-x,y,z")):
        options = ProbeOptions(yaw_degrees=yaw, axes=axes)
        reading = read_and_project([plain], options)
        matrix = reading.envmap.orientation
        assert matrix is not None and any("frame" in n.en for n in reading.notes)
        # The map that holds the turned light in the course's own frame: value at c is f(Mᵀc).
        turned = radiance(course, directions @ matrix, OFFSET)  # rows d·M = (Mᵀ d)ᵀ
        reference = projected([written(tmp_path, "turned.pfm", turned)])
        assert np.abs(reading.coefficients - reference).max() < 2e-3, (yaw, axes)
    with pytest.raises(EnvMapError, match="each of x, y, z once"):
        projected([plain], axes="x,x,z")


def test_exposure_scales_and_normalises(tmp_path: Path) -> None:
    plain = written(tmp_path, "p.hdr", angular_probe(grace_cathedral(), 64, OFFSET))
    base = projected([plain])
    assert np.allclose(projected([plain], exposure=Exposure(scale=0.25)), 0.25 * base)
    to_l00 = read_and_project([plain], ProbeOptions(exposure=Exposure(l00=0.8)))
    assert to_l00.coefficients[0] @ [0.2126, 0.7152, 0.0722] == pytest.approx(0.8)
    assert to_l00.exposure == pytest.approx(0.8 / (base[0] @ [0.2126, 0.7152, 0.0722]))
    with pytest.raises(EnvMapError, match="no such course set"):
        projected([plain], exposure=Exposure(course="Nowhere"))


def test_six_face_files_on_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "lab"
    folder.mkdir()
    for name, face in FACES.items():
        written(folder, f"{name}.hdr", face_image(grace_cathedral(), face, 16, OFFSET))
    assert main([str(folder), "--json"]) == 0
    out, err = capsys.readouterr()
    by_folder = json.loads(out)
    assert by_folder["layout"] == "strip-6x1" and "read as strip-6x1" in err
    expected = with_offset(grace_cathedral(), OFFSET)
    assert np.abs(np.array(by_folder["coefficients"]) - expected).max() < 0.01
    six = [str(folder / f"{n}.hdr") for n in reversed(FACES)]  # any order: found by name
    assert main([*six, "--json", "--exposure", "2", "--yaw", "90"]) == 0
    out, err = capsys.readouterr()
    said = json.loads(out)
    assert said["exposure"] == 2.0 and "exposure" in err and "90°" in err
    assert main(six[:5]) == 2 and "six face files" in capsys.readouterr().err
    assert main([*six[:5], six[0]]) == 1
    assert "two files for the face nz" in capsys.readouterr().err
    assert math.isfinite(said["coefficients"][0][0])


def test_a_dark_probe_with_one_small_sun_is_angular() -> None:
    night = np.zeros((2048, 2048, 3), dtype=np.float32)  # sampled every 4th pixel by the look
    night[1001, 1003] = 1e5  # one sun, off the sampling grid, inside the disc
    layout, notes = choose_layout(night, None)
    assert layout == "angular" and any("mirrorball" in n.en for n in notes)
    night[1001, 1003] = 0.0
    night[2040:2043, 1:9] = 50.0  # only a caption, outside the disc
    with pytest.raises(LayoutUndecided, match="the disc holds no light"):
        choose_layout(night, None)
