"""`python -m app.worker`: start a queue worker (the tasks live in `app.grading.queue_worker`)."""

from __future__ import annotations

from app.grading.queue_worker import main

if __name__ == "__main__":
    main()
