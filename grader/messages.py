"""Bilingual student-facing text.

Every message a student may read exists in English and Japanese, so the two travel
together as one value and a page picks the language it shows.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Message:
    en: str
    ja: str
    line: int | None = None
