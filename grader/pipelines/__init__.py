"""Pipelines: capture a linked program's output, score it against the reference, diagnose, draw."""
