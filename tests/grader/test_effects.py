"""Each effect against a closed form, and each effect's declared inputs against what it read.

No GL here: the effects are float64 numpy on `ShadingInputs` built from chosen normals
and positions, so every expected value is written down by hand.
"""

from __future__ import annotations

import numpy as np
import pytest

from grader.meter import metering
from grader.reference.catalog import load_scene
from grader.reference.effects import EFFECTS, PixelInputs, evaluate, needs, reference_colours
from grader.scenes.coefficients import load_coefficient_sets
from grader.scenes.environment import procedural_environment
from grader.scenes.frames import graded_frames, make_frame
from grader.scenes.model import Effect, Environment, Scene
from grader.sh.slide import unit_normals

SCENE = load_scene("ggsample10")
SETS = load_coefficient_sets(SCENE.folder / SCENE.coefficients)
FRAME = graded_frames(SCENE, SETS)[0]
GREY = (0.25, 0.5, 0.75)


def sky(**changes: object) -> Environment:
    spec = dict(
        layout="equirect", size=64, zenith=(0.2, 0.4, 0.9), horizon=(0.9, 0.85, 0.75),
        ground=(0.3, 0.25, 0.2), horizon_width=0.15, sun_direction=(0.0, 1.0, 0.0),
        sun_colour=(4.0, 3.6, 3.0), sun_sharpness=40.0,
    )  # fmt: skip
    spec.update(changes)
    return Environment.model_validate(spec)


def scene_with(*effects: dict[str, object], environment: Environment | None = None) -> Scene:
    material = SCENE.material.model_copy(update={"kamb": (0.5, 0.6, 0.7), "kspec": (0.3, 0.3, 0.3)})
    return SCENE.model_copy(
        update={
            "effects": tuple(Effect.model_validate(e) for e in effects),
            "material": material,
            "environment": environment,
        }
    )


def inputs(normals: list[list[float]], positions: list[list[float]] | None = None) -> PixelInputs:
    n = np.asarray(normals, dtype=np.float64)
    p = np.asarray(positions or [[0.0, 0.0, -2.0, 1.0]] * len(n), dtype=np.float64)
    return PixelInputs(FRAME, n, p)


def test_ambient_is_c_amb_times_l_a_everywhere() -> None:
    scene = scene_with({"kind": "ambient", "albedo": "kamb", "light": GREY})
    got = reference_colours(scene, inputs([[0, 0, 1], [1, 0, 0], [0, -1, 0]]))
    assert np.allclose(got, np.array([0.5, 0.6, 0.7]) * GREY, atol=1e-15)


def test_single_light_head_on_gives_kdiff_times_ldiff() -> None:
    light = {"position": [0.0, 0.0, 3.0, 1.0], "colour": list(GREY)}
    scene = scene_with({"kind": "lambert_point", "albedo": "kdiff", "lights": [light]})
    # A point at the origin facing +z, the light straight ahead of it; and one facing away.
    got = reference_colours(scene, inputs([[0, 0, 2], [0, 0, -1]], [[0, 0, 0, 1]] * 2))
    assert np.allclose(got[0], 0.8 * np.array(GREY), atol=1e-15)
    assert np.allclose(got[1], 0.0)


def test_point_lights_add_and_follow_the_cosine_law() -> None:
    lights = [
        {"position": [1.0, 0.0, 1.0, 0.0], "colour": [1.0, 1.0, 1.0]},  # directional, 45°
        {"position": [0.0, 0.0, 5.0, 1.0], "colour": [0.5, 0.5, 0.5]},  # head-on
    ]
    scene = scene_with({"kind": "lambert_point", "lights": lights})
    got = reference_colours(scene, inputs([[0, 0, 1]], [[0, 0, 0, 1]]))
    assert np.allclose(got, 0.8 * (np.cos(np.pi / 4) + 0.5), atol=1e-12)


def test_template_scene_light_defaults_to_the_material() -> None:
    scene = load_scene("ggsample10-template")
    to_light = unit_normals(np.array([[3.0, 4.0, 5.0]]))
    got = reference_colours(scene, inputs(to_light.tolist(), [[0, 0, 0, 1]]))
    assert np.allclose(got, 0.8, atol=1e-12)


def test_sh_irradiance_of_a_constant_environment_is_pi_l() -> None:
    radiance = np.array(GREY)
    coefficients = np.zeros((9, 3))
    coefficients[0] = radiance * 2.0 * np.sqrt(np.pi)  # L00 of a constant radiance
    frame = make_frame(SCENE, SETS, 0, 0.0, sh_override=np.vstack([coefficients, np.zeros((1, 3))]))
    scene = scene_with({"kind": "sh_irradiance", "albedo": "kdiff"})
    normals = unit_normals(np.random.default_rng(3).normal(size=(50, 3)))
    got = reference_colours(scene, PixelInputs(frame, normals, np.tile([0, 0, -2.0, 1], (50, 1))))
    assert np.allclose(got, 0.8 * np.pi * radiance, atol=1e-5)  # k4 is rounded to 6 digits


