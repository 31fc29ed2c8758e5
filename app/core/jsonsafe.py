"""JSON that always encodes: a float that is not finite becomes `null`.

A student's shader can write infinities and NaNs, and a report carries the errors it
measured; JSON has no spelling for them, so the standard encoder refuses the whole
answer (a 500).  Every frame also counts its non-finite outputs (`non_finite`), which
says why a number is missing.
"""

from __future__ import annotations

import math
from typing import Any

from fastapi.responses import JSONResponse


def finite(value: Any) -> Any:
    """`value` with every non-finite float inside it replaced by None (containers copied)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: finite(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [finite(item) for item in value]
    return value


class FiniteJSONResponse(JSONResponse):
    """The service's JSON response: non-finite numbers as null, never an encoding error."""

    def render(self, content: Any) -> bytes:
        try:
            return super().render(content)
        except ValueError:  # "Out of range float values are not JSON compliant"
            return super().render(finite(content))
