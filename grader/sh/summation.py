"""Compensated (Neumaier) summation of arrays, for sums accumulated chunk by chunk.

A projection or a ground-truth integral adds hundreds of partial sums whose sizes can
differ by many orders (a sun of radiance 1e5 over a few pixels next to a sky of 0.1).
Adding them with a running compensation term keeps the error of the total near one
rounding of the total, instead of one rounding per chunk.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


class CompensatedSum:
    """Element-wise running sum of equally shaped float64 arrays."""

    def __init__(self, shape: tuple[int, ...]) -> None:
        self._sum = np.zeros(shape)
        self._carry = np.zeros(shape)

    def add(self, values: NDArray[np.float64]) -> None:
        total = self._sum + values
        big_sum = np.abs(self._sum) >= np.abs(values)
        # What the addition lost: the low part of the smaller operand.
        self._carry += np.where(big_sum, (self._sum - total) + values, (values - total) + self._sum)
        self._sum = total

    @property
    def value(self) -> NDArray[np.float64]:
        result: NDArray[np.float64] = self._sum + self._carry
        return result
