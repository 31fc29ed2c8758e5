"""A token bucket per client address for student uploads (429 when empty).

`RateLimiter` keeps the buckets in this process (the default: one web process).
`RedisRateLimiter` keeps them in Redis, so every web process of a scaled-out
installation draws from the same bucket; one Lua script per request reads, refills and
takes a token atomically, on the Redis server's clock.
"""

from __future__ import annotations

import logging
import threading
import time
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    import redis.asyncio

log = logging.getLogger("app.ratelimit")


class Limiter(Protocol):
    async def acquire(self, key: str) -> float:
        """0 when the request may go ahead, else the seconds until it may."""

    async def close(self) -> None:
        """Let go of connections."""


class RateLimiter:
    def __init__(self, per_minute: int, burst: int) -> None:
        self.rate = per_minute / 60.0
        self.burst = float(max(burst, 1))
        self._buckets: dict[str, tuple[float, float]] = {}
        self._lock = threading.Lock()

    async def acquire(self, key: str) -> float:
        return self.take(key)

    def take(self, key: str) -> float:
        now = time.monotonic()
        with self._lock:
            tokens, last = self._buckets.get(key, (self.burst, now))
            tokens = min(self.burst, tokens + (now - last) * self.rate)
            if tokens >= 1.0:
                self._buckets[key] = (tokens - 1.0, now)
                if len(self._buckets) > 10000:
                    self._forget(now)
                return 0.0
            self._buckets[key] = (tokens, now)
            return (1.0 - tokens) / self.rate

    def _forget(self, now: float) -> None:
        full = self.burst / self.rate
        for key in [k for k, (_t, last) in self._buckets.items() if now - last > full]:
            del self._buckets[key]

    async def close(self) -> None:
        return None


# KEYS[1]: the bucket; ARGV: rate (tokens/s), burst.  Returns the wait in seconds as a
# string (Redis would truncate a Lua number to an integer).
_TAKE = """
local now = redis.call('TIME')
now = tonumber(now[1]) + tonumber(now[2]) / 1000000
local rate, burst = tonumber(ARGV[1]), tonumber(ARGV[2])
local state = redis.call('HMGET', KEYS[1], 'tokens', 'at')
local tokens, at = tonumber(state[1]) or burst, tonumber(state[2]) or now
tokens = math.min(burst, tokens + math.max(0, now - at) * rate)
local wait = 0
if tokens >= 1 then tokens = tokens - 1 else wait = (1 - tokens) / rate end
redis.call('HSET', KEYS[1], 'tokens', tostring(tokens), 'at', tostring(now))
redis.call('EXPIRE', KEYS[1], math.ceil(burst / rate) + 60)
return tostring(wait)
"""


class RedisRateLimiter:
    """The same bucket for every web process; if Redis cannot be reached, uploads go ahead."""

    def __init__(self, url: str, per_minute: int, burst: int, prefix: str) -> None:
        import redis.asyncio

        self.rate = per_minute / 60.0
        self.burst = float(max(burst, 1))
        # The limits are part of the key: changing them starts every bucket afresh.
        self.prefix = f"{prefix}:ratelimit:{per_minute}:{burst}:"
        self.client: redis.asyncio.Redis = redis.asyncio.Redis.from_url(
            url, socket_timeout=2.0, socket_connect_timeout=2.0
        )
        self._script = self.client.register_script(_TAKE)

    async def acquire(self, key: str) -> float:
        try:
            wait = await self._script(keys=[self.prefix + key], args=[self.rate, self.burst])
        except Exception as exc:  # a limiter that is down must not stop students from handing in
            log.warning("rate limiter: Redis unavailable (%s); letting the upload through", exc)
            return 0.0
        return float(wait.decode() if isinstance(wait, bytes) else wait)

    async def close(self) -> None:
        await self.client.aclose()
