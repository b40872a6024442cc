"""Numbers, Markdown tables and CSV files, as every command writes them."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np


def num(x, nd: int = 3) -> str:
    if x is None:
        return "—"
    if isinstance(x, float) and math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    return f"{x:.{nd}f}"


def rel(a, b):
    """(a - b)/b, or None."""
    if a is None or b is None or b == 0 or not math.isfinite(a):
        return None
    return (a - b) / b


def pct(x, nd: int = 3) -> str:
    return "—" if x is None else f"{100 * x:+.{nd}f} %"


def signed(x, nd: int = 4) -> str:
    return "—" if x is None else f"{x:+.{nd}f}"


def md_table(header: list[str], rows: list[list[str]], align: str | None = None) -> str:
    align = align or ("l" + "r" * (len(header) - 1))
    sep = ["---:" if a == "r" else ":---" for a in align]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(sep) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def write_csv(path: Path, header: list[str], rows: list[list]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for r in rows:
            w.writerow([_cell_text(v) for v in r])


def _cell_text(v) -> str:
    if v is None:
        return ""
    if isinstance(v, (bool, np.bool_)):
        return str(bool(v))
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    return str(v)
