"""Reading input files and writing output files safely: the one place bsviz touches files.

Every output file is written to a temporary file created with :func:`tempfile.mkstemp` in the
target folder (``O_EXCL``, a random name, so a symlink planted there is never followed) and then
renamed over the target in one atomic step, so an error or Ctrl-C never leaves half a file. The
temporary name carries the writing process's id (``.<name>.<pid>.<random>.tmp<suffix>``), so a
build that stops its workers can remove exactly their leftovers and no one else's.

Every input file is read through :func:`read_input`: regular files only (a FIFO, a device such as
``/dev/zero`` or a folder is refused before any byte is read), at most :data:`MAX_INPUT_BYTES`.
"""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

from bsviz.errors import BsvizError

__all__ = [
    "MAX_INPUT_BYTES",
    "prepare_out_dir",
    "printable",
    "read_input",
    "remove_temporary_files",
    "write_atomically",
]

#: The largest input file bsviz reads (JSON, CSV): 4 MB, about 100 times Hovey's largest file.
MAX_INPUT_BYTES = 4 * 1024 * 1024


def printable(text, limit: int = 120) -> str:
    """``text`` safe to print on a terminal: control characters escaped, at most ``limit`` chars.

    A name read from a file may hold NUL, ESC or newlines; printed raw they could rewrite the
    terminal or forge a second message line.
    """
    text = str(text)
    escaped = "".join(
        ch if ch.isprintable() else ch.encode("unicode_escape").decode("ascii") for ch in text
    )
    return escaped if len(escaped) <= limit else escaped[: limit - 1] + "…"


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_input(path, limit: int = MAX_INPUT_BYTES, what: str = "file") -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them, with one-line errors.

    The file is opened without blocking (a FIFO with no writer would hang a plain ``open``) and
    checked with ``fstat`` on the open descriptor, so it cannot be swapped in between.
    """
    path = Path(path)
    shown = printable(path)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise BsvizError(f"{shown}: no such file; check the path") from None
    except IsADirectoryError:
        raise BsvizError(f"{shown} is a folder, not a {what}; give a file") from None
    except (OSError, ValueError) as exc:  # ValueError: a NUL byte in the path
        reason = getattr(exc, "strerror", None) or str(exc)
        raise BsvizError(f"{shown}: cannot open it ({reason}); give a readable {what}") from None
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise BsvizError(f"{shown} is {_kind(mode)}, not a {what}; give a regular file")
        os.set_blocking(fd, True)
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > limit:
            raise BsvizError(
                f"{shown} is larger than the {limit // (1024 * 1024)} MB limit for input files; "
                "give a smaller file"
            )
        return b"".join(chunks)
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise BsvizError(f"{shown}: cannot read it ({reason}); give a readable {what}") from None
    finally:
        os.close(fd)


def prepare_out_dir(out) -> Path:
    """Create the output folder, or raise a one-line error if it cannot be written."""
    out = Path(out)
    shown = printable(out)
    try:
        if out.exists() and not out.is_dir():
            raise BsvizError(f"--out {shown} is a file, not a folder; choose another with --out")
        out.mkdir(parents=True, exist_ok=True)
    except (OSError, ValueError) as exc:  # ValueError: a NUL byte in the path
        reason = getattr(exc, "strerror", None) or str(exc)
        raise BsvizError(
            f"cannot create output folder {shown}: {reason}; choose another with --out"
        ) from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise BsvizError(f"cannot write to output folder {shown}; choose another with --out")
    return out


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_atomically(path: str | Path, write: Callable[[Path], object]) -> None:
    """Call ``write(tmp)`` on a fresh temporary file beside ``path``, then rename it into place.

    The temporary file keeps ``path``'s suffix (writers such as VTK and matplotlib choose the
    format by it) and is removed whatever happens, Ctrl-C included. The finished file gets the
    usual permissions (0666 less the umask), not mkstemp's private 0600.
    """
    path = Path(path)
    fd, name = tempfile.mkstemp(
        prefix=f".{path.name}.{os.getpid()}.", suffix=f".tmp{path.suffix}", dir=path.parent
    )
    os.close(fd)
    tmp = Path(name)
    try:
        write(tmp)
        if not tmp.is_symlink():
            os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    finally:
        if tmp.exists() or tmp.is_symlink():
            tmp.unlink()


def remove_temporary_files(folder, pids: Iterable[int]) -> list[Path]:
    """Remove the temporary files that processes ``pids`` left in ``folder`` and its subfolders.

    For a build whose workers were stopped before they could clean up (Ctrl-C); only names made
    by :func:`write_atomically` in those processes are touched, never a symlink's target.
    """
    folder = Path(folder)
    removed = []
    for pid in set(pids):
        for pattern in (f".*.{pid}.*.tmp*", f"*/.*.{pid}.*.tmp*"):
            for tmp in folder.glob(pattern):
                try:
                    tmp.unlink()  # unlinks a symlink itself, never what it points to
                    removed.append(tmp)
                except OSError:
                    pass
    return removed
