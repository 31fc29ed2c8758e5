"""Student uploads per client address: `burst` at once, `per_minute` on average (429 beyond).

The `limits` library counts them in a moving window of `burst` hits per
`60 * burst / per_minute` seconds: the same burst and the same average rate as the
token bucket this replaces; what differs is the wait after a burst (a bucket frees one
upload every `60 / per_minute` s, the window frees each upload when it is that many
seconds old, and `Retry-After` says when).  Its memory storage serves one web process; its Redis
storage lets every web process of a scaled-out installation draw from one window,
atomically, in the library's own Redis script.  The window's size is part of each key,
so changing the limits starts every client afresh.

Cost, measured against the hand-written bucket this replaces (3000 acquires over 50
addresses, 2 shared cores at load ~20): memory 17-30 us against 1-4 us, Redis 1.2-1.7 ms
against 0.9 ms per upload; beside a grade of 100 ms and more, no reason to keep our own.
"""

from __future__ import annotations

import logging
import math
import time
from typing import TYPE_CHECKING, Protocol

from limits import RateLimitItemPerSecond
from limits.aio.storage import MemoryStorage, RedisStorage, Storage
from limits.aio.strategies import MovingWindowRateLimiter

if TYPE_CHECKING:
    import redis.asyncio

log = logging.getLogger("app.ratelimit")


class Limiter(Protocol):
    async def acquire(self, key: str) -> float:
        """0 when the request may go ahead, else the seconds until it may."""

    async def close(self) -> None:
        """Let go of connections."""


def upload_limit(per_minute: int, burst: int) -> RateLimitItemPerSecond:
    """`burst` hits per the seconds that `per_minute` takes to refill them (at least one)."""
    burst = max(burst, 1)
    seconds = max(1, math.ceil(60.0 * burst / max(per_minute, 1)))
    return RateLimitItemPerSecond(burst, seconds, namespace="uploads")


class RateLimiter:
    """The window in this process's memory, or in Redis (`redis_url`) for every web process.

    If Redis cannot be reached, uploads go ahead: a limiter that is down must not stop
    students from handing in."""

    def __init__(self, per_minute: int, burst: int, redis_url: str | None = None, prefix: str = "") -> None:
        self.item = upload_limit(per_minute, burst)
        self.storage: Storage
        self._connections: redis.asyncio.ConnectionPool | None = None
        if redis_url:
            import redis.asyncio  # the `scale` extra

            # Our own pool (the library closes none): `close` lets go of it.
            self._connections = redis.asyncio.ConnectionPool.from_url(
                redis_url, socket_timeout=2.0, socket_connect_timeout=2.0
            )
            self.storage = RedisStorage(
                "async+" + redis_url,
                implementation="redispy",
                key_prefix=f"{prefix}:ratelimit",
                connection_pool=self._connections,  # type: ignore[arg-type]
            )
        else:
            self.storage = MemoryStorage()
        self.window = MovingWindowRateLimiter(self.storage)

    async def acquire(self, key: str) -> float:
        try:
            if await self.window.hit(self.item, key):
                return 0.0
            reset_at, _remaining = await self.window.get_window_stats(self.item, key)
        except Exception as exc:
            log.warning("rate limiter unavailable (%s); letting the upload through", exc)
            return 0.0
        return max(reset_at - time.time(), 0.001)

    async def close(self) -> None:
        if self._connections is not None:
            await self._connections.aclose()
        if isinstance(self.storage, MemoryStorage) and self.storage.timer is not None:
            self.storage.timer.cancel()  # its expiry task
