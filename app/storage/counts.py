"""A batch's items counted by state: the one declaration of these counts.

The repository counts them; the API's progress (`app.api.schemas.BatchProgress`) and the
instructor's list (`BatchSummary`) extend the model with the batch's own fields.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class BatchCounts(BaseModel):
    """A batch's items counted by state: the one declaration of these counts (the API's
    progress and the instructor's list extend it)."""

    model_config = ConfigDict(frozen=True)

    status: Literal["queued", "running", "done"] = Field(description="queued, running or done")
    total: int
    queued: int
    running: int
    done: int
    passed: int
    failed: int
    not_graded: int = Field(0, description="done, but the service failed on them: neither passed nor failed")

    @classmethod
    def counted(
        cls, total: int, queued: int, running: int, done: int, passed: int, failed: int, not_graded: int = 0
    ) -> BatchCounts:
        """The counts, with the status they mean."""
        status: Literal["queued", "running", "done"] = (
            "done" if done >= total else "running" if running or done else "queued"
        )  # the values of STATE_DONE, STATE_RUNNING and STATE_QUEUED
        return cls(
            status=status, total=total, queued=queued, running=running, done=done,
            passed=passed, failed=failed, not_graded=not_graded,
        )  # fmt: skip
