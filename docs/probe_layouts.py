"""Draw docs/probe-layouts.png: where every pixel of each probe layout looks.

    python docs/probe_layouts.py

Each pixel is coloured by its direction as grader.sh's layouts compute it, red = +x,
green = +y, blue = +z ((d + 1)/2 per channel, so −x is dark red, and so on), and
labelled with the axes and faces the conventions name (docs/sh-toolkit.md).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from grader.sh.layouts import layout_pixels

OUT = Path(__file__).resolve().parent / "probe-layouts.png"
FACES = {
    "vertical-cross": {
        (0, 1): "+Y",
        (1, 0): "−X",
        (1, 1): "+Z",
        (1, 2): "+X",
        (2, 1): "−Y",
        (3, 1): "−Z\n(turned 180°)",
    },
    "horizontal-cross": {(0, 1): "+Y", (1, 0): "−X", (1, 1): "+Z", (1, 2): "+X", (1, 3): "−Z", (2, 1): "−Y"},
    "strip-6x1": {(0, k): f for k, f in enumerate(("+X", "−X", "+Y", "−Y", "+Z", "−Z"))},
}


def colours(layout: str, height: int, width: int) -> np.ndarray:
    directions, omega = layout_pixels(layout, height, width)
    image = 0.5 * (directions + 1.0)
    image[omega == 0] = 1.0  # ignored pixels: white
    return image


def label(ax: plt.Axes, x: float, y: float, text: str) -> None:
    ax.text(x, y, text, ha="center", va="center", fontsize=8, color="black",
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "alpha": 0.75, "lw": 0})  # fmt: skip


def main() -> None:
    fig, axes = plt.subplots(2, 3, figsize=(12, 7.2))
    size = 64
    panels = [
        ("latlong", size, 2 * size, "lat-long 2:1 (HDRShop; row 0 up)"),
        ("angular", 2 * size, 2 * size, "angular 1:1 (prefilter.c)"),
        ("vertical-cross", 4 * 32, 3 * 32, "vertical cross 3:4"),
        ("horizontal-cross", 3 * 32, 4 * 32, "horizontal cross 4:3"),
        ("strip-6x1", 32, 6 * 32, "strip 6:1 (1:6: the same, top to bottom)"),
    ]
    for ax, (layout, h, w, title) in zip(axes.flat, panels, strict=False):
        ax.imshow(colours(layout, h, w), interpolation="nearest", extent=(0, w, h, 0))
        ax.set_title(title, fontsize=10)
        ax.set_xticks([])
        ax.set_yticks([])
        if layout == "latlong":
            for x, y, t in [
                (w / 2, h / 2, "+z"),
                (3 * w / 4, h / 2, "+x"),
                (w / 4, h / 2, "−x"),
                (4, h / 2, "−z"),
                (w - 4, h / 2, "−z"),
                (w / 2, 4, "+y"),
                (w / 2, h - 4, "−y"),
            ]:
                label(ax, x, y, t)  # fmt: skip
        elif layout == "angular":
            for x, y, t in [
                (w / 2, h / 2, "+z"),
                (0.82 * w, h / 2, "+x"),
                (w / 2, 0.18 * h, "+y"),
                (0.18 * w, h / 2, "−x"),
                (w / 2, 0.82 * h, "−y"),
                (0.9 * w, 0.07 * h, "rim: −z"),
            ]:
                label(ax, x, y, t)  # fmt: skip
        else:
            tile = 32
            for (r, c), name in FACES[layout].items():
                label(ax, (c + 0.5) * tile, (r + 0.5) * tile, name)
    axes.flat[-1].axis("off")
    axes.flat[-1].text(
        0.0, 0.5,
        "colour = direction: red +x, green +y, blue +z\n(channel = (d + 1)/2; white: no pixel)\n\n"
        "cube faces in OpenGL's orientation\n(+Z: right +x, up +y); the vertical\n"
        "cross turns −Z to meet −Y\n\n"
        "OpenEXR's LATLONG and CUBE tags:\nOpenEXR's own frame, read as tagged",
        fontsize=9, va="center",
    )  # fmt: skip
    fig.tight_layout()
    fig.savefig(OUT, dpi=110)


if __name__ == "__main__":
    main()
