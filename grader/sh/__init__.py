"""Reference spherical-harmonics toolkit: basis, light probes, projection, irradiance.

Pure numpy, float64.  `basis` holds the real SH of any order in the assignment's
convention and the clamped-cosine coefficients A_l; `envmap` makes lat-long maps and
fixes the course's frame; `layouts` (with `angular`, `cubemaps`) says where every pixel
of a lat-long, angular, cross or strip probe looks and the exact solid angle it covers;
`mapfiles` (with `rgbe`, `cubefaces`) reads .hdr/.exr/.pfm probes and six-file cubes;
`orientation` turns a map in another frame into the course's and `exposure` scales it;
`project` turns a map into coefficients, `probe_reading` does all of it for a probe file
with the notes an instructor should see, and `projection_job` runs that in a child
process under time and memory limits; `irradiance` evaluates E(n) from coefficients and, as ground truth, by
integrating the map directly.  `project_env` is the command-line tool built on them.
Files are read with OpenEXR (.exr) and OpenCV (.pfm; it also writes run-length .hdr);
plots need the optional 'sh' extra (matplotlib).

The names load on first use (PEP 562), as `grader`'s do: the reference and the scenes
import `grader.sh.slide` for every grade, and loading the whole toolkit with it (the
map readers, the projection's child process, the layouts) lengthened every new grading
process's start (docs/engine-bench.md).
"""

from __future__ import annotations

import importlib
import sys
import types
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from grader.sh.basis import (
        clamped_cosine_coefficients,
        normalize_directions,
        real_sh,
        real_sh_angles,
        sh_count,
        sh_index,
    )
    from grader.sh.cubefaces import FACE_FILE_NAMES, extract_faces, face_of
    from grader.sh.envmap import EnvMap, EnvMapError, NonFiniteMapError
    from grader.sh.exposure import EXPOSURE_HELP, Exposure, parse_exposure
    from grader.sh.irradiance import direct_irradiance, irradiance_minimum, sh_irradiance
    from grader.sh.layouts import LAYOUT_CHOICES, LAYOUT_HELP, LAYOUT_NAMES, LayoutUndecided, layout_pixels
    from grader.sh.mapfiles import MAP_SUFFIXES, map_suffix, read_envmap, read_probe, write_envmap
    from grader.sh.orientation import AXES_HELP, parse_axes
    from grader.sh.probe_reading import ProbeOptions, ProbeReading, read_and_project
    from grader.sh.project import project
    from grader.sh.projection_job import (
        ProjectedProbe,
        ProjectionError,
        ProjectionFailure,
        ProjectionLimits,
        project_probe_file,
    )
    from grader.sh.rgbe import write_rgbe

# Where each public name lives; tests/grader/test_exported_members.py holds this table,
# the imports above (for type checkers) and __all__ together.
_HOMES = {
    "AXES_HELP": "grader.sh.orientation",
    "EXPOSURE_HELP": "grader.sh.exposure",
    "Exposure": "grader.sh.exposure",
    "FACE_FILE_NAMES": "grader.sh.cubefaces",
    "LAYOUT_NAMES": "grader.sh.layouts",
    "LayoutUndecided": "grader.sh.layouts",
    "ProbeOptions": "grader.sh.probe_reading",
    "ProbeReading": "grader.sh.probe_reading",
    "extract_faces": "grader.sh.cubefaces",
    "face_of": "grader.sh.cubefaces",
    "parse_axes": "grader.sh.orientation",
    "parse_exposure": "grader.sh.exposure",
    "read_and_project": "grader.sh.probe_reading",
    "read_probe": "grader.sh.mapfiles",
    "EnvMap": "grader.sh.envmap",
    "EnvMapError": "grader.sh.envmap",
    "LAYOUT_CHOICES": "grader.sh.layouts",
    "LAYOUT_HELP": "grader.sh.layouts",
    "MAP_SUFFIXES": "grader.sh.mapfiles",
    "NonFiniteMapError": "grader.sh.envmap",
    "ProjectedProbe": "grader.sh.projection_job",
    "ProjectionError": "grader.sh.projection_job",
    "ProjectionFailure": "grader.sh.projection_job",
    "ProjectionLimits": "grader.sh.projection_job",
    "clamped_cosine_coefficients": "grader.sh.basis",
    "direct_irradiance": "grader.sh.irradiance",
    "irradiance_minimum": "grader.sh.irradiance",
    "layout_pixels": "grader.sh.layouts",
    "map_suffix": "grader.sh.mapfiles",
    "normalize_directions": "grader.sh.basis",
    "project": "grader.sh.project",
    "project_probe_file": "grader.sh.projection_job",
    "read_envmap": "grader.sh.mapfiles",
    "real_sh": "grader.sh.basis",
    "real_sh_angles": "grader.sh.basis",
    "sh_count": "grader.sh.basis",
    "sh_index": "grader.sh.basis",
    "sh_irradiance": "grader.sh.irradiance",
    "write_envmap": "grader.sh.mapfiles",
    "write_rgbe": "grader.sh.rgbe",
}


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'grader.sh' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value  # once loaded, an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})


class _Toolkit(types.ModuleType):
    """This package, which binds each submodule imported to an attribute of its name:
    where that is a public name as well (`grader.sh.project`, the module, and
    `project`, its function), the name wins, as it did when it was imported eagerly."""

    def __setattr__(self, name: str, value: Any) -> None:
        if isinstance(value, types.ModuleType) and _HOMES.get(name) == value.__name__:
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Toolkit


__all__ = [
    "AXES_HELP",
    "EXPOSURE_HELP",
    "FACE_FILE_NAMES",
    "LAYOUT_CHOICES",
    "LAYOUT_HELP",
    "LAYOUT_NAMES",
    "MAP_SUFFIXES",
    "EnvMap",
    "EnvMapError",
    "Exposure",
    "LayoutUndecided",
    "NonFiniteMapError",
    "ProbeOptions",
    "ProbeReading",
    "ProjectedProbe",
    "ProjectionError",
    "ProjectionFailure",
    "ProjectionLimits",
    "clamped_cosine_coefficients",
    "direct_irradiance",
    "extract_faces",
    "face_of",
    "irradiance_minimum",
    "layout_pixels",
    "map_suffix",
    "normalize_directions",
    "parse_axes",
    "parse_exposure",
    "project",
    "project_probe_file",
    "read_and_project",
    "read_envmap",
    "read_probe",
    "real_sh",
    "real_sh_angles",
    "sh_count",
    "sh_index",
    "sh_irradiance",
    "write_envmap",
    "write_rgbe",
]
