"""The spherical-harmonics mathematics: pure numpy, float64.

`basis` holds the real SH of any order in the assignment's convention and the
clamped-cosine coefficients A_l; `slide` the lecture's order-2 formula with its rounded
constants k1..k5, which the reference, the scenes and the diagnosis use for every grade;
`envmap` the lat-long map and the course's frame (and procedural maps); `layouts`
(with `angular`, `cubemaps`) where every pixel of a lat-long, angular, cross or strip
map looks and the exact solid angle it covers; `project` turns a map into coefficients
(with `summation`'s compensated sums); `irradiance` evaluates E(n) from coefficients
and, as ground truth, by integrating the map directly.

Reading probe files is grader/probes/'s, the `project-env` command
grader/commands/project_env.py's.  This package imports nothing itself: a grade loads
`grader.sh.slide` alone (tests/grader/test_exported_members.py).
"""
