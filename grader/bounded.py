"""Run one function in a child process under a wall-clock and a memory limit.

Some work grows with input that someone else chose: a light probe's decoder, a lexer
or a diff on a student's file, the similarity of a whole class.  A thread cannot be
stopped at a bound (and pure Python in a thread still holds the GIL the web process's
event loop needs); a child process can be killed.  So the function runs in a child that
first limits its own address space (RLIMIT_AS), the caller waits at most `timeout_s`
and kills it after that.  The grading pool (grader.isolation.pool) keeps warm engines
for many jobs; this is its one-shot sibling, for jobs that need no GL context (a light
probe's projection, grader.probes.projection; the app's lexer, diffs and similarity),
and both limit a child's memory the same way (`limit_own_memory`).

What comes back is the function's result, the exception it raised (raised again here),
or a `BoundExceeded` whose `kind` says which bound was hit: "timeout", "too_large" (the
child ran out of its memory) or "crashed" (it died without an answer).
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import pickle
import resource
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar, cast

from grader.errors import BoundExceeded

T = TypeVar("T")


@dataclass(frozen=True)
class ChildLimits:
    timeout_s: float = 120.0
    memory_limit_mb: int | None = 4096  # address space of the child; None: no limit
    start_method: str = "forkserver"  # never plain fork: the caller has threads


def limit_own_memory(memory_limit_mb: int | None) -> None:
    """Limit this process's address space (RLIMIT_AS) to `memory_limit_mb` MiB (None: no
    limit): the first thing every limited child does, a bounded job's here and a grading
    worker's (grader.isolation.pool), so that an allocation past it raises MemoryError
    or ends the child, never the machine's memory."""
    if memory_limit_mb:
        limit = memory_limit_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _child_main(
    conn: multiprocessing.connection.Connection,
    target: Callable[..., Any],
    args: tuple[Any, ...],
    memory_limit_mb: int | None,
) -> None:
    limit_own_memory(memory_limit_mb)
    try:
        conn.send(("ok", target(*args)))
    except MemoryError:
        conn.send(("too_large", f"it needs more than {memory_limit_mb} MiB"))
    except Exception as exc:  # the target's own failure: the caller sees it as raised
        conn.send(("raised", _portable(exc)))
    finally:
        conn.close()


def _portable(exc: Exception) -> Exception:
    """`exc` if it survives the pipe both ways (an exception whose __init__ takes other
    arguments than its args pickles, then fails to unpickle), else a RuntimeError naming it."""
    try:
        pickle.loads(pickle.dumps(exc))
    except Exception:  # any failure of either direction: fall back to the text
        return RuntimeError(f"{type(exc).__name__}: {exc}")
    return exc


def run_bounded(target: Callable[..., T], *args: Any, limits: ChildLimits | None = None) -> T:
    """`target(*args)` computed in a child process; blocking (call it from a thread).

    `target`, its arguments and its result cross a pipe: module-level functions and
    picklable values only."""
    limits = limits or ChildLimits()
    mp: Any = multiprocessing.get_context(limits.start_method)  # typeshed lacks Process on BaseContext
    receiver, sender = mp.Pipe(duplex=False)
    child = mp.Process(target=_child_main, args=(sender, target, args, limits.memory_limit_mb), daemon=True)
    child.start()
    sender.close()
    try:
        if not receiver.poll(limits.timeout_s):
            raise BoundExceeded("timeout", f"it took longer than {limits.timeout_s:g} s")
        try:
            kind, payload = receiver.recv()
        except (EOFError, OSError):
            child.join(timeout=5)
            stopped = f"the child process stopped (exit code {child.exitcode})"
            raise BoundExceeded("crashed", stopped) from None
    finally:
        if child.is_alive():
            child.kill()
        child.join(timeout=5)
        receiver.close()
    if kind == "ok":
        return cast(T, payload)
    if kind == "raised":
        raise payload
    raise BoundExceeded(kind, payload)
