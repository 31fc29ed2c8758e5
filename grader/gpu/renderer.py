"""Draw the scene with a program and read back what it computed.

Per-vertex values come from transform feedback (one point per vertex, rasterizer
off); images come from drawing the mesh's triangles into a float colour buffer, so
values above 1 survive for scoring.  The reference image is drawn through the same
rasterizer from reference per-vertex colours, so image differences come only from
the shader.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.errors import UniformError
from grader.gpu.textures import TEXTURE_ROLES, SceneTextures
from grader.scenes.frames import Frame
from grader.scenes.mesh import Mesh, probe_vertices
from grader.scenes.model import Scene

_PASS_THROUGH = """#version 410 core
layout (location = 0) in vec4 clip;
layout (location = 1) in vec3 colour;
out vec3 {output};
void main(void) {{ {output} = colour; gl_Position = clip; }}
"""
_ATLAS_COLUMNS = 4


def _column_major(matrix: NDArray[np.float64]) -> bytes:
    return np.ascontiguousarray(matrix.T, dtype="f4").tobytes()


@dataclass
class Captured:
    outputs: NDArray[np.float32]  # (frames, vertices, 3)
    positions: NDArray[np.float32]  # (frames, vertices, 4)
    # The diagnosis probes, run on the renderer's probe vertices only: (probes, m, 3).
    probe_outputs: NDArray[np.float32] | None = None
    extra: NDArray[np.float32] | None = None  # (frames, vertices, k): outputs after gl_Position


@dataclass
class ProgramArrays:
    """A program's vertex arrays: unindexed for transform feedback, indexed for images."""

    points: moderngl.VertexArray
    triangles: moderngl.VertexArray
    probe_points: moderngl.VertexArray | None = None  # indexed: the probe vertices only

    def release(self) -> None:
        self.points.release()
        self.triangles.release()
        if self.probe_points is not None:
            self.probe_points.release()


@dataclass
class _ReferenceSlot:
    clip: moderngl.Buffer
    colour: moderngl.Buffer
    vao: moderngl.VertexArray

    def release(self) -> None:
        self.vao.release()
        self.clip.release()
        self.colour.release()


def release_framebuffer(fbo: moderngl.Framebuffer) -> None:
    """A framebuffer and its attachments (releasing a framebuffer leaves them alive).

    A bound framebuffer is unbound first: moderngl rebinds the current framebuffer
    after making a new one, and rebinding a deleted name is GL_INVALID_OPERATION.
    """
    ctx = fbo.ctx
    if ctx.fbo is not None and ctx.fbo.glo == fbo.glo:
        ctx.detect_framebuffer(0).use()
    attachments = [*fbo.color_attachments, fbo.depth_attachment]
    fbo.release()
    for attachment in attachments:
        if attachment is not None:
            attachment.release()


