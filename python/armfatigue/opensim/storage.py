"""OpenSim's text Storage format (.mot coordinates, .sto results): a small reader.

A Storage file is a header of ``key=value`` lines (and free text) closed by a
line ``endheader``, then one line of column labels (tab-separated, the first
``time``) and one line of numbers per time frame. The header keys read here
are ``nRows`` and ``nColumns`` (``datarows``/``datacolumns`` in older files;
``nColumns`` counts the time column) and ``inDegrees=yes|no``, which says
whether the rotational coordinates are in degrees (translations and moments
are never converted). The ``opensim`` package is not needed.

Every problem with a file is a :class:`~armfatigue.errors.UsageError` (exit code 2),
naming the file and, where it applies, the line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import UsageError, number



@dataclass(frozen=True)
class Storage:
    """One Storage file: its time column and the other columns as read."""

    path: Path
    name: str  # the first header line (e.g. "Coordinates", "Inverse Dynamics")
    in_degrees: bool | None  # None when the header does not say
    labels: tuple[str, ...]  # the columns after `time`
    time: np.ndarray  # (n,) s, strictly increasing
    data: np.ndarray  # (n, len(labels)), in the file's units

    def __len__(self) -> int:
        return len(self.time)

    def has(self, label: str) -> bool:
        return label in self.labels

    def column(self, label: str) -> np.ndarray:
        """A column as in the file (degrees stay degrees)."""
        try:
            return self.data[:, self.labels.index(label)]
        except ValueError:
            raise UsageError(f"{self.path}: no column {label!r}") from None

    def degrees(self, in_degrees: bool | None = None) -> bool:
        """Whether the rotational coordinates are in degrees: `in_degrees` when
        given (the user's word), else the header's inDegrees."""
        if in_degrees is not None:
            return in_degrees
        if self.in_degrees is None:
            raise UsageError(f"{self.path}: the header has no inDegrees=yes/no line, so the angles' unit is unknown "
                             "(--angle-unit says it)")
        return self.in_degrees

    def angle(self, label: str, in_degrees: bool | None = None) -> np.ndarray:
        """A rotational coordinate in radians (converted from degrees, see :meth:`degrees`)."""
        degrees = self.degrees(in_degrees)
        x = self.column(label)
        return np.radians(x) if degrees else x.copy()


def _error(path: Path, message: str, line: int | None = None) -> UsageError:
    where = f"{path}: line {line}: " if line is not None else f"{path}: "
    return UsageError(where + message)


def _count(path: Path, key: str, value: str, line: int) -> int:
    try:
        n = int(value)
    except ValueError:
        raise _error(path, f"{key}={value!r} is not a whole number", line) from None
    if n < 0:
        raise _error(path, f"{key}={n} is negative", line)
    return n


def read_storage(path: Path | str) -> Storage:
    """Reads a .mot or .sto file; raises UsageError (exit code 2) on anything unreadable."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise _error(path, "no such file") from None
    except IsADirectoryError:
        raise _error(path, "is a directory, not a Storage file") from None
    except UnicodeDecodeError:
        raise _error(path, "not a text file (not UTF-8)") from None
    except OSError as e:
        raise _error(path, f"cannot read: {e.strerror or e}") from None
    lines = text.splitlines()

    # ---- header
    try:
        end = next(i for i, s in enumerate(lines) if s.strip().lower() == "endheader")
    except StopIteration:
        raise _error(path, "no 'endheader' line: not an OpenSim Storage (.mot/.sto) file") from None
    name = lines[0].strip() if end > 0 else ""
    n_rows = n_cols = None
    in_degrees = None
    for i in range(end):
        key, sep, value = lines[i].partition("=")
        if not sep:
            continue
        key, value = key.strip().lower(), value.strip()
        if key in ("nrows", "datarows"):
            n_rows = _count(path, key, value, i + 1)
        elif key in ("ncolumns", "datacolumns"):
            n_cols = _count(path, key, value, i + 1)
        elif key == "indegrees":
            if value.lower() not in ("yes", "no"):
                raise _error(path, f"inDegrees={value!r}: expected yes or no", i + 1)
            in_degrees = value.lower() == "yes"

    # ---- column labels
    k = end + 1
    while k < len(lines) and not lines[k].strip():
        k += 1
    if k == len(lines):
        raise _error(path, "no column labels after 'endheader'")
    label_line = lines[k]
    labels = [s.strip() for s in label_line.split("\t")] if "\t" in label_line else label_line.split()
    labels = [s for s in labels if s]
    if not labels or labels[0].lower() != "time":
        raise _error(path, f"the first column must be 'time', got {labels[0] if labels else 'nothing'!r}", k + 1)
    if len(set(labels)) != len(labels):
        dup = sorted({s for s in labels if labels.count(s) > 1})
        raise _error(path, f"repeated column label(s): {', '.join(dup)}", k + 1)
    if n_cols is not None and n_cols != len(labels):
        raise _error(path, f"the header says nColumns={n_cols} but line {k + 1} has {len(labels)} labels")

    # ---- numbers
    rows = []
    for i in range(k + 1, len(lines)):
        fields = lines[i].split()
        if not fields:
            continue
        if len(fields) != len(labels):
            raise _error(path, f"{len(fields)} values where the labels give {len(labels)} columns", i + 1)
        try:
            values = [float(f) for f in fields]
        except ValueError:
            bad = next(f for f in fields if not _is_float(f))
            raise _error(path, f"{bad!r} is not a number", i + 1) from None
        if not all(math.isfinite(v) for v in values):
            raise _error(path, "a value is not finite (nan or inf)", i + 1)
        rows.append(values)
    if not rows:
        raise _error(path, "no data rows")
    if n_rows is not None and n_rows != len(rows):
        raise _error(path, f"the header says nRows={n_rows} but the file has {len(rows)} data rows")
    data = np.array(rows, dtype=float)
    time = data[:, 0].copy()
    steps = np.diff(time)
    if (steps <= 0).any():
        j = int(np.argmax(steps <= 0))
        raise _error(path, f"time does not increase from {number(time[j])} to {number(time[j + 1])} "
                           f"(data rows {j + 1}-{j + 2})")
    return Storage(path=path, name=name, in_degrees=in_degrees, labels=tuple(labels[1:]), time=time,
                   data=data[:, 1:].copy())


def _is_float(s: str) -> bool:
    try:
        float(s)
    except ValueError:
        return False
    return True
