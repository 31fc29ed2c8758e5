"""Helpers of the tests, importable as `tests.utils.*` (the tests are a package).

`web`: settings of a test app, a live uvicorn server, waiting for a batch; `stored`:
submissions' states read from the database in one snapshot; `scaled`: the local
PostgreSQL/Redis/RabbitMQ servers, queue workers as processes; `waiting`: wait on a
condition instead of sleeping for a guessed time; `probes`: light probes synthesized
from coefficients in every layout, from the written conventions; `heavy`: the worst
inputs known for the pages' highlighting, diff and similarity.
"""
