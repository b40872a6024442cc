"""matplotlib with the Agg backend (files only, no display) and what every figure shares."""

from __future__ import annotations

import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 130

__all__ = ["DPI", "matplotlib", "note", "plt", "save"]


def save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def note(fig, text: str, y: float = 0.005, size: float = 7.0):
    """A wrapped note along the bottom of the figure."""
    width = int(0.97 * fig.get_figwidth() * 72 / (0.56 * size))
    fig.text(0.01, y, "\n".join(textwrap.wrap(text, width)), fontsize=size, va="bottom", ha="left", color="0.25")
