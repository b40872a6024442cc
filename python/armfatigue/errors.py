"""The errors a command reports as one line on stderr, and its exit codes.

Exit codes of every ``armfatigue`` command: 0 success; 1 a failure while
running (a missing build output, an FMU call refused, an input/output error
while writing the result); 2 bad usage (an argument outside its domain, an
input file that cannot be what it claims, an output directory that cannot be
used); 130 interrupted (Ctrl-C).
"""

from __future__ import annotations

import math

SUCCESS = 0
FAILURE = 1
BAD_USAGE = 2
INTERRUPTED = 130


class CommandError(Exception):
    """An error reported as one line (no traceback), with the command's exit code."""

    def __init__(self, message: str, exit_code: int = FAILURE):
        super().__init__(message)
        self.exit_code = exit_code


class UsageError(CommandError):
    """Bad usage: exit code 2."""

    def __init__(self, message: str):
        super().__init__(message, BAD_USAGE)


def number(x) -> str:
    """A number as a user writes it: the shortest text that reads back as the same
    float (0.6, 70, 1e+308, nan), an integer in full up to 15 digits; never a numpy
    repr such as np.float64(0.6), never hundreds of digits."""
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int) or (hasattr(x, "dtype") and getattr(x.dtype, "kind", "") in "iu"):
        x = int(x)
        if abs(x) < 10**15:
            return str(x)
        try:
            return f"{float(x):.6g}"
        except OverflowError:
            return f"{'-' if x < 0 else ''}a number of {len(str(abs(x)))} digits"
    x = float(x)
    if math.isnan(x):
        return "nan"
    text = repr(x)
    return text[:-2] if text.endswith(".0") else text
