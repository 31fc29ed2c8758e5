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
"""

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
