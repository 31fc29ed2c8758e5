"""A procedural environment: sky gradient plus a soft sun, as a function of direction.

The function is the truth the reference samples in float64.  The student's shader
sees it discretised into a float texture (equirectangular or cube map), generated
here at load time, so the repository carries no image files.  Both the sky's edge
and the sun are smooth (tanh, an exponential lobe): bilinear filtering of a smooth
function errs by about h²/8 times its second derivative, and docs/scenes.md measures
what that leaves at the chosen sizes.

Directions are eye-space unit vectors.  Texture layouts follow OpenGL:
- equirect: u = atan(d.x, d.z) / 2π + 0.5, v = acos(d.y) / π (v = 0 is the
  first row uploaded, the zenith): the orientation of `grader.sh.envmap`, centre
  column along +z;
- cube: the specification's major-axis table (faces +X, −X, +Y, −Y, +Z, −Z).
"""

from __future__ import annotations

from functools import cached_property, lru_cache

import numpy as np
from numpy.typing import NDArray

from grader.scenes.model import Environment
from grader.sh.slide import convolved_irradiance, sh_basis_order2, unit_normals

Array = NDArray[np.float64]


class ProceduralEnvironment:
    def __init__(self, spec: Environment) -> None:
        self.spec = spec
        self._zenith = np.asarray(spec.zenith, dtype=np.float64)
        self._horizon = np.asarray(spec.horizon, dtype=np.float64)
        self._ground = np.asarray(spec.ground, dtype=np.float64)
        self._sun = unit_normals(np.asarray([spec.sun_direction], dtype=np.float64))[0]
        self._sun_colour = np.asarray(spec.sun_colour, dtype=np.float64)

    def radiance(self, directions: Array) -> Array:
        """(n, 3) radiance for (n, 3) unit directions."""
        y = directions[:, 1:2]
        sky = 0.5 * (1.0 + np.tanh(y / self.spec.horizon_width))
        above = np.maximum(y, 0.0) ** 2  # C¹ at the horizon: no kink for the filter to blur
        colour = self._ground + (self._horizon - self._ground) * sky + (self._zenith - self._horizon) * above
        cosine = directions @ self._sun
        return colour + self._sun_colour * np.exp(self.spec.sun_sharpness * (cosine[:, None] - 1.0))

    @cached_property
    def sh_coefficients(self) -> Array:
        """(9, 3) order-2 SH projection, by Gauss-Legendre in cos θ and a uniform φ grid
        (exact for the polynomial part, converging fast on the smooth rest)."""
        nodes, weights = np.polynomial.legendre.leggauss(96)
        phi = (np.arange(192) + 0.5) * (2.0 * np.pi / 192)
        z = np.repeat(nodes, len(phi))
        r = np.sqrt(1.0 - z * z)
        p = np.tile(phi, len(nodes))
        directions = np.stack([r * np.cos(p), r * np.sin(p), z], axis=1)
        w = np.repeat(weights, len(phi)) * (2.0 * np.pi / len(phi))
        basis = sh_basis_order2(directions)
        return (basis * w[:, None]).T @ self.radiance(directions)

    def irradiance(self, normals: Array) -> Array:
        """The irradiance map's content: order-2 SH irradiance of this environment."""
        return convolved_irradiance(normals, self.sh_coefficients)

    def equirect_directions(self, width: int) -> Array:
        """(height, width, 3) directions at texel centres, height = width / 2."""
        height = max(width // 2, 1)
        u = (np.arange(width) + 0.5) / width
        v = (np.arange(height) + 0.5) / height
        phi = (u - 0.5) * 2.0 * np.pi
        theta = v * np.pi
        st, ct = np.sin(theta)[:, None], np.cos(theta)[:, None]
        return np.stack(np.broadcast_arrays(st * np.sin(phi), ct, st * np.cos(phi)), axis=-1).astype(
            np.float64
        )

    def cube_directions(self, size: int) -> Array:
        """(6, size, size, 3) unit directions at texel centres, faces in GL's order."""
        c = (np.arange(size) + 0.5) / size * 2.0 - 1.0
        tc, sc = np.meshgrid(c, c, indexing="ij")  # rows follow t, columns follow s
        one = np.ones_like(sc)
        faces = [
            (one, -tc, -sc),
            (-one, -tc, sc),
            (sc, one, tc),
            (sc, -one, -tc),
            (sc, -tc, one),
            (-sc, -tc, -one),
        ]
        stacked = np.stack([np.stack(f, axis=-1) for f in faces])
        return stacked / np.linalg.norm(stacked, axis=-1, keepdims=True)

    def texels(self, content: str = "radiance") -> NDArray[np.float32]:
        """The texture the student's shader samples: radiance or irradiance per texel."""
        spec = self.spec
        grid = (
            self.equirect_directions(spec.size)
            if spec.layout == "equirect"
            else self.cube_directions(spec.size)
        )
        flat = grid.reshape(-1, 3)
        values = self.radiance(flat) if content == "radiance" else self.irradiance(flat)
        return values.reshape((*grid.shape[:-1], 3)).astype(np.float32)


@lru_cache(maxsize=8)
def procedural_environment(spec: Environment) -> ProceduralEnvironment:
    return ProceduralEnvironment(spec)
