"""Start the grading workers' fork server early, so it imports the engine while the
caller is still importing and reading its own inputs.

The fork server (`multiprocessing`'s, one per process) imports `grader.engine` before
it forks the first worker, and `WorkerPool` waits for that.  A new process that will
grade (`python -m grader grade`) starts it first: on two cores the fork server's
import then runs beside the command line's own (the report, the scene catalog), where
it ran after them before (docs/engine-bench.md, the cold start).  This module imports
only the standard library, so starting it costs nothing that would delay it.
"""

from __future__ import annotations

import multiprocessing
from multiprocessing import forkserver

# What every worker needs, imported once in the fork server (threadpoolctl, with which a
# worker holds BLAS to one thread, took 40 ms to import in each worker at load 10).
ENGINE_MODULES = ["grader.engine", "threadpoolctl"]


def start_fork_server() -> None:
    """Start the fork server (preloading the engine) now; WorkerPool finds it running."""
    multiprocessing.get_context("forkserver").set_forkserver_preload(ENGINE_MODULES)
    forkserver.ensure_running()
