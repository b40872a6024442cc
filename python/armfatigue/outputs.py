"""A command's result directory: checked before the work, written aside, put in
place in one step.

Every command writes its whole result into one directory (``--out DIR``) and
never shows a mix of an old and a new result there:

1. **Before the work** the destination is checked. DIR may be absent (its
   parents are created), empty, or the result of an earlier run of the *same*
   command, recognised by the file ``.armfatigue`` that every result holds (the
   command and the names of its files). Anything else is refused with exit
   code 2 and one line: a file where DIR goes, a directory that holds files the
   command did not write (so that ``--out ~`` cannot replace a home directory),
   a directory where the command writes a file, a place where no directory can
   be made. A staging directory ``.DIR.XXXX.partial`` is made beside DIR at
   once, so an unwritable place is found before the work too.
2. **The work** writes every file into the staging directory.
3. **In one step** the staging directory takes DIR's place: an atomic exchange
   of the two directories (Linux ``renameat2(RENAME_EXCHANGE)``), after which
   the old result is deleted; a new DIR is a single ``rename``. Where the file
   system cannot exchange, the old DIR is renamed aside and the new one renamed
   in: for an instant DIR is absent, never mixed.

A failure or an interruption (Ctrl-C, SIGTERM) before step 3 deletes the
staging directory and leaves DIR as it was; step 3 itself is not cut in two
(an interruption during it takes effect just after). A process killed
outright (SIGKILL) may leave the staging directory beside DIR, never a
partial DIR. An input/output failure is exit code 1 with one line.
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import json
import os
import secrets
import shutil
import signal
import tempfile
import threading
from pathlib import Path

from .errors import FAILURE, CommandError, UsageError

MARKER = ".armfatigue"
SHOWN = 3  # foreign entries named in a message

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


@contextlib.contextmanager
def signals_deferred():
    """Ctrl-C and SIGTERM held back for the block: their handlers run just after
    it, so that a step which must not be cut in two (putting a result in place,
    starting a child process that writes into the staging directory) is not."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    held = (signal.SIGINT, signal.SIGTERM)
    previous = {s: signal.signal(s, lambda signum, frame: caught.append(signum)) for s in held}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        for s in dict.fromkeys(caught):
            signal.raise_signal(s)


def _reason(e: OSError) -> str:
    return e.strerror or str(e)


def _absolute(path: Path) -> Path:
    """The destination as an absolute path; a symbolic link to a directory is
    followed (its target is the result directory)."""
    path = Path(os.path.abspath(path))
    if path.is_symlink() and path.resolve().is_dir():
        path = path.resolve()
    return path


