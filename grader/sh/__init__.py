"""Reference spherical-harmonics toolkit: basis, environment maps, projection, irradiance.

Pure numpy, float64.  `basis` holds the real SH of any order in the assignment's
convention and the clamped-cosine coefficients A_l; `envmap` reads and makes
equirectangular maps (and fixes their orientation relative to the course's frame);
`project` turns a map into coefficients; `irradiance` evaluates E(n) from coefficients
and, as ground truth, by integrating the map directly.  `accuracy` and `project_env`
are the command-line tools built on them.  File reading needs the optional 'sh' extra
(imageio with its OpenCV plugin for .hdr, OpenEXR for .exr, matplotlib for plots).
"""

from grader.sh.basis import (
    clamped_cosine_coefficients,
    normalize_directions,
    real_sh,
    real_sh_angles,
    sh_count,
    sh_index,
)
from grader.sh.envmap import EnvMap, EnvMapError, NonFiniteMapError, read_envmap
from grader.sh.irradiance import direct_irradiance, irradiance_minimum, sh_irradiance
from grader.sh.project import project

__all__ = [
    "EnvMap",
    "EnvMapError",
    "NonFiniteMapError",
    "clamped_cosine_coefficients",
    "direct_irradiance",
    "irradiance_minimum",
    "normalize_directions",
    "project",
    "read_envmap",
    "real_sh",
    "real_sh_angles",
    "sh_count",
    "sh_index",
    "sh_irradiance",
]
