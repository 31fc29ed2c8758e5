"""Reference spherical-harmonics toolkit: basis, light probes, projection, irradiance.

Pure numpy, float64.  `basis` holds the real SH of any order in the assignment's
convention and the clamped-cosine coefficients A_l; `envmap` makes lat-long maps and
fixes the course's frame; `layouts` (with `angular`, `cubemaps`) says where every pixel
of a lat-long, angular, cross or strip probe looks and the exact solid angle it covers;
`mapfiles` (with `rgbe`) reads .hdr/.exr/.pfm probes; `project` turns a map into
coefficients and `projection_job` does it in a child process under time and memory
limits; `irradiance` evaluates E(n) from coefficients and, as ground truth, by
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
    from grader.sh.envmap import EnvMap, EnvMapError, NonFiniteMapError
    from grader.sh.irradiance import direct_irradiance, irradiance_minimum, sh_irradiance
    from grader.sh.layouts import LAYOUT_CHOICES, LAYOUT_HELP, layout_pixels
    from grader.sh.mapfiles import MAP_SUFFIXES, map_suffix, read_envmap, write_envmap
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
    "LAYOUT_CHOICES",
    "LAYOUT_HELP",
    "MAP_SUFFIXES",
    "EnvMap",
    "EnvMapError",
    "NonFiniteMapError",
    "ProjectedProbe",
    "ProjectionError",
    "ProjectionFailure",
    "ProjectionLimits",
    "clamped_cosine_coefficients",
    "direct_irradiance",
    "irradiance_minimum",
    "layout_pixels",
    "map_suffix",
    "normalize_directions",
    "project",
    "project_probe_file",
    "read_envmap",
    "real_sh",
    "real_sh_angles",
    "sh_count",
    "sh_index",
    "sh_irradiance",
    "write_envmap",
    "write_rgbe",
]
