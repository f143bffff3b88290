"""Writing output files safely: the one place bsviz creates files (every layer may use it).

Every file is written to a temporary file created with :func:`tempfile.mkstemp` in the target
folder (``O_EXCL``, a random name, so a symlink planted there is never followed) and then renamed
over the target in one atomic step, so an error or Ctrl-C never leaves half a file.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

from bsviz.errors import BsvizError

__all__ = ["prepare_out_dir", "write_atomically"]


def prepare_out_dir(out) -> Path:
    """Create the output folder, or raise a one-line error if it cannot be written."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise BsvizError(f"--out {out} is a file, not a folder; choose another with --out")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise BsvizError(
            f"cannot create output folder {out}: {exc.strerror}; choose another with --out"
        ) from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise BsvizError(f"cannot write to output folder {out}; choose another with --out")
    return out


def write_atomically(path: str | Path, write: Callable[[Path], object]) -> None:
    """Call ``write(tmp)`` on a fresh temporary file beside ``path``, then rename it into place.

    The temporary file keeps ``path``'s suffix (writers such as VTK and matplotlib choose the
    format by it) and is removed whatever happens, Ctrl-C included.
    """
    path = Path(path)
    fd, name = tempfile.mkstemp(
        prefix=f".{path.name}.", suffix=f".tmp{path.suffix}", dir=path.parent
    )
    os.close(fd)
    tmp = Path(name)
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists() or tmp.is_symlink():
            tmp.unlink()
