"""``armfatigue met``: the fatigue rate k fitted to the published MET models.

Runs the Rust comparison (``examples/met_comparison.rs``, built by ``make
met-example``) into the staging directory of --out, reads its CSV files back
and adds ``met_comparison.md`` (the report it prints) and
``met_comparison.png``; the directory is then put in place in one step. The
drilling study reads the result with ``armfatigue drilling --met-dir DIR``.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import time
from pathlib import Path

from .. import artefacts
from ..errors import BAD_USAGE, FAILURE, CommandError, UsageError, number
from ..outputs import ResultDirectory, signals_deferred

NAME = "met"
SUMMARY = "the fatigue rate k fitted to published endurance-time models (the Rust comparison), and the figure"
DESCRIPTION = """\
The model's fatigue rate k fitted to 24 published maximum-endurance-time models (El ahrache et al. 2006) and to
the Frey-Law & Avin (2010) power models, with the agreement ICC(A,1), and the three-compartment model of Xia &
Frey-Law (2008): every number is computed by the Rust crate (the example binary met_comparison), which this
command runs. Writes met_*.csv, met_comparison.md and met_comparison.png into --out (replaced whole, in one
step) and prints the report. `armfatigue drilling --met-dir DIR` uses the result."""
REPORT = "met_comparison.md"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, required=True, metavar="DIR",
                   help="result directory (new, empty, or an earlier result of this command, which is replaced)")
    p.add_argument("--range", type=float, nargs=2, metavar=("FROM", "TO"), default=None,
                   help="main fit range of the load f (fraction of MVC; default Ma et al. 2011's 0.20-0.80)")
    p.add_argument("--within-validity", action="store_true",
                   help="fit each model only where its authors state it valid, within --range")
    p.add_argument("--models", type=Path, metavar="FILE",
                   help="the MET models as JSON (default: the crate's resources/endurance_models.json)")
    p.add_argument("--binary", type=Path, default=artefacts.MET_BINARY,
                   help="the comparison binary (built by `make met-example`)")
    p.add_argument("--no-figures", action="store_true", help="CSV and report only")


def _validate(a: argparse.Namespace) -> list[str]:
    """The binary's arguments (but --out); UsageError for what cannot be."""
    extra: list[str] = []
    if a.range is not None:
        lo, hi = a.range
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi < 1):
            raise UsageError(f"--range needs 0 < FROM <= TO < 1, got {number(lo)} {number(hi)}")
        extra += ["--range", repr(lo), repr(hi)] + (["validity"] if a.within_validity else [])
    elif a.within_validity:
        extra += ["--range", "0.2", "0.8", "validity"]
    if a.models is not None:
        if not a.models.is_file():
            raise UsageError(f"--models {a.models}: no such file")
        extra += ["--models", str(a.models)]
    if not a.binary.is_file():
        raise CommandError(f"{a.binary}: the MET comparison binary is not built (`make met-example`, or "
                           "`cargo build --release --example met_comparison`)")
    return extra


def run_binary(argv: list[str]) -> subprocess.CompletedProcess:
    """The binary's run, never left behind: Ctrl-C and SIGTERM are held while it
    starts (raised inside Popen they would orphan it, and it would go on writing
    into a staging directory already removed), and once started it is killed
    and reaped on any exception."""
    proc = None
    try:
        with signals_deferred():  # a signal held while the binary starts is raised at the end, with proc set
            proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        out, err = proc.communicate()
    except BaseException:
        if proc is not None:
            proc.kill()
            proc.wait()
        raise
    return subprocess.CompletedProcess(argv, proc.returncode, out, err)


def run(a: argparse.Namespace) -> int:
    from ..formatting import md_table
    from . import results

    extra = _validate(a)
    t0 = time.monotonic()
    with ResultDirectory(a.out, NAME) as staging:
        try:
            proc = run_binary([str(a.binary), "--out", str(staging), *extra])
        except OSError as e:
            raise CommandError(f"{a.binary}: cannot run it: {e.strerror or e}") from e
        if proc.returncode != 0:
            lines = [s for s in proc.stderr.splitlines() if s.strip() and not s.startswith("usage:")]
            why = lines[-1] if lines else f"exit code {proc.returncode}"
            raise CommandError(why, BAD_USAGE if proc.returncode == BAD_USAGE else FAILURE)
        evidence = results.load(staging)
        if evidence is None:
            raise CommandError(f"{a.binary} wrote no complete comparison (expected {', '.join(results.FILES)})")
        text = results.markdown(evidence, md_table) + "\n"
        (staging / REPORT).write_text(text, encoding="utf-8")
        if not a.no_figures:
            from . import figure

            figure.figure(staging, evidence)
        written = sorted(p.name for p in staging.iterdir())
    print(text, end="")
    print(f"wrote {len(written)} files to {a.out} in {time.monotonic() - t0:.1f} s", file=sys.stderr)
    return 0
