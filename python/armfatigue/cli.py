"""The command line: ``armfatigue COMMAND [OPTIONS]``.

Each subcommand is a module with ``SUMMARY`` (one line for the list),
``DESCRIPTION``, ``add_arguments(parser)`` and ``run(args) -> int``; ``run``
raises :class:`~armfatigue.errors.CommandError` for what it reports as one
line. Exit codes are those of :mod:`armfatigue.errors`: 0 success, 1 a
failure while running, 2 bad usage, 130 interrupted, 143 terminated (SIGTERM).
A failure the command did not foresee is one line too (its type and message);
``ARMFATIGUE_TRACEBACK=1`` shows its traceback instead.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import signal
import sys
import threading

from . import __version__
from .errors import BAD_USAGE, FAILURE, INTERRUPTED, CommandError

PROG = "armfatigue"
# subcommand -> its module, in the order of the help
COMMANDS = {
    "drilling": "armfatigue.drilling.command",
    "population": "armfatigue.population.command",
    "opensim": "armfatigue.opensim.command",
    "met": "armfatigue.met.command",
}
TERMINATED = 128 + signal.SIGTERM

DESCRIPTION = """\
The muscle fatigue and recovery model of Ma et al. (2010) on the ArmFatigue FMU and its C API: the paper's
drilling study, a workforce sampled from a population survey, an OpenSim trial, and the fatigue rate fitted
to published endurance-time models. Each command writes its result into one directory (--out), checked
before the work and put in place in one step, and prints its report."""

EPILOG = """\
exit codes: 0 success; 1 a failure while running (one line on stderr); 2 bad usage; 130 interrupted.
Each command has its own --help."""


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Defaults shown where there is one (no "(default: None)")."""

    def _get_help_string(self, action):
        if action.default is None or action.default is False or action.default == argparse.SUPPRESS:
            return action.help
        return super()._get_help_string(action)


class Parser(argparse.ArgumentParser):
    """Bad usage is one line on stderr and exit code 2."""

    def error(self, message):
        self.exit(BAD_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> Parser:
    parser = Parser(prog=PROG, description=DESCRIPTION, epilog=EPILOG, formatter_class=HelpFormatter)
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", title="commands", required=True,
                                parser_class=Parser)
    for name, module_name in COMMANDS.items():
        module = importlib.import_module(module_name)
        p = sub.add_parser(name, help=module.SUMMARY, description=module.DESCRIPTION, formatter_class=HelpFormatter)
        module.add_arguments(p)
        p.set_defaults(run=module.run, prog=p.prog)
    return parser


class Terminated(BaseException):
    """SIGTERM, raised in the main thread so that a command cleans up as on Ctrl-C."""


@contextlib.contextmanager
def _sigterm_raises():
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum, frame):
        raise Terminated()

    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def main(argv: list[str] | None = None) -> int:
    """Runs one command; returns its exit code (never raises SystemExit)."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # --help, --version, bad usage
        return e.code if isinstance(e.code, int) else (0 if e.code is None else BAD_USAGE)
    prog = args.prog
    try:
        with _sigterm_raises():
            return args.run(args) or 0
    except CommandError as e:
        print(f"{prog}: error: {_one_line(e)}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return INTERRUPTED
    except Terminated:
        print(f"{prog}: terminated", file=sys.stderr)
        return TERMINATED
    except OSError as e:  # an input/output failure the command did not catch itself
        where = f"{e.filename}: " if e.filename else ""
        print(f"{prog}: error: {where}{_one_line(e.strerror or e)}", file=sys.stderr)
        return FAILURE
    except Exception as e:
        if os.environ.get("ARMFATIGUE_TRACEBACK"):
            raise
        print(f"{prog}: error: {type(e).__name__}: {_one_line(e)}", file=sys.stderr)
        return FAILURE


def console() -> None:
    """The ``armfatigue`` console script."""
    sys.exit(main())
