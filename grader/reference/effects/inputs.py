"""What effects read: per-point shading inputs, each computed on first use and counted.

A "point" is a vertex (per-vertex grading) or a covered pixel (per-pixel grading).
Every quantity is a cached property that is counted (`grader.meter`) when computed, and
maps are requested and sampled through methods that count too, so a test can prove
that a scene never paid for an input none of its effects asked for.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from grader.meter import count
from grader.scenes.environment import ProceduralEnvironment, procedural_environment
from grader.scenes.frames import Frame
from grader.scenes.mesh import Mesh
from grader.scenes.model import Environment
from grader.sh.slide import slide_polynomials, unit_normals

Array = NDArray[np.float64]


class ShadingInputs:
    """Eye-space quantities at a set of points of one frame.

    Subclasses say where normals and positions come from; everything derived from
    them (view and reflection vectors) and every map access is defined once, here.
    """

    def __init__(self, frame: Frame) -> None:
        self.frame = frame

    @property
    def count(self) -> int:
        raise NotImplementedError

    def _normals(self) -> Array:
        raise NotImplementedError

    def _positions(self) -> Array:
        raise NotImplementedError

    @cached_property
    def eye_normals(self) -> Array:
        count("eye_normals")
        return unit_normals(self._normals())

    @cached_property
    def slide_polynomials(self) -> Array:
        """The slide's polynomials of the eye-space normal (`grader.sh.slide`): part of
        the geometry, so a hidden set shaded at a course frame's angle reuses them."""
        return slide_polynomials(self.eye_normals)

    @cached_property
    def eye_positions(self) -> Array:
        """(n, 4) homogeneous eye-space positions."""
        count("eye_positions")
        return self._positions()

    @cached_property
    def view_vectors(self) -> Array:
        """Unit vectors from the point towards the eye, which sits at the eye-space origin."""
        count("view_vectors")
        p = self.eye_positions
        return unit_normals(-p[:, :3] / p[:, 3:4])

    @cached_property
    def reflection_vectors(self) -> Array:
        """r = 2 (n·v) n − v: the direction a mirror sends the view vector to."""
        count("reflection_vectors")
        n, v = self.eye_normals, self.view_vectors
        return 2.0 * np.einsum("ij,ij->i", n, v)[:, None] * n - v

    @cached_property
    def sh_coefficients(self) -> Array:
        count("sh_coefficients")
        return self.frame.coefficients

    def environment(self, spec: Environment) -> ProceduralEnvironment:
        """The scene's environment, made (or fetched from the cache) on first request."""
        count("map_load")
        return procedural_environment(spec)

    def radiance(self, spec: Environment, directions: Array) -> Array:
        """The environment's radiance in each direction (the reflection map's content)."""
        count("map_samples", len(directions))
        return self.environment(spec).radiance(directions)

    def irradiance(self, spec: Environment, normals: Array) -> Array:
        """The environment's irradiance map at each normal."""
        count("irradiance_map_samples", len(normals))
        return self.environment(spec).irradiance(normals)


# The cached properties that depend on the mesh and the frame's matrices only.
_GEOMETRY = (
    "eye_normals",
    "slide_polynomials",
    "eye_positions",
    "view_vectors",
    "reflection_vectors",
    "model_normals",
    "clip_positions",
)


class VertexInputs(ShadingInputs):
    """The mesh's vertices under one frame's matrices."""

    def __init__(self, mesh: Mesh, frame: Frame) -> None:
        super().__init__(frame)
        self.mesh = mesh

    @property
    def count(self) -> int:
        return self.mesh.vertex_count

    def _normals(self) -> Array:
        return self.mesh.normals.astype(np.float64) @ self.frame.normal_matrix[:3, :3].T

    def _positions(self) -> Array:
        return self._homogeneous() @ self.frame.model_view.T

    def _homogeneous(self) -> Array:
        return np.hstack([self.mesh.positions.astype(np.float64), np.ones((self.count, 1))])

    def shaded_with(self, frame: Frame) -> VertexInputs:
        """These vertices shaded with another frame's coefficients (a hidden set shown at
        a course set's angle): what is computed of the geometry is shared, not computed
        again, so only the coefficients' part of the reference is new.  A frame under
        other matrices gets inputs of its own."""
        twin = VertexInputs(self.mesh, frame)
        same_matrices = np.array_equal(frame.model_view, self.frame.model_view) and np.array_equal(
            frame.projection, self.frame.projection
        )
        if same_matrices:
            for name in _GEOMETRY:
                if name in self.__dict__:
                    twin.__dict__[name] = self.__dict__[name]
        return twin

    @cached_property
    def model_normals(self) -> Array:
        count("model_normals")
        return unit_normals(self.mesh.normals.astype(np.float64))

    @cached_property
    def clip_positions(self) -> Array:
        count("clip_positions")
        return self._homogeneous() @ self.frame.mvp.T


class PixelInputs(ShadingInputs):
    """The covered pixels of one frame, as a G-buffer pass through the fixed vertex
    shader left them: the interpolated eye-space normal (n, 3), not unit, and the
    eye-space position (n, 4) of each."""

    def __init__(self, frame: Frame, normals: Array, positions: Array) -> None:
        super().__init__(frame)
        self.normals, self.positions = normals, positions

    @property
    def count(self) -> int:
        return len(self.normals)

    def _normals(self) -> Array:
        return self.normals

    def _positions(self) -> Array:
        return self.positions
