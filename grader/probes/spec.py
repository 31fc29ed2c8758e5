"""Environments named on a command line: a map file, or a procedural spec string.

Syntax of a spec: ``KIND:key=value,key=value,...``.  A value is a number, or an RGB
triple written r/g/b (e.g. ``power=10/8/6``).  Angles are radians, in the map's frame
(envmap.py): ``theta`` from +y (up), ``phi`` the longitude from +z towards +x.

    constant:value=V                      uniform radiance V
    sun:theta=T,phi=P,radius=R,power=V[,background=V]
                                          a disc whose ∫L dω is V (see envmap.sun_map)
    sky[:zenith=V,horizon=V,ground=V,glow=V,glow_exponent=E,glow_theta=T,glow_phi=P,
         sun_theta=T,sun_phi=P,sun_radius=R,sun_power=V]
                                          gradient sky over ground, soft glow, sun
    course:set=N                          the radiance of the course's set N (0-9)
    sh:file=PATH[,set=N]                  the radiance of coefficients in a JSON file

Every kind also takes ``height=H`` (the map is 2H × H; default: the caller's).  Anything
that does not start with one of these kinds and a colon is read as a .hdr/.exr/.pfm file,
so ``C:\\maps\\a.hdr`` stays a path.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from grader.probes.mapfiles import read_envmap
from grader.scenes.coefficient_files import COURSE_COEFFICIENTS, environment_sets
from grader.sh.basis import FloatArray
from grader.sh.envmap import (
    EnvMap,
    EnvMapError,
    constant_map,
    sh_map,
    sky_map,
    sun_direction,
    sun_map,
)

KINDS = ("constant", "sun", "sky", "course", "sh")
_ALLOWED: dict[str, set[str]] = {
    "constant": {"value"},
    "sun": {"theta", "phi", "radius", "power", "background"},
    "sky": {
        "zenith",
        "horizon",
        "ground",
        "glow",
        "glow_exponent",
        "glow_theta",
        "glow_phi",
        "sun_theta",
        "sun_phi",
        "sun_radius",
        "sun_power",
    },
    "course": {"set"},
    "sh": {"file", "set"},
}


def is_spec(source: str) -> bool:
    kind, sep, _ = source.partition(":")
    return kind in KINDS and (bool(sep) or kind == "sky")


def parse_spec(spec: str) -> tuple[str, dict[str, str]]:
    """Split a spec into its kind and raw key=value strings (unknown keys rejected)."""
    kind, _, rest = spec.partition(":")
    if kind not in KINDS:
        raise EnvMapError(f"unknown environment kind {kind!r} (known: {', '.join(KINDS)})")
    params: dict[str, str] = {}
    for item in filter(None, (part.strip() for part in rest.split(","))):
        key, eq, value = item.partition("=")
        if not eq or not key.strip():
            raise EnvMapError(f"{spec!r}: expected key=value, got {item!r}")
        params[key.strip()] = value.strip()
    unknown = set(params) - _ALLOWED[kind] - {"height"}
    if unknown:
        raise EnvMapError(f"{spec!r}: unknown keys {sorted(unknown)} for {kind}")
    return kind, params


def _number(params: dict[str, str], key: str, default: float) -> float:
    if key not in params:
        return default
    try:
        value = float(params[key])
    except ValueError as exc:
        raise EnvMapError(f"{key}={params[key]!r} is not a number") from exc
    if not np.isfinite(value):
        raise EnvMapError(f"{key} must be finite, got {params[key]!r}")
    return value


def _colour(params: dict[str, str], key: str, default: tuple[float, ...]) -> FloatArray:
    if key not in params:
        return np.asarray(default if len(default) == 3 else default * 3, dtype=np.float64)
    parts = params[key].split("/")
    try:
        values = [float(p) for p in parts]
    except ValueError as exc:
        raise EnvMapError(f"{key}={params[key]!r} is not a number or r/g/b") from exc
    if len(values) not in (1, 3) or not np.isfinite(values).all():
        raise EnvMapError(f"{key}={params[key]!r}: need one finite number or three (r/g/b)")
    return np.asarray(values * 3 if len(values) == 1 else values, dtype=np.float64)


def _set_index(params: dict[str, str], count: int) -> int:
    raw = params.get("set", "0")
    try:
        index = int(raw)
    except ValueError as exc:
        raise EnvMapError(f"set={raw!r} is not an integer") from exc
    if not 0 <= index < count:
        raise EnvMapError(f"set={index} out of range 0..{count - 1}")
    return index


def environment_from_spec(spec: str, height: int = 256) -> EnvMap:
    """The procedural map a spec describes, 2H × H pixels."""
    kind, p = parse_spec(spec)
    h = int(_number(p, "height", height))
    if h < 1:
        raise EnvMapError(f"height must be >= 1, got {h}")
    if kind == "constant":
        env = constant_map(_colour(p, "value", (1.0,)), h)
    elif kind == "sun":
        direction = sun_direction(_number(p, "theta", 0.0), _number(p, "phi", 0.0))
        env = sun_map(
            direction,
            _number(p, "radius", 0.05),
            _colour(p, "power", (1.0,)),
            h,
            background=_colour(p, "background", (0.0,)),
        )
    elif kind == "sky":
        env = sky_map(
            h,
            zenith=_colour(p, "zenith", (0.25, 0.45, 0.9)),
            horizon=_colour(p, "horizon", (0.8, 0.85, 0.9)),
            ground=_colour(p, "ground", (0.25, 0.2, 0.15)),
            glow_direction=sun_direction(_number(p, "glow_theta", 0.9), _number(p, "glow_phi", 0.8)),
            glow_power=_colour(p, "glow", (0.0,)),
            glow_exponent=_number(p, "glow_exponent", 8.0),
            sun_direction=sun_direction(_number(p, "sun_theta", 0.9), _number(p, "sun_phi", 0.8)),
            sun_radius=_number(p, "sun_radius", 0.02),
            sun_power=_colour(p, "sun_power", (0.0,)),
        )
    else:
        path = Path(p["file"]) if kind == "sh" and "file" in p else COURSE_COEFFICIENTS
        sets = environment_sets(path)
        name, coefficients = sets[_set_index(p, len(sets))]
        env = sh_map(coefficients, h)
        return EnvMap(env.pixels, f"{name} (SH order {int(np.sqrt(len(coefficients))) - 1})")
    return EnvMap(env.pixels, spec, env.meta)


def load_environment(
    source: str, height: int = 256, *, mirror: bool = False, layout: str | None = None
) -> EnvMap:
    """A spec string or a .hdr/.exr/.pfm file in `layout` (None: tagged or detected);
    `mirror` flips a lat-long map made in OpenEXR's frame but not tagged so."""
    if is_spec(source):
        if layout is not None:
            raise EnvMapError(f"{source!r}: --layout is for map files; a spec is a lat-long map")
        env = environment_from_spec(source, height)
    elif "=" in source and not Path(source).suffix:
        kind = source.partition(":")[0]
        raise EnvMapError(
            f"{source!r}: unknown environment kind {kind!r} (known: {', '.join(KINDS)}); "
            "a file needs a .hdr, .exr or .pfm suffix"
        )
    else:
        env = read_envmap(source, layout)
    return env.mirrored() if mirror else env
