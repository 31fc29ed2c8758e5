"""Procedural environment specs and coefficient files."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from grader.probes.spec import environment_from_spec, is_spec, load_environment, parse_spec
from grader.scenes.coefficient_files import COURSE_COEFFICIENTS, environment_sets
from grader.sh.envmap import EnvMapError, row_solid_angles, sun_direction


def test_parse_spec() -> None:
    assert parse_spec("sun:theta=0.3,phi=1.0,radius=0.05,power=10") == (
        "sun",
        {"theta": "0.3", "phi": "1.0", "radius": "0.05", "power": "10"},
    )
    assert is_spec("sky") and is_spec("constant:value=1") and not is_spec("C:\\maps\\a.hdr")
    for bad in ("sun:theta", "sun:bogus=1", "nope:x=1", "sun:=3"):
        with pytest.raises(EnvMapError):
            parse_spec(bad)


def test_sun_spec_puts_its_power_where_it_says() -> None:
    env = environment_from_spec("sun:theta=0.3,phi=1.0,radius=0.05,power=10/5/0", height=64)
    assert env.width == 128 and env.height == 64
    omega = row_solid_angles(64, 128)
    power = np.einsum("hwc,h->c", env.pixels, omega)
    np.testing.assert_allclose(power, [10.0, 5.0, 0.0], rtol=1e-13)
    # The brightest pixel lies within the radius of the direction the spec names.
    row, col = np.unravel_index(np.argmax(env.pixels[..., 0]), (64, 128))
    from grader.sh.envmap import pixel_directions

    d = pixel_directions(64, 128)[row, col]
    assert float(d @ sun_direction(0.3, 1.0)) >= math.cos(0.05)


def test_constant_sky_and_course_specs() -> None:
    assert np.all(environment_from_spec("constant:value=2", 8).pixels == 2.0)
    sky = environment_from_spec("sky:zenith=1,horizon=0.5,ground=0.1,height=16")
    assert sky.height == 16
    assert sky.pixels[0, 0, 0] > 0.95 and sky.pixels[-1, 0, 0] == pytest.approx(0.1)
    course = environment_from_spec("course:set=1", 16)
    assert course.name.startswith("Grace Cathedral")
    for bad in ("course:set=10", "course:set=x", "sun:radius=abc", "sun:power=inf"):
        with pytest.raises(EnvMapError):
            environment_from_spec(bad, 8)


def test_course_file_has_ten_order_two_sets() -> None:
    sets = environment_sets()
    assert COURSE_COEFFICIENTS.name == "shcoeff.json"
    assert len(sets) == 10 and all(c.shape == (9, 3) for _, c in sets)
    assert sets[1][0] == "Grace Cathedral"
    assert sets[1][1][0].tolist() == [0.78908, 0.4371, 0.54161]


def test_sh_file_spec_reads_project_env_json(tmp_path: Path) -> None:
    path = tmp_path / "c.json"
    c = np.zeros((4, 3))
    c[0] = 2.0 * math.sqrt(math.pi)  # radiance 1 everywhere
    path.write_text(json.dumps({"order": 1, "coefficients": c.tolist()}))
    env = load_environment(f"sh:file={path}", 8)
    np.testing.assert_allclose(env.pixels, 1.0, rtol=1e-15)
    path.write_text("{broken")
    with pytest.raises(EnvMapError):
        load_environment(f"sh:file={path}", 8)
    path.write_text(json.dumps({"coefficients": [[1, 2, 3]] * 5}))
    with pytest.raises(EnvMapError):
        load_environment(f"sh:file={path}", 8)


def test_unknown_kind_is_not_mistaken_for_a_file() -> None:
    with pytest.raises(EnvMapError, match="unknown environment kind"):
        load_environment("foo:x=1", 8)
