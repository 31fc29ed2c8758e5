"""Failed instructor logins (the form and the bearer token alike), throttled per client
address and in all, in moving windows of the `limits` library.

An address past `per_address` failures a window gets 429 with Retry-After for every
attempt until its oldest failure leaves the window, the right token included: a check
that still answered "right" would keep the guessing going.  Past `overall` failures in
the window (many addresses guessing together), an address that has not proved the token
in the last `KNOWN_S` is refused likewise; one that has (the instructor's browser, a
grading script) keeps working, and so does the right token from any other address while
only some addresses are over their own limit.  A right token or a session cookie is
never counted.  The windows live in this process's memory: with several web processes
each counts its own (the limits multiply by their number).
"""

from __future__ import annotations

import threading
import time
from collections import OrderedDict

from limits import RateLimitItemPerSecond
from limits.storage import MemoryStorage
from limits.strategies import MovingWindowRateLimiter

WINDOW_S = 60
KNOWN_S = 8 * 3600  # an address that proved the token is trusted this long (a session's age)
KNOWN_MAX = 4096  # addresses remembered; the oldest go first
_ALL = "all"


class LoginThrottle:
    def __init__(self, per_address: int, overall: int, window_s: int = WINDOW_S) -> None:
        self.per_address = RateLimitItemPerSecond(max(per_address, 1), window_s, namespace="login-address")
        self.overall = RateLimitItemPerSecond(max(overall, 1), window_s, namespace="login-all")
        self.storage = MemoryStorage()
        self.window = MovingWindowRateLimiter(self.storage)
        self._known: OrderedDict[str, float] = OrderedDict()
        self._lock = threading.Lock()

    def _is_known(self, address: str) -> bool:
        with self._lock:
            seen = self._known.get(address)
            return seen is not None and time.monotonic() - seen < KNOWN_S

    def _wait(self, item: RateLimitItemPerSecond, key: str) -> float:
        if self.window.test(item, key):
            return 0.0
        reset_at, _remaining = self.window.get_window_stats(item, key)
        return max(reset_at - time.time(), 1.0)

    def wait(self, address: str) -> float:
        """0 when an attempt from `address` may be checked now, else the seconds until it may."""
        own = self._wait(self.per_address, address)
        if own > 0 or self._is_known(address):
            return own
        return self._wait(self.overall, _ALL)

    def failed(self, address: str) -> None:
        self.window.hit(self.per_address, address)
        self.window.hit(self.overall, _ALL)

    def succeeded(self, address: str) -> None:
        with self._lock:
            self._known[address] = time.monotonic()
            self._known.move_to_end(address)
            while len(self._known) > KNOWN_MAX:
                self._known.popitem(last=False)

    def close(self) -> None:
        if self.storage.timer is not None:
            self.storage.timer.cancel()  # its expiry thread