class SceneRenderer:
    """GL resources for drawing one mesh of one scene; reused across submissions."""

    def __init__(
        self,
        ctx: moderngl.Context,
        scene: Scene,
        mesh: Mesh,
        size: tuple[int, int],
    ):
        self.ctx, self.scene, self.mesh, self.size = ctx, scene, mesh, size
        self.positions = ctx.buffer(mesh.positions.astype("f4").tobytes())
        self.normals = ctx.buffer(mesh.normals.astype("f4").tobytes())
        self.indices = ctx.buffer(mesh.triangles.astype("u4").tobytes())
        # Maps are made the first time a sampler asks for one, and counted.
        self.textures = SceneTextures(ctx, scene)
        self._slots: list[_ReferenceSlot] = []
        self._atlas_fbo: moderngl.Framebuffer | None = None

    # Made on first use: a per-pixel scene never captures per vertex, and a vertex
    # scene graded without images never draws captured colours.
    @cached_property
    def feedback(self) -> moderngl.Buffer:
        return self.ctx.buffer(reserve=self.mesh.vertex_count * 7 * 4 * 32)

    @cached_property
    def pass_through(self) -> moderngl.Program:
        fragment = self.scene.read_shader(self.scene.fixed_shaders["fragment"])
        return self.ctx.program(
            vertex_shader=_PASS_THROUGH.format(output=self.scene.output), fragment_shader=fragment
        )

    def release(self) -> None:
        """Every GL object this renderer made; it cannot draw afterwards."""
        for slot in self._slots:
            slot.release()
        self._slots.clear()
        if self._atlas_fbo is not None:
            release_framebuffer(self._atlas_fbo)
            self._atlas_fbo = None
        for made in ("pass_through", "feedback", "probe_index_buffer"):
            resource = self.__dict__.pop(made, None)
            if resource is not None:
                resource.release()
        for buffer in (self.positions, self.normals, self.indices):
            buffer.release()
        self.textures.release()

    def vertex_arrays(self, program: moderngl.Program, probes: bool = False) -> ProgramArrays:
        # A shader that ignores normals has no `nv`; one whose loop Mesa proved endless
        # has neither, everything after the loop dropped as unreachable.
        content = [
            (buffer, "3f", name)
            for buffer, name in ((self.positions, "pv"), (self.normals, "nv"))
            if name in program
        ]
        return ProgramArrays(
            points=self.ctx.vertex_array(program, content),
            triangles=self.ctx.vertex_array(program, content, index_buffer=self.indices),
            probe_points=(
                self.ctx.vertex_array(program, content, index_buffer=self.probe_index_buffer)
                if probes
                else None
            ),
        )

    @cached_property
    def probe_indices(self) -> NDArray[np.int64]:
        """The vertices the diagnosis probes run on (normals spread over the sphere)."""
        return probe_vertices(self.mesh.normals)

    @cached_property
    def probe_index_buffer(self) -> moderngl.Buffer:
        return self.ctx.buffer(self.probe_indices.astype("u4").tobytes())

    def set_uniforms(self, program: moderngl.Program, frame: Frame, only_sh: bool = False) -> None:
        """Write each uniform the scene feeds, if the linked program still has it (with
        `only_sh`, only the coefficients: the probes share one frame's matrices)."""
        values = {
            "model_view": lambda: _column_major(frame.model_view),
            "model_view_projection": lambda: _column_major(frame.mvp),
            "normal_matrix": lambda: _column_major(frame.normal_matrix),
        }
        unit = 0
        for name, role in self.scene.uniforms.items():
            if (only_sh and role != "sh") or name not in program:
                continue  # removed by the optimizer: not an error
            uniform = program[name]
            if not isinstance(uniform, moderngl.Uniform):
                continue
            try:
                if role in TEXTURE_ROLES:
                    self.textures.bind(role, unit)
                    uniform.value = unit
                    unit += 1
                elif role == "sh":
                    # The optimizer shortens an array to its last used element.
                    active = min(max(uniform.array_length, 1), len(frame.sh))
                    uniform.write(np.ascontiguousarray(frame.sh[:active], dtype="f4").tobytes())
                else:
                    uniform.write(values[role]())
            except (moderngl.Error, KeyError) as exc:
                raise UniformError(f"uniform {name}: {exc}") from exc

    def capture(
        self,
        program: moderngl.Program,
        frames: list[Frame],
        arrays: ProgramArrays,
        probes: list[Frame] | None = None,
        extra: int = 0,
    ) -> Captured:
        """Every frame over all vertices, then every probe over the probe vertices, into
        one buffer, read back once; `extra` more floats a vertex when the program captures
        more than its output and gl_Position (the loop sentinel)."""
        n = self.mesh.vertex_count
        width = 7 + extra
        stride = n * width * 4
        probes = probes or []
        m = len(self.probe_indices) if probes else 0
        size = stride * len(frames) + m * width * 4 * len(probes)
        if self.feedback.size < size:
            self.feedback.orphan(size)
        self._atlas(1).use()  # Mesa fails transform feedback with no framebuffer bound
        for i, frame in enumerate(frames):
            self.set_uniforms(program, frame)
            arrays.points.transform(self.feedback, mode=moderngl.POINTS, vertices=n, buffer_offset=i * stride)
        if probes:
            assert arrays.probe_points is not None
            for j, frame in enumerate(probes):
                # Probes differ from the first only in `sh` (one frame's matrices, replaced).
                same = j > 0 and frame.model_view is probes[0].model_view
                self.set_uniforms(program, frame, only_sh=same)
                offset = stride * len(frames) + j * m * width * 4
                arrays.probe_points.transform(
                    self.feedback, mode=moderngl.POINTS, vertices=m, buffer_offset=offset
                )
        # One read-back for all frames: each read waits for the GPU, so fewer is faster.
        data = np.frombuffer(self.feedback.read(size=size), dtype=np.float32)
        graded = data[: stride * len(frames) // 4].reshape(len(frames), n, width)
        probed = (
            data[stride * len(frames) // 4 :].reshape(len(probes), m, width)[:, :, :3] if probes else None
        )
        more = graded[:, :, 7:] if extra else None
        return Captured(graded[:, :, :3], graded[:, :, 3:7], probed, more)

    def capture_values(
        self, program: moderngl.Program, frame: Frame, arrays: ProgramArrays, components: int
    ) -> NDArray[np.float32]:
        """(vertices, components): what a program's captured varyings hold for one frame."""
        n = self.mesh.vertex_count
        out = self.ctx.buffer(reserve=n * components * 4)
        try:
            self._atlas(1).use()
            self.set_uniforms(program, frame)
            arrays.points.transform(out, mode=moderngl.POINTS, vertices=n)
            return np.frombuffer(out.read(), dtype=np.float32).reshape(n, components).copy()
        finally:
            out.release()

    def _atlas(self, tiles: int) -> moderngl.Framebuffer:
        """A framebuffer of `tiles` image-sized tiles, four to a row.

        Drawing every image of a grade into one framebuffer and reading it back once
        costs one wait for the rasterizer instead of one per image.
        """
        rows = -(-tiles // _ATLAS_COLUMNS)
        size = (self.size[0] * _ATLAS_COLUMNS, self.size[1] * rows)
        if self._atlas_fbo is None or self._atlas_fbo.size[1] < size[1]:
            if self._atlas_fbo is not None:
                release_framebuffer(self._atlas_fbo)
            self._atlas_fbo = self.ctx.framebuffer(
                color_attachments=[self.ctx.renderbuffer(size, components=4, dtype="f4")],
                depth_attachment=self.ctx.depth_renderbuffer(size),
            )
        return self._atlas_fbo

    def _reference_slot(self, k: int) -> _ReferenceSlot:
        while len(self._slots) <= k:
            n = self.mesh.vertex_count
            clip = self.ctx.buffer(reserve=n * 16)
            colour = self.ctx.buffer(reserve=n * 12)
            vao = self.ctx.vertex_array(
                self.pass_through,
                [(clip, "4f", "clip"), (colour, "3f", "colour")],
                index_buffer=self.indices,
            )
            self._slots.append(_ReferenceSlot(clip, colour, vao))
        return self._slots[k]

    def _draw_tiles(self, count: int, draw: Callable[[int], None]) -> list[NDArray[np.float32]]:
        """Clear an atlas, call draw(k) with tile k's viewport set, read it all back once."""
        fbo = self._atlas(count)
        self.render_tiles(fbo, count, draw)
        return self.read_tiles(fbo, count)

    def render_tiles(
        self,
        fbo: moderngl.Framebuffer,
        count: int,
        draw: Callable[[int], None],
        clear: tuple[float, float, float, float] | None = None,
    ) -> None:
        """Clear `fbo` and call draw(k) with tile k's viewport and the scene's GL state set."""
        fbo.use()
        r, g, b, a = clear or self.scene.clear_color
        # The atlas keeps the size of the largest grade it served: touch only the rows used.
        fbo.clear(r, g, b, a, depth=1.0, viewport=self._used(fbo, count))
        flags = moderngl.DEPTH_TEST if self.scene.depth_test else 0
        if self.scene.cull_face != "none":
            flags |= moderngl.CULL_FACE
            self.ctx.cull_face = self.scene.cull_face
        self.ctx.enable_only(flags)
        for k in range(count):
            self.ctx.viewport = self._tile(k)
            draw(k)

    def read_tiles(
        self, fbo: moderngl.Framebuffer, count: int, attachment: int = 0, channels: int = 3
    ) -> list[NDArray[np.float32]]:
        used = self._used(fbo, count)
        data = fbo.read(viewport=used, components=4, dtype="f4", attachment=attachment)
        atlas = np.frombuffer(data, dtype=np.float32).reshape(used[3], used[2], 4)
        return [self._cut(atlas, k, channels) for k in range(count)]

    def _used(self, fbo: moderngl.Framebuffer, count: int) -> tuple[int, int, int, int]:
        """The atlas rows that `count` tiles occupy, from the bottom (GL's origin)."""
        rows = -(-count // _ATLAS_COLUMNS)
        return (0, 0, fbo.size[0], min(fbo.size[1], rows * self.size[1]))

    def draw_images(
        self, program: moderngl.Program, arrays: ProgramArrays, frames: list[Frame]
    ) -> list[NDArray[np.float32]]:
        """What the course program's window shows for each frame: (h, w, 3) each."""

        def draw(k: int) -> None:
            self.set_uniforms(program, frames[k])
            arrays.triangles.render(moderngl.TRIANGLES)

        return self._draw_tiles(len(frames), draw)

    def draw_vertex_colours(
        self,
        clips: NDArray[np.floating],
        colours: NDArray[np.floating],
        tiles: Sequence[int] | None = None,
    ) -> list[NDArray[np.float32]]:
        """Images of per-vertex clip positions and colours, (frames, vertices, 4 | 3), drawn
        through a pass-through vertex shader and the scene's own fragment shader.

        For a vertex-stage assignment the student's image is this, drawn from the values
        transform feedback captured: the fixed fragment shader sees exactly what the
        student's vertex shader produced, and the reference goes the same way.  `tiles`
        places image k in atlas tile tiles[k] (default: k): the rasterizer's rounding
        depends on where in the atlas a tile lies, so an image drawn on its own comes out
        the same to the last bit only in the place it had when drawn with all others.
        """
        places = list(range(len(clips))) if tiles is None else list(tiles)
        # Upload every tile's vertices before the first draw: a buffer written while a
        # draw that reads it is pending makes the driver wait for that draw, once a tile.
        slots = {place: self._reference_slot(place) for place in places}
        for k, place in enumerate(places):
            slots[place].clip.write(np.ascontiguousarray(clips[k], dtype="f4").tobytes())
            slots[place].colour.write(np.ascontiguousarray(colours[k], dtype="f4").tobytes())

        def draw(place: int) -> None:
            if place in slots:
                slots[place].vao.render(moderngl.TRIANGLES)

        drawn = self._draw_tiles(max(places, default=-1) + 1, draw)
        return [drawn[place] for place in places]

    def _tile(self, index: int) -> tuple[int, int, int, int]:
        w, h = self.size
        return ((index % _ATLAS_COLUMNS) * w, (index // _ATLAS_COLUMNS) * h, w, h)

    def _cut(self, atlas: NDArray[np.float32], index: int, channels: int = 3) -> NDArray[np.float32]:
        x, y, w, h = self._tile(index)
        return atlas[y : y + h, x : x + w, :channels][::-1]  # GL rows start at the bottom
