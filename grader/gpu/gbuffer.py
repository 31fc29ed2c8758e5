"""Per-pixel capture: the student's fragment shader's image and a G-buffer beside it.

For a fragment-stage assignment the fixed vertex shader feeds the student's shader
an eye-space normal and position.  A G-buffer pass draws the same mesh through the
same fixed vertex shader into two float attachments (normal with a coverage flag,
position), so the reference reads, pixel for pixel, exactly the interpolated values
the student's shader received.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.gpu.renderer import ProgramArrays, SceneRenderer, release_framebuffer
from grader.scenes.frames import Frame

_GBUFFER_FRAGMENT = """#version 410 core
in vec3 {normal};
in vec4 {position};
layout (location = 0) out vec4 g_normal;
layout (location = 1) out vec4 g_position;
void main(void) {{ g_normal = vec4({normal}, 1.0); g_position = {position}; }}
"""


@dataclass
class GBufferTile:
    mask: NDArray[np.bool_]  # (h, w): pixels the mesh covers
    normals: NDArray[np.float64]  # (covered, 3), as interpolated
    positions: NDArray[np.float64]  # (covered, 4)


class PixelRenderer(SceneRenderer):
    @cached_property
    def gbuffer_program(self) -> moderngl.Program:
        spec = self.scene.gbuffer
        assert spec is not None  # the scene's validator demands one for per-pixel grading
        return self.ctx.program(
            vertex_shader=self.scene.read_shader(self.scene.fixed_shaders["vertex"]),
            fragment_shader=_GBUFFER_FRAGMENT.format(normal=spec.normal, position=spec.position),
        )

    @cached_property
    def _gbuffer_arrays(self) -> ProgramArrays:
        return self.vertex_arrays(self.gbuffer_program)

    def _gbuffer_fbo(self, tiles: int) -> moderngl.Framebuffer:
        colour = self._atlas(tiles)  # the same tile layout as the images
        size = colour.size
        current = getattr(self, "_gbuffer", None)
        if current is None or current.size != size:
            if current is not None:
                release_framebuffer(current)
            self._gbuffer: moderngl.Framebuffer = self.ctx.framebuffer(
                color_attachments=[self.ctx.renderbuffer(size, components=4, dtype="f4") for _ in range(2)],
                depth_attachment=self.ctx.depth_renderbuffer(size),
            )
        return self._gbuffer

    def release(self) -> None:
        arrays = self.__dict__.pop("_gbuffer_arrays", None)
        if arrays is not None:
            arrays.release()
        program = self.__dict__.pop("gbuffer_program", None)
        if program is not None:
            program.release()
        framebuffer = self.__dict__.pop("_gbuffer", None)
        if framebuffer is not None:
            release_framebuffer(framebuffer)
        super().release()

    def gbuffer(self, frames: Sequence[Frame]) -> list[GBufferTile]:
        program, arrays = self.gbuffer_program, self._gbuffer_arrays

        def draw(k: int) -> None:
            self.set_uniforms(program, frames[k])
            arrays.triangles.render(moderngl.TRIANGLES)

        fbo = self._gbuffer_fbo(len(frames))
        self.render_tiles(fbo, len(frames), draw, clear=(0.0, 0.0, 0.0, 0.0))
        normals = self.read_tiles(fbo, len(frames), attachment=0, channels=4)
        positions = self.read_tiles(fbo, len(frames), attachment=1, channels=4)
        tiles = []
        for n, p in zip(normals, positions, strict=True):
            mask = n[:, :, 3] > 0.5
            tiles.append(GBufferTile(mask, n[mask][:, :3].astype(np.float64), p[mask].astype(np.float64)))
        return tiles

    def draw_frames(
        self,
        program: moderngl.Program,
        arrays: ProgramArrays,
        frames: Sequence[Frame],
        dark: frozenset[int] = frozenset(),
    ) -> list[NDArray[np.float32]]:
        """The student's images; tiles in `dark` are drawn with every map black."""
        return self._draw_student(program, arrays, frames, dark, cut=False)[0]

    def draw_frames_and_cuts(
        self,
        program: moderngl.Program,
        arrays: ProgramArrays,
        frames: Sequence[Frame],
        dark: frozenset[int] = frozenset(),
    ) -> tuple[list[NDArray[np.float32]], list[NDArray[np.float32]]]:
        """The images of a program that carries the loop sentinel, and its second output
        per pixel, (h, w) each (grader.source.loops: > 0.5 where a loop was cut).  Drawn
        into the G-buffer's two attachments, which have the atlas's layout."""
        return self._draw_student(program, arrays, frames, dark, cut=True)

    def _draw_student(
        self,
        program: moderngl.Program,
        arrays: ProgramArrays,
        frames: Sequence[Frame],
        dark: frozenset[int],
        cut: bool,
    ) -> tuple[list[NDArray[np.float32]], list[NDArray[np.float32]]]:
        roles = {role for role in self.scene.uniforms.values()}

        def draw(k: int) -> None:
            self.textures.dark = roles if k in dark else set()
            self.set_uniforms(program, frames[k])
            arrays.triangles.render(moderngl.TRIANGLES)

        try:
            if not cut:
                return self._draw_tiles(len(frames), draw), []
            fbo = self._gbuffer_fbo(len(frames))
            # The scene's clear colour, as in the images: the second output is read only
            # where the mesh covers a pixel (its G-buffer mask).
            self.render_tiles(fbo, len(frames), draw)
            images = self.read_tiles(fbo, len(frames))
            cuts = [tile[:, :, 0] for tile in self.read_tiles(fbo, len(frames), attachment=1, channels=1)]
            return images, cuts
        finally:
            self.textures.dark = set()