def read_marker(directory: Path) -> dict | None:
    """The marker of a result directory, or None when it has none (or an unreadable one)."""
    try:
        data = json.loads((directory / MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(data, dict) or not isinstance(data.get("command"), str) or not isinstance(data.get("files"), list):
        return None
    return data


def check_destination(path: Path, command: str, option: str = "--out", error=UsageError) -> None:
    """Raises `error` (UsageError: exit code 2) when `path` cannot receive the
    result of `command` (see the module's doc)."""
    where = f"{option} {path}"
    if not path.exists() and not path.is_symlink():
        for parent in path.parents:
            if parent.exists():
                if not parent.is_dir():
                    raise error(f"{where}: {parent} is not a directory")
                return
        return
    if not path.is_dir():
        raise error(f"{where}: exists and is not a directory")
    try:
        entries = sorted(os.listdir(path))
    except OSError as e:
        raise error(f"{where}: cannot list it: {_reason(e)}") from e
    if not entries:
        return
    marker = read_marker(path)
    if marker is None:
        raise error(f"{where}: the directory is not empty and holds no result of `armfatigue {command}` (no {MARKER} "
                    "file): give a new or an empty directory")
    if marker["command"] != command:
        raise error(f"{where}: holds the result of `armfatigue {marker['command']}`, not of `armfatigue {command}`: "
                    "give another directory")
    ours = {str(f) for f in marker["files"]} | {MARKER}
    foreign = [e for e in entries if e not in ours]
    if foreign:
        more = f" and {len(foreign) - SHOWN} more" if len(foreign) > SHOWN else ""
        raise error(f"{where}: holds {', '.join(repr(e) for e in foreign[:SHOWN])}{more}, which `armfatigue {command}` "
                    "did not write: move it away or give another directory")
    for e in entries:
        if e != MARKER and (path / e).is_dir() and not (path / e).is_symlink():
            raise error(f"{where}: {e!r} is a directory where the result has a file: move it away")


def _exchange(a: Path, b: Path) -> bool:
    """Atomically exchanges two directories; False where the system cannot."""
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    renameat2.restype = ctypes.c_int
    if renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP, errno.EXDEV):
        return False
    raise OSError(err, os.strerror(err), str(b))


class ResultDirectory:
    """``with ResultDirectory(out, "drilling") as staging:`` checks `out` at once,
    makes the staging directory to write into, and puts it in place when the
    block ends normally; on an exception it deletes the staging directory and
    `out` stays as it was (see the module's doc)."""

    def __init__(self, path: Path | str, command: str, option: str = "--out"):
        self.command, self.option = command, option
        self.path = _absolute(Path(path))
        if self.path.name in ("", ".", ".."):
            raise UsageError(f"{option} {path}: not a directory a result can replace")
        check_destination(self.path, command, option)
        self.created: list[Path] = []
        self.staging: Path | None = None
        self.published = False

    def __enter__(self) -> Path:
        """Makes the parents and the staging directory (all removed again if this
        is interrupted: the block's own clean-up only covers the block)."""
        try:
            for p in reversed([p for p in self.path.parents if not p.exists()]):
                self.created.append(p)
                p.mkdir()
            while True:
                self.staging = self.path.parent / f".{self.path.name}.{secrets.token_hex(4)}.partial"
                try:
                    os.mkdir(self.staging)  # mode 0777 less the umask, as any new directory
                    break
                except FileExistsError:
                    continue
        except OSError as e:
            self.discard()
            raise UsageError(f"{self.option} {self.path}: cannot write in {self.path.parent}: {_reason(e)}") from e
        except BaseException:
            self.discard()
            raise
        return self.staging

    def __exit__(self, exc_type, exc, tb) -> bool:
        if exc_type is None:
            self.publish()
        else:
            self.discard()
        return False

    def discard(self) -> None:
        if self.staging is not None:
            shutil.rmtree(self.staging, ignore_errors=True)
        for p in reversed(self.created):
            try:
                p.rmdir()
            except OSError:
                break

    def publish(self) -> None:
        """Puts the staging directory in place of the destination, not cut in two
        by Ctrl-C or SIGTERM (they take effect after it)."""
        with signals_deferred():
            self._publish()

    def _publish(self) -> None:
        try:
            files = sorted(os.listdir(self.staging))
            marker = {"command": self.command, "files": files}
            (self.staging / MARKER).write_text(json.dumps(marker, indent=1) + "\n", encoding="utf-8")
            # the destination may have changed while the command ran
            check_destination(self.path, self.command, self.option,
                              error=lambda m: CommandError(f"{m} (it changed while the command ran)", FAILURE))
            if not self.path.exists():
                os.rename(self.staging, self.path)
            elif _exchange(self.staging, self.path):
                shutil.rmtree(self.staging, ignore_errors=True)  # now the old result
            else:
                self._swap_by_renames()
        except OSError as e:
            self.discard()
            raise CommandError(f"cannot put the result in place at {self.path}: {_reason(e)}", FAILURE) from e
        except BaseException:
            self.discard()
            raise
        self.published = True

    def _swap_by_renames(self) -> None:
        old = Path(tempfile.mkdtemp(prefix=f".{self.path.name}.", suffix=".old", dir=self.path.parent))
        os.rename(self.path, old)  # replaces the empty directory just made
        try:
            os.rename(self.staging, self.path)
        except BaseException:
            os.rename(old, self.path)
            raise
        shutil.rmtree(old, ignore_errors=True)
