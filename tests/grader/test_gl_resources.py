"""Every GL object a grade makes is released: the per-submission ones when the grade
ends, the engine's cached ones when the engine closes.

The context runs in moderngl's "context_gc" mode, where an object garbage-collected
without release() is queued on `ctx.objects`; `gl_dropped` collects and names them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import replace

import moderngl
import pytest

from grader import GradeConfig, load_scene
from grader.engine import Engine
from grader.gpu.context import create_gl_context

Dropped = Callable[[moderngl.Context], list[str]]
WRONG = b"""#version 410 core
uniform mat4 mw, mc, mg;
uniform vec3 sh[10];
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
out vec3 idiff;
void main(void) { idiff = sh[0] * 0.5; gl_Position = mc * pv; }
"""


@pytest.fixture()
def ctx(warm_engine: Engine) -> Iterator[moderngl.Context]:
    made = create_gl_context()  # made current: the session's context no longer is
    made.gc_mode = "context_gc"
    yield made
    made.release()
    warm_engine.ctx.__enter__()  # current again, for the tests that follow


def _source(scene: str) -> bytes:
    found = load_scene(scene)
    return found.read_shader(found.reference_shader).encode()


def test_the_check_sees_an_object_dropped_without_release(ctx: moderngl.Context, gl_dropped: Dropped) -> None:
    ctx.buffer(reserve=16)  # dropped at once
    released = ctx.buffer(reserve=16)
    released.release()
    assert gl_dropped(ctx) == ["Buffer"]


def test_grades_release_their_objects_and_close_releases_the_engines(
    ctx: moderngl.Context, gl_dropped: Dropped
) -> None:
    engine = Engine(ctx)
    config = GradeConfig(hidden_sets=1)
    pixel = replace(config, scene="irradiance-reflection-cube")
    for data, chosen in (
        (_source("ggsample10"), config),
        (WRONG, config),  # failing: probes, mistake models, pictures
        (b"#version 410 core\nvoid main(void) { x }\n", config),  # compile error
        (_source("ggsample10"), replace(config, image_size=(640, 480))),  # a second renderer
        (_source(pixel.scene), pixel),
    ):
        assert engine.grade(data, "s.vert", chosen).report.status in ("graded", "compile_error")
    assert engine.preview(_source("ggsample10"), config) is not None
    assert ctx.error == "GL_NO_ERROR"
    assert gl_dropped(ctx) == []  # each grade's program and vertex arrays were released
    engine.close()
    del engine
    assert gl_dropped(ctx) == []  # renderers, buffers, framebuffers, their attachments, textures


def test_a_closed_engine_released_what_it_cached(ctx: moderngl.Context, gl_dropped: Dropped) -> None:
    """The negative of the test above: without close(), the cached objects are dropped."""
    engine = Engine(ctx)
    engine.grade(_source("ggsample10"), "s.vert", GradeConfig(hidden_sets=0))
    del engine
    assert "Buffer" in gl_dropped(ctx)
