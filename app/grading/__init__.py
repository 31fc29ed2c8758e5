"""Who grades, and how a stored submission becomes a stored grade.

`store` is the one way a job is graded, stored and drawn (`StoredGrading`); the local
runner (`runner`, threads over the engine's pool in the web process) and the queue
worker (`queue_worker`, a Celery process) both call it.  `queue` is the web side of the
queue backend: it publishes job ids and waits by reading the database.
"""
