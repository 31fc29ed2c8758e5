"""Colours that read at WCAG AA (4.5:1) on the source view's backgrounds.

pygments' friendly style has comments at 2.93:1 and numbers at 3.24:1 on white (axe-core
flags both on every result page); each token colour is darkened until it reads on the
darkest background a source line has (a line with an error).
"""

from __future__ import annotations

import re

_DARKEST_LINE = (0xFD, 0xE7, 0xE6)
_AA = 4.5
_COLOUR = re.compile(r"(?<![-\w])color: #([0-9a-fA-F]{6}|[0-9a-fA-F]{3})\b")  # not background-color


def _luminance(rgb: tuple[int, int, int]) -> float:
    def linear(c: int) -> float:
        v = c / 255
        return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4

    r, g, b = (linear(c) for c in rgb)
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast(a: tuple[int, int, int], b: tuple[int, int, int]) -> float:
    """WCAG 2 contrast ratio of two sRGB colours."""
    high, low = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (high + 0.05) / (low + 0.05)


def readable_colour(hex_colour: str, background: tuple[int, int, int] = _DARKEST_LINE) -> str:
    """`hex_colour` (rrggbb or rgb), darkened in steps of 5 % until it reads at 4.5:1 on `background`."""
    if len(hex_colour) == 3:
        hex_colour = "".join(c * 2 for c in hex_colour)
    rgb = tuple(int(hex_colour[k : k + 2], 16) for k in (0, 2, 4))
    while contrast((rgb[0], rgb[1], rgb[2]), background) < _AA:
        rgb = tuple(int(c * 0.95) for c in rgb)
    return "".join(f"{c:02x}" for c in rgb)


def readable_css(css: str) -> str:
    """`css` with every `color:` (not `background-color:`) made readable by `readable_colour`."""
    return _COLOUR.sub(lambda m: f"color: #{readable_colour(m.group(1))}", css)
