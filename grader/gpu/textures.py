"""The environment as the student's shader receives it: float textures, made on demand.

A texture is generated and uploaded the first time a uniform asks for its role, so a
scene whose shaders sample no map never makes one.  Filtering is bilinear without
mipmaps: a mirror's reflection vector changes fast across pixels near the
silhouette, where a mip level chosen from derivatives would blur the map by an
amount the per-pixel reference could only imitate, not compute; without mipmaps the
only difference left is the texture's discretisation (measured in docs/scenes.md).
"""

from __future__ import annotations

import moderngl
import numpy as np

from grader.errors import SceneError
from grader.meter import count
from grader.scenes.environment import procedural_environment
from grader.scenes.model import Scene

# Roles a scene's `uniforms` may give a sampler, and what its texture holds.
TEXTURE_ROLES = {"environment": "radiance", "irradiance_map": "irradiance"}
_SEAMLESS_CUBE = 0x884F  # GL_TEXTURE_CUBE_MAP_SEAMLESS: filter across cube faces

Texture = moderngl.Texture | moderngl.TextureCube


class SceneTextures:
    """The textures of one scene on one context; `dark` roles bind an all-black map
    instead (the diagnosis's probe for a shader that ignores the map)."""

    def __init__(self, ctx: moderngl.Context, scene: Scene) -> None:
        self.ctx, self.scene = ctx, scene
        self._made: dict[str, Texture] = {}
        self._black: Texture | None = None
        self.dark: set[str] = set()

    def bind(self, role: str, unit: int) -> None:
        texture = self._black_texture() if role in self.dark else self._texture(role)
        texture.use(unit)
        count(f"texture_binds:{role}")

    def _texture(self, role: str) -> Texture:
        if role not in self._made:
            self._made[role] = self._make(self._texels(role))
            count(f"texture_uploads:{role}")
        return self._made[role]

    def _texels(self, role: str) -> np.ndarray:
        spec = self.scene.environment
        if spec is None or role not in TEXTURE_ROLES:
            raise SceneError(f"scene {self.scene.name}: no texture for the uniform role {role!r}")
        count("map_load")
        return procedural_environment(spec).texels(TEXTURE_ROLES[role])

    def _black_texture(self) -> Texture:
        if self._black is None:
            cube = self.scene.environment is not None and self.scene.environment.layout == "cube"
            shape = (6, 1, 1, 3) if cube else (1, 1, 3)
            self._black = self._make(np.zeros(shape, dtype=np.float32))
        return self._black

    def _make(self, texels: np.ndarray) -> Texture:
        data = np.ascontiguousarray(texels, dtype="f4").tobytes()
        texture: Texture
        if texels.ndim == 4:  # six faces
            self.ctx.enable_direct(_SEAMLESS_CUBE)
            texture = self.ctx.texture_cube((texels.shape[2], texels.shape[1]), 3, data, dtype="f4")
        else:
            texture = self.ctx.texture((texels.shape[1], texels.shape[0]), 3, data, dtype="f4")
            texture.repeat_x, texture.repeat_y = True, False  # longitude wraps, latitude clamps
        texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
        return texture

    def release(self) -> None:
        for texture in [*self._made.values(), *([self._black] if self._black else [])]:
            texture.release()
        self._made.clear()
        self._black = None
