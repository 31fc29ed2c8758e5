"""Bilingual text: every message a student or instructor may read, in English and Japanese.

The two languages travel together as one value and a page picks the one it shows.
The engine's diagnoses, its rejections and the app's own errors (archives,
worksheets) all speak through `Text`.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Text:
    """One message in both languages; `line` pins it to a line of the student's file."""

    en: str
    ja: str
    line: int | None = None

    def in_language(self, lang: str) -> str:
        """The text a reader of `lang` sees: Japanese for "ja", English otherwise (and
        where the Japanese is empty)."""
        return self.ja if lang == "ja" and self.ja else self.en

    def message_fields(self) -> dict[str, str]:
        """How a message is written in JSON beside other fields (an error body, a set's
        problem): `message` and `message_ja`."""
        return {"message": self.en, "message_ja": self.ja}

    def by_language(self) -> dict[str, str]:
        """How a note is written in JSON on its own: `{"en": ..., "ja": ...}`."""
        return {"en": self.en, "ja": self.ja}

    def __add__(self, more: Text) -> Text:
        """Both languages extended (a hint after a message); the first text's line stays."""
        return Text(self.en + more.en, self.ja + more.ja, self.line)
