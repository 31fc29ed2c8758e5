"""`python -m app.worker`: start a queue worker (the tasks live in `app.grading.queue_worker`)."""

from __future__ import annotations

import os

from app.core.security import PRIVATE_UMASK
from app.grading.queue_worker import main

if __name__ == "__main__":
    os.umask(PRIVATE_UMASK)  # what the worker writes (images, a SQLite file) is its owner's only
    main()
