"""A batch's charts, drawn on the server as SVG with matplotlib: no script, no CDN.

Matplotlib's object API (a `Figure` of its own, no pyplot state) under one lock: the
routes draw from worker threads and matplotlib's text and font caches are not meant
for several threads at once.  Text stays text in the SVG (`svg.fonttype: none`), so
the browser draws the Japanese labels in its own fonts and tests can read them.
"""

from __future__ import annotations

import io
import threading
import warnings
from collections import Counter
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.axes import Axes

_LOCK = threading.Lock()
_STYLE: Any = {
    "svg.fonttype": "none",
    "svg.hashsalt": "grader",  # the same data draws the same bytes
    "font.size": 9.0,
    "axes.spines.top": False,
    "axes.spines.right": False,
}
PASS_COLOUR, FAIL_COLOUR, BAR_COLOUR = "#137333", "#b3261e", "#1f5f99"


def _svg(draw: Callable[[Axes], None], width: float, height: float) -> bytes:
    import matplotlib  # imported here: 0.3 s that the service's start and the workers do not need
    from matplotlib.figure import Figure

    with _LOCK, matplotlib.rc_context(_STYLE), warnings.catch_warnings():
        # Widths of Japanese labels are measured in DejaVu, which lacks their glyphs;
        # the browser draws them (fonttype none), so the warning says nothing here.
        warnings.filterwarnings("ignore", message="Glyph .* missing from font")
        figure = Figure(figsize=(width, height), layout="constrained")
        axes = figure.add_subplot()
        draw(axes)
        out = io.BytesIO()
        figure.savefig(out, format="svg", metadata={"Date": None})
    return out.getvalue()


def _integers() -> Any:
    from matplotlib.ticker import MaxNLocator

    return MaxNLocator(integer=True)


def score_histogram(scores: Sequence[tuple[float, bool]], labels: dict[str, str]) -> bytes:
    """Scores 0..100 in ten bins, passed and not passed stacked."""
    edges = [float(k) for k in range(0, 101, 10)]

    def draw(axes: Axes) -> None:
        passed = [s for s, ok in scores if ok]
        failed = [s for s, ok in scores if not ok]
        axes.hist(
            [failed, passed],
            bins=edges,
            stacked=True,
            color=[FAIL_COLOUR, PASS_COLOUR],
            label=[labels["failed"], labels["passed"]],
            edgecolor="white",
        )
        axes.set_xlim(0, 100)
        axes.set_xlabel(labels["score"])
        axes.set_ylabel(labels["count"])
        axes.yaxis.set_major_locator(_integers())
        axes.legend(frameon=False)
        if not scores:
            axes.text(50, 0.5, labels["empty"], ha="center")

    return _svg(draw, 5.0, 2.8)


CODE_CHART_INCHES = (5.0, 3.4)  # fixed, so the page reserves its place before it loads (no shift)


def code_chart(codes: Counter[str], labels: dict[str, str], most: int = 10) -> bytes:
    """How many submissions have each main diagnosis (by its readable name), the most common on top."""
    common = codes.most_common(most)

    def draw(axes: Axes) -> None:
        names = [name for name, _ in reversed(common)]
        counts = [count for _, count in reversed(common)]
        axes.barh(names, counts, color=BAR_COLOUR)
        axes.set_xlabel(labels["count"])
        axes.xaxis.set_major_locator(_integers())
        for y, count in enumerate(counts):
            axes.text(count, y, f" {count}", va="center")
        if not common:
            axes.text(0.5, 0.5, labels["empty"], ha="center", transform=axes.transAxes)

    return _svg(draw, *CODE_CHART_INCHES)
