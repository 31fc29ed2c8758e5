"""The web service around the grading engine: upload pages, REST for instructors and CI.

Thin on purpose: routes, settings, storage and pages.  Grading happens in the
engine's worker processes (`grader.WorkerPool`), never on the event loop.
"""
