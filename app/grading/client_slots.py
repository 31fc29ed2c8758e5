"""Grading slots per client shared by every web process (`GRADER_MAX_ACTIVE_PER_CLIENT`
on the queue backend).

Each web process keeps its own fair line (app.grading.fair_queue), so a cap counted in
that process alone lets one client have a job out from every web process at once.  The
slots live in Redis instead: one sorted set per client, its members the submission ids
out for grading, each scored by the moment its lease ends.  A web process takes a slot
before it publishes a job, renews the leases of its jobs while they grade, and gives
the slot back when the database says the job is done.  A process that dies stops
renewing, so its slots end with their lease (`lease_s`) and nobody waits for ever.

Taking a slot is one Lua script (drop the ended leases, count, add), so two web
processes cannot both take the last one; Redis's own clock scores the leases, so the
web machines' clocks need not agree.  `limits` (the rate limiter's library) counts
requests in windows and cannot hold a slot until a job ends; nothing else in the
package lists does this, and the script is eleven lines.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable
from typing import Any

log = logging.getLogger("app.queue")

# KEYS[1]: the client's set; ARGV: cap, lease in seconds, submission id.  1 if the slot
# is held now (taken or renewed), 0 if the client already has `cap` jobs out.
_TAKE = """
local t = redis.call('TIME')
local now = tonumber(t[1]) + tonumber(t[2]) / 1000000
local lease = tonumber(ARGV[2])
redis.call('ZREMRANGEBYSCORE', KEYS[1], '-inf', now)
if not redis.call('ZSCORE', KEYS[1], ARGV[3]) and redis.call('ZCARD', KEYS[1]) >= tonumber(ARGV[1]) then
  return 0
end
redis.call('ZADD', KEYS[1], now + lease, ARGV[3])
redis.call('PEXPIRE', KEYS[1], math.ceil(lease * 1000))
return 1
"""


class SharedClientSlots:
    """At most `cap` jobs of one client out for grading, across all web processes."""

    def __init__(self, redis_url: str, prefix: str, cap: int, lease_s: float) -> None:
        import redis  # the `scale` extra

        self._redis: Any = redis.Redis.from_url(redis_url, socket_timeout=2.0, socket_connect_timeout=2.0)
        self._take: Any = self._redis.register_script(_TAKE)
        self.prefix = prefix
        self.cap = max(1, cap)
        self.lease_s = lease_s

    def key(self, client: str) -> str:
        return f"{self.prefix}.slots.{client}"

    def take(self, client: str, submission_id: str) -> bool:
        """Take (or renew) a slot for this job; True if it may be published now.

        If Redis cannot be reached the job is let through: grading goes on, only the
        cap across processes is lost until Redis answers again (each process still
        holds its own)."""
        try:
            return bool(self._take(keys=[self.key(client)], args=[self.cap, self.lease_s, submission_id]))
        except Exception as exc:
            log.warning("the shared grading slots are unavailable (%s); publishing without them", exc)
            return True

    def renew(self, jobs: Iterable[tuple[str, str]]) -> None:
        """Extend the leases of (client, submission id) jobs still grading."""
        for client, submission_id in jobs:
            self.take(client, submission_id)

    def release(self, client: str, submission_id: str) -> None:
        try:
            self._redis.zrem(self.key(client), submission_id)
        except Exception as exc:  # the lease ends the slot anyway
            log.warning("could not give back the grading slot of %s: %s", submission_id, exc)

    def close(self) -> None:
        self._redis.close()
