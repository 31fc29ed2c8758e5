"""The real light probes of ../shared/probes (its README says where each comes from),
read by themselves as an instructor brings them: layout found, the same scene agreeing
across layouts, and the published tables' relation after the documented exposure."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from grader.probes.exposure import Exposure
from grader.probes.mapfiles import read_envmap, write_envmap
from grader.probes.probe_reading import ProbeOptions, read_and_project
from grader.scenes.coefficient_files import environment_sets
from grader.sh.envmap import EnvMap
from tests.conftest import PROBE_DATA

LAYOUTS = {
    "grace_probe.hdr": "angular",
    "stpeters_cross.hdr": "vertical-cross",
    "venice_sunset_1k.hdr": "latlong",
    "KernerEnvLatLong.exr": "openexr-latlong",
    "KernerEnvCube.exr": "openexr-cube",
    "probulator_uffizi.hdr": "latlong",
    "pisa_faces": "strip-6x1",
}
# The course's table (R&H's published coefficients) = the gallery file's × this
# (docs/accuracy.md): prefilter.c samples pixel corners, hence the 0.6 % allowed.
PUBLISHED = [
    ("grace_probe.hdr", "Grace Cathedral", 0.3116, 0.0),
    ("stpeters_cross.hdr", "St. Peter's Basilica", 0.0999, 0.0),
    ("probulator_uffizi.hdr", "Uffizi Gallery", 0.0999, -90.0),  # Probulator's frame
]


@pytest.fixture(scope="module")
def probes() -> Path:
    if not (PROBE_DATA / "README.md").exists():
        pytest.skip("the real light probes are not beside the checkout (../shared/probes)")
    return PROBE_DATA


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_every_real_probe_is_read_with_its_layout_found_by_itself(probes: Path, name: str) -> None:
    reading = read_and_project([probes / name], ProbeOptions())
    assert reading.envmap.layout == LAYOUTS[name]
    assert np.isfinite(reading.coefficients).all() and (reading.coefficients[0] > 0).all()
    notes = " ".join(n.en for n in reading.notes)
    assert ("--layout mirrorball" in notes) == (LAYOUTS[name] == "angular")
    if name in ("grace_probe.hdr", "stpeters_cross.hdr"):  # Debevec's captions, ignored and said
        assert "caption" in notes


def test_one_scene_in_two_layouts_agrees(probes: Path, tmp_path: Path) -> None:
    latlong = read_and_project([probes / "KernerEnvLatLong.exr"], ProbeOptions()).coefficients
    cube = read_and_project([probes / "KernerEnvCube.exr"], ProbeOptions()).coefficients
    assert relative(cube, latlong) < 5e-4
    faces = read_and_project([probes / "pisa_faces"], ProbeOptions())
    column = np.concatenate(np.split(faces.envmap.pixels, 6, axis=1), axis=0)  # the same faces as 1:6
    write_envmap(tmp_path / "pisa_column.pfm", EnvMap(column))
    stacked = read_and_project([tmp_path / "pisa_column.pfm"], ProbeOptions())
    assert stacked.envmap.layout == "strip-1x6"
    assert relative(stacked.coefficients, faces.coefficients) < 5e-4


@pytest.mark.parametrize(("name", "course", "factor", "yaw"), PUBLISHED)
def test_the_published_tables_follow_after_the_documented_exposure(
    probes: Path, name: str, course: str, factor: float, yaw: float
) -> None:
    table = np.asarray(dict(environment_sets())[course])[:9]
    coefficients = read_and_project([probes / name], ProbeOptions(yaw_degrees=yaw)).coefficients
    assert relative(coefficients * factor, table) < 6e-3
    assert relative(coefficients, table) > 1.0  # without it, several times too bright


def test_exposure_to_a_course_set_matches_its_l00(probes: Path) -> None:
    options = ProbeOptions(exposure=Exposure(course="Grace Cathedral"))
    reading = read_and_project([probes / "grace_probe.hdr"], options)
    assert reading.exposure == pytest.approx(0.3116, rel=0.01)
    assert any("Grace Cathedral" in n.en for n in reading.notes)


def test_a_wrong_named_layout_is_not_silent(probes: Path) -> None:
    as_ball = read_and_project([probes / "grace_probe.hdr"], ProbeOptions(layout="mirrorball"))
    angular = read_and_project([probes / "grace_probe.hdr"], ProbeOptions())
    assert relative(as_ball.coefficients, angular.coefficients) > 0.05  # a different reading
    assert read_envmap(probes / "venice_sunset_1k.hdr").notes == ()  # a plain lat-long: nothing to say