def test_irradiance_map_of_a_constant_environment_is_pi_l() -> None:
    constant = sky(zenith=GREY, horizon=GREY, ground=GREY, sun_colour=(0.0, 0.0, 0.0))
    scene = scene_with({"kind": "irradiance_map", "albedo": "kdiff"}, environment=constant)
    normals = unit_normals(np.random.default_rng(4).normal(size=(50, 3)))
    got = reference_colours(scene, inputs(normals.tolist()))
    assert np.allclose(got, 0.8 * np.pi * np.array(GREY), atol=1e-9)


def test_mirror_reflects_a_known_direction() -> None:
    # The eye looks down −z at a point whose normal leans 45° up: the mirror sends the
    # view straight up, where the sun is.
    env = sky()
    scene = scene_with({"kind": "reflection_map"}, environment=env)
    point = inputs([[0.0, 1.0, 1.0]], [[0.0, 0.0, -2.0, 1.0]])
    got = reference_colours(scene, point)
    assert np.allclose(point.reflection_vectors, [[0.0, 1.0, 0.0]], atol=1e-15)
    sky_up = np.array(env.ground) + (np.array(env.horizon) - env.ground) * 0.5 * (1 + np.tanh(1 / 0.15))
    expected = sky_up + (np.array(env.zenith) - env.horizon) + env.sun_colour
    assert np.allclose(got, expected, atol=1e-12)


def test_blend_is_the_lectures_mix_of_its_parts() -> None:
    diffuse = {"kind": "sh_irradiance", "albedo": "kdiff"}
    mirror = {"kind": "reflection_map"}
    env = sky()
    blended = scene_with(
        {"kind": "blend", "reflectance": "kspec", "diffuse": diffuse, "reflection": mirror}, environment=env
    )
    normals = unit_normals(np.random.default_rng(5).normal(size=(40, 3)))
    normals[:, 2] = np.abs(normals[:, 2])  # facing the eye
    point = inputs(normals.tolist())
    got = reference_colours(blended, point)
    d = reference_colours(scene_with(diffuse, environment=env), point)
    s = reference_colours(scene_with(mirror, environment=env), point)
    assert np.allclose(got, 0.7 * d + 0.3 * s, atol=1e-15)


def test_environment_texels_follow_the_lookup_conventions() -> None:
    env = procedural_environment(sky(size=32))
    d = env.equirect_directions(32)  # (16, 32, 3)
    u = np.arctan2(d[..., 0], d[..., 2]) / (2 * np.pi) + 0.5
    v = np.arccos(np.clip(d[..., 1], -1, 1)) / np.pi
    assert np.allclose(u, (np.arange(32) + 0.5) / 32) and np.allclose(v.T, (np.arange(16) + 0.5) / 16)
    cube = env.cube_directions(8)
    # The GL major-axis rule picks the face each texel was made for.
    major = np.argmax(np.abs(cube), axis=-1)
    sign = np.take_along_axis(cube, major[..., None], axis=-1)[..., 0] > 0
    face = 2 * major + np.where(sign, 0, 1)
    assert (face == np.arange(6)[:, None, None]).all()
    # +Z face: s = (x/|z| + 1)/2 along columns, t = (−y/|z| + 1)/2 along rows.
    plus_z = cube[4]
    assert np.allclose((plus_z[..., 0] / plus_z[..., 2] + 1) / 2, (np.arange(8) + 0.5)[None, :] / 8)
    assert np.allclose((-plus_z[..., 1] / plus_z[..., 2] + 1) / 2, (np.arange(8) + 0.5)[:, None] / 8)


@pytest.mark.parametrize("kind", sorted(EFFECTS))
def test_each_effect_reads_only_the_inputs_it_declares(kind: str) -> None:
    params: dict[str, object] = {"kind": kind}
    if kind == "ambient":
        params["light"] = GREY
    if kind == "blend":
        params |= {"diffuse": {"kind": "irradiance_map"}, "reflection": {"kind": "reflection_map"}}
    effect = Effect.model_validate(params)
    scene = scene_with(params, environment=sky())
    point = inputs([[0.0, 0.3, 1.0], [0.2, -0.5, 0.7]])
    with metering() as counted:
        evaluate(scene, effect, point)
    read = {k for k in counted if not k.startswith("effect:")}
    # Map accesses are counted as loads and samples of the one "environment" input.
    maps = {"map_load", "map_samples", "irradiance_map_samples"}
    declared = needs(effect)
    assert read - maps <= declared
    assert bool(read & maps) == ("environment" in declared)
    assert declared - {"environment"} <= read, "declares an input it never reads"
