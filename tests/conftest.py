"""Shared fixtures: the one place that creates GL contexts and engines.

Modelled on moderngl's own tests/conftest.py: one warm context for the session, and
every test that asks for `engine` gets it checked and reset around the test, so a
test that leaves a GL error, a GL object dropped without release, or changed
context state behind fails (or is cleaned up) where it happened, not three tests on.
"""

from __future__ import annotations

import gc
import os
from collections.abc import Callable, Iterator
from pathlib import Path

import moderngl
import pytest

from grader.engine import Engine
from grader.gpu.context import create_gl_context, gl_info

ROOT = Path(__file__).resolve().parent.parent
COURSE_DATA = ROOT.parent / "shared" / "ggsample10"  # the course's files, never committed
# Real light probes (their README says where each comes from); GRADER_TEST_SHARED names
# another folder holding probes/, for a checkout that is not beside ../shared.
PROBE_DATA = Path(os.environ.get("GRADER_TEST_SHARED") or ROOT.parent / "shared") / "probes"


# The services tests that mostly wait (outages, leases, killed workers, per-client caps:
# about 600 of the 706 s the 136 services tests took one after another), in two lanes
# of their own beside a third that holds the rest, balanced by `--durations`: 463 s
# for the three lanes at once (`-m services -n 3`, load 6 to 18); test_storage_faults
# moved to the third lane when a full run gave lane a 734 s, b 629 s, the rest 255 s,
# and test_queue_backend too, since its tests grade on that lane's session worker
# (`scaled`), which a lane of their own started a second time.  Three, not four: each
# lane's apps and workers hold PostgreSQL connections, and a stock server allows 100;
# three lanes peaked at 81 (`pg_stat_activity`, every 0.5 s), as two did.
_SERVICE_LANES = {
    "tests/app/scale/test_queue_fairness.py": "services-waits-a",
    "tests/app/scale/test_queue_lti.py": "services-waits-a",
    "tests/app/scale/test_queue_delivery.py": "services-waits-b",
    "tests/app/scale/test_queue_storage_faults.py": "services-waits-b",
    "tests/app/scale/test_publish_gate.py": "services-waits-b",
}
# The groups a process is given first.  pytest-xdist hands groups out by their number of
# tests, most first, which put the waiting lanes (a few tests, several minutes each)
# last: in a full run lane a began at 1,002 s of 1,600 and its waits were the run's tail.
# Begun first, they wait while the other processes keep both cores busy (pyproject
# turns xdist's own ordering off: `--no-loadscope-reorder`; this one replaces it).
_FIRST = ("services-waits-b", "services-waits-a", "services")


def _group(item: pytest.Item) -> str:
    path = item.nodeid.split("::")[0]
    return _SERVICE_LANES.get(path, "services") if item.get_closest_marker("services") else path


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Which tests pytest-xdist keeps in one process (`--dist loadgroup`): a test file's
    tests stay together, so a module's live server or browser is started once; the
    tests on PostgreSQL, Redis or RabbitMQ (marked `services`) run in three lanes
    (`_SERVICE_LANES`), each one test after another, since four processes' web apps and
    queue workers at once held more connections than a stock PostgreSQL allows.

    In an xdist worker the groups are put in the order they are handed out: `_FIRST`,
    then the others by their number of tests, most first (every worker sorts the same
    collection the same way, as xdist requires)."""
    groups = {id(item): _group(item) for item in items}
    for item in items:
        item.add_marker(pytest.mark.xdist_group(groups[id(item)]))
    if not os.environ.get("PYTEST_XDIST_WORKER"):
        return  # one process: the files' own order (a package's browser is started once)
    sizes: dict[str, int] = {}
    for group in groups.values():
        sizes[group] = sizes.get(group, 0) + 1
    rank = {group: k for k, group in enumerate(_FIRST)}
    items.sort(key=lambda item: (rank.get(groups[id(item)], len(_FIRST)), -sizes[groups[id(item)]]))


@pytest.fixture(scope="session")
def warm_engine() -> Iterator[Engine]:
    """The session's engine, its context collecting GL objects dropped unreleased.

    For module-scoped fixtures; a test asks for `engine`, which checks around it.
    """
    ctx = create_gl_context()
    ctx.gc_mode = "context_gc"  # an object garbage-collected before release() lands in ctx.objects
    with Engine(ctx) as engine:
        yield engine
    ctx.release()


def collect_dropped(ctx: moderngl.Context) -> list[str]:
    """The GL objects garbage-collected without release() since the last call, released now.

    moderngl's "context_gc" mode queues every collected object, released or not; a
    released one is an InvalidObject by then.
    """
    gc.collect()
    dropped = []
    while ctx.objects:
        made = ctx.objects.popleft()
        if type(made).__name__ != "InvalidObject":
            dropped.append(type(made).__name__)
            made.release()
    return dropped


def _reset(ctx: moderngl.Context) -> None:
    """The state a test may change, back to moderngl's defaults."""
    ctx.enable_only(moderngl.NOTHING)
    ctx.cull_face = "back"
    ctx.detect_framebuffer(0).use()


@pytest.fixture()
def engine(warm_engine: Engine) -> Iterator[Engine]:
    ctx = warm_engine.ctx
    assert ctx.error == "GL_NO_ERROR", "a GL error was left by an earlier test"
    yield warm_engine
    error = ctx.error
    dropped = collect_dropped(ctx)
    _reset(ctx)
    assert error == "GL_NO_ERROR"
    assert dropped == [], "GL objects were dropped without release()"


@pytest.fixture(scope="session")
def bunny_path() -> Path:
    path = COURSE_DATA / "bunny.obj"
    if not path.exists():
        pytest.skip("the course's bunny.obj is not beside the checkout (../shared/ggsample10)")
    return path


def gpu_available() -> bool:
    """True when the engine's context runs on real hardware rather than llvmpipe."""
    ctx = create_gl_context()
    try:
        renderer = gl_info(ctx)["gl_renderer"].lower()
    finally:
        ctx.release()
    return not any(soft in renderer for soft in ("llvmpipe", "softpipe", "swrast", "lavapipe"))


@pytest.fixture()
def gl_dropped() -> Callable[[moderngl.Context], list[str]]:
    """`collect_dropped`, for tests that run a context of their own in "context_gc" mode."""
    return collect_dropped
