"""Grading in worker processes, so a runaway or crashing shader never takes the caller with it."""
