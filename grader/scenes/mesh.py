"""Meshes: the course's Wavefront OBJ loaded as the course program does, and a sphere.

The course program makes one vertex of each distinct (position, normal) pair of a
face corner; the bunny then has 26037 vertices.  The service ships a procedural
sphere as its default, since a sphere shows every normal direction the shader can meet.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from grader.errors import SceneError
from grader.scenes.model import Scene


@dataclass(frozen=True, eq=False)
class Mesh:
    name: str
    positions: NDArray[np.float32]  # (n, 3)
    normals: NDArray[np.float32]  # (n, 3), unit length
    triangles: NDArray[np.uint32]  # (m, 3)

    @property
    def vertex_count(self) -> int:
        return int(self.positions.shape[0])


def _obj_index(token: str, count: int) -> int:
    value = int(token)
    return value - 1 if value > 0 else count + value


def parse_obj(text: str, name: str = "mesh") -> Mesh:
    positions: list[list[float]] = []
    normals: list[list[float]] = []
    corner_ids: dict[tuple[int, int], int] = {}
    corners: list[tuple[int, int]] = []
    triangles: list[tuple[int, int, int]] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        parts = raw.split()
        if not parts:
            continue
        try:
            if parts[0] == "v":
                positions.append([float(p) for p in parts[1:4]])
            elif parts[0] == "vn":
                normals.append([float(p) for p in parts[1:4]])
            elif parts[0] == "f":
                face: list[int] = []
                for corner in parts[1:]:
                    fields = corner.split("/")
                    p = _obj_index(fields[0], len(positions))
                    n = _obj_index(fields[2], len(normals)) if len(fields) > 2 and fields[2] else -1
                    if not 0 <= p < len(positions) or n >= len(normals):
                        raise IndexError(corner)
                    key = (p, n)
                    if key not in corner_ids:
                        corner_ids[key] = len(corners)
                        corners.append(key)
                    face.append(corner_ids[key])
                triangles.extend((face[0], face[i], face[i + 1]) for i in range(1, len(face) - 1))
        except (ValueError, IndexError) as exc:
            raise SceneError(f"{name}: line {number} is not valid OBJ: {raw.strip()!r}") from exc
    if not triangles:
        raise SceneError(f"{name}: no faces")
    pos = np.array(positions, dtype=np.float64)
    corner_arr = np.array(corners, dtype=np.int64)
    vertex_pos = pos[corner_arr[:, 0]]
    tri = np.array(triangles, dtype=np.uint32)
    if (corner_arr[:, 1] < 0).any():
        vertex_normals = _smooth_normals(vertex_pos, tri)
        has = corner_arr[:, 1] >= 0
        if has.any():
            vertex_normals[has] = np.array(normals, dtype=np.float64)[corner_arr[has, 1]]
    else:
        vertex_normals = np.array(normals, dtype=np.float64)[corner_arr[:, 1]]
    lengths = np.linalg.norm(vertex_normals, axis=1, keepdims=True)
    vertex_normals = np.divide(vertex_normals, lengths, out=np.zeros_like(vertex_normals), where=lengths > 0)
    return Mesh(name, vertex_pos.astype(np.float32), vertex_normals.astype(np.float32), tri)


def _smooth_normals(positions: NDArray[np.float64], tri: NDArray[np.uint32]) -> NDArray[np.float64]:
    a, b, c = (positions[tri[:, i]] for i in range(3))
    face = np.cross(b - a, c - a)
    out = np.zeros_like(positions)
    for i in range(3):
        np.add.at(out, tri[:, i], face)
    return out


def load_obj(path: Path) -> Mesh:
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise SceneError(f"cannot read mesh {path}: {exc.strerror}") from exc
    return parse_obj(text, name=path.name)


@lru_cache(maxsize=8)
def icosphere(subdivisions: int = 4, radius: float = 0.5) -> Mesh:
    """A geodesic sphere: evenly spread normals, 10·4^k + 2 vertices."""
    t = (1.0 + 5.0**0.5) / 2.0
    verts = [
        (-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0),
        (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
        (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1),
    ]  # fmt: skip
    faces = [
        (0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
        (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
        (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
        (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1),
    ]  # fmt: skip
    points = [np.array(v, dtype=np.float64) / np.linalg.norm(v) for v in verts]
    for _ in range(subdivisions):
        midpoint: dict[tuple[int, int], int] = {}

        def middle(i: int, j: int, midpoint: dict[tuple[int, int], int] = midpoint) -> int:
            key = (min(i, j), max(i, j))
            if key not in midpoint:
                m = points[i] + points[j]
                points.append(m / np.linalg.norm(m))
                midpoint[key] = len(points) - 1
            return midpoint[key]

        refined = []
        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    unit = np.array(points)
    return Mesh(
        f"sphere{subdivisions}",
        (unit * radius).astype(np.float32),
        unit.astype(np.float32),
        np.array(faces, dtype=np.uint32),
    )


@lru_cache(maxsize=8)
def blob(subdivisions: int = 4, radius: float = 0.5, bumpiness: float = 0.12) -> Mesh:
    """A sphere with smooth bumps: its normals still cover every direction, and unlike a
    sphere it visibly turns in the animated preview, as the course's bunny does."""
    sphere = icosphere(subdivisions, 1.0)
    unit = sphere.normals.astype(np.float64)
    x, y, z = unit[:, 0], unit[:, 1], unit[:, 2]
    bumps = np.sin(3.0 * x + 1.0) * np.cos(2.0 * y - 0.5) * np.sin(4.0 * z + 0.3)
    positions = unit * (radius * (1.0 + bumpiness * bumps))[:, None]
    normals = _smooth_normals(positions, sphere.triangles)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return Mesh(
        f"blob{subdivisions}",
        positions.astype(np.float32),
        normals.astype(np.float32),
        sphere.triangles,
    )


def scene_mesh(scene: Scene, override: Path | None = None) -> Mesh:
    """The mesh a grade draws: the caller's OBJ if given, else the scene's own."""
    if override is not None:
        return load_obj(override)
    spec = scene.mesh
    if spec.kind == "sphere":
        return icosphere(spec.subdivisions, spec.radius)
    if spec.kind == "blob":
        return blob(spec.subdivisions, spec.radius, spec.bumpiness)
    if spec.path is None:
        raise SceneError(f"scene {scene.name}: an obj mesh needs a path")
    return load_obj(scene.folder / spec.path)


PROBE_DIRECTIONS = 256


def fibonacci_directions(count: int) -> NDArray[np.float64]:
    """`count` unit vectors spread evenly over the sphere."""
    i = np.arange(count) + 0.5
    z = 1 - 2 * i / count
    r = np.sqrt(1 - z * z)
    phi = np.pi * (1 + 5**0.5) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def probe_vertices(normals: NDArray[np.floating], count: int = PROBE_DIRECTIONS) -> NDArray[np.int64]:
    """The vertices the probes run on: the one whose normal is nearest each of `count`
    spread directions, so the fits see every part of the sphere the mesh covers at a
    tenth of the vertices (a rotation keeps them spread in eye space too)."""
    n = np.asarray(normals, dtype=np.float64)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    unit = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
    nearest = np.argmax(unit @ fibonacci_directions(count).T, axis=0)
    # np.unique's answer (sorted, each once) without np.unique, which imports numpy.ma on
    # first use: 20 to 40 ms of a new grading process's first verdict.
    chosen = np.zeros(len(n), dtype=bool)
    chosen[nearest] = True
    return np.flatnonzero(chosen).astype(np.int64)
