"""Headless OpenGL: the EGL context and shader compilation with the driver's full log.

moderngl reports a driver log only when compiling fails; warnings of a shader that
compiles are lost.  So each stage is first compiled through the GL entry points
directly (on moderngl's current context) to read its info log whatever the outcome,
and then linked through moderngl.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import itertools
import secrets
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import moderngl

from grader.errors import GLUnavailable, LinkFailed

_STAGES = {"vertex": 0x8B31, "fragment": 0x8B30}
_COMPILE_STATUS = 0x8B81
_INFO_LOG_LENGTH = 0x8B84


def create_gl_context() -> moderngl.Context:
    """A standalone OpenGL 4.1+ core context on EGL (llvmpipe here, a GPU where there is one)."""
    try:
        # moderngl's stub types `backend` wrongly as a dict.
        options: dict[str, Any] = {"standalone": True, "backend": "egl", "require": 410}
        context: moderngl.Context = moderngl.create_context(**options)
        return context
    except Exception as exc:  # moderngl raises bare Exception subclasses
        raise GLUnavailable(
            f"no headless OpenGL 4.1 context through EGL: {exc}. "
            "Install Mesa's EGL and llvmpipe (Debian: libegl1 libgl1-mesa-dri)."
        ) from exc


def gl_info(ctx: moderngl.Context) -> dict[str, str]:
    info: dict[str, Any] = ctx.info
    return {
        "gl_renderer": str(info.get("GL_RENDERER", "")),
        "gl_version": str(info.get("GL_VERSION", "")),
        "gl_vendor": str(info.get("GL_VENDOR", "")),
    }


@lru_cache(maxsize=1)
def _gl_library() -> ctypes.CDLL:
    for name in ("OpenGL", "GL"):
        found = ctypes.util.find_library(name)
        if found:
            lib = ctypes.CDLL(found)
            lib.glCreateShader.restype = ctypes.c_uint
            return lib
    raise GLUnavailable("libOpenGL/libGL not found")


@dataclass(frozen=True)
class StageLog:
    ok: bool
    log: str


_NONCE = itertools.count()
_RUN = secrets.token_hex(6)  # process ids repeat across runs; the cache outlives them


def uncached(source: str) -> str:
    """The source with a unique comment after its last line.

    Mesa's shader cache skips the compiler for a source it has seen and returns an
    empty info log, which would hide the warnings of a shader graded before.  A
    unique trailing comment defeats that cache only: the compiled code is the same,
    so the driver's cache of generated machine code still serves resubmissions, and
    no line number of the student's file moves.
    """
    return f"{source}\n// grader {_RUN}-{next(_NONCE)}\n"


def compile_stage(stage: str, source: str) -> StageLog:
    """Compile one stage on the current context and return its status and full info log."""
    gl = _gl_library()
    shader = gl.glCreateShader(_STAGES[stage])
    try:
        data = source.encode("utf-8")
        sources = (ctypes.c_char_p * 1)(data)
        lengths = (ctypes.c_int * 1)(len(data))
        gl.glShaderSource(shader, 1, sources, lengths)
        gl.glCompileShader(shader)
        status, length = ctypes.c_int(), ctypes.c_int()
        gl.glGetShaderiv(shader, _COMPILE_STATUS, ctypes.byref(status))
        gl.glGetShaderiv(shader, _INFO_LOG_LENGTH, ctypes.byref(length))
        buffer = ctypes.create_string_buffer(max(length.value, 1))
        gl.glGetShaderInfoLog(shader, max(length.value, 1), None, buffer)
        return StageLog(bool(status.value), buffer.value.decode("utf-8", errors="replace"))
    finally:
        gl.glDeleteShader(shader)


def link_program(
    ctx: moderngl.Context, shaders: dict[str, str], varyings: tuple[str, ...] = ()
) -> moderngl.Program:
    """Link compiled-clean stages; a failure raises `LinkFailed` with the linker's log."""
    try:
        return ctx.program(
            vertex_shader=shaders["vertex"],
            fragment_shader=shaders["fragment"],
            varyings=varyings,
        )
    except moderngl.Error as exc:
        raise LinkFailed(str(exc)) from exc
