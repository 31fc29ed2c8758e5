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

The names are listed once, in `__init__.pyi`, and load on first use through
`lazy_loader`, as `grader`'s do: the reference and the scenes import `grader.sh.slide`
for every grade, and loading the whole toolkit with it (the map readers, the
projection's child process, the layouts) lengthened every new grading process's start
(docs/engine-bench.md).  Where a module and a name share a name (`project`), the name
wins, also after `import grader.sh.project` (lazy_loader guards it).
"""

import lazy_loader

__getattr__, __dir__, __all__ = lazy_loader.attach_stub(__name__, __file__)
