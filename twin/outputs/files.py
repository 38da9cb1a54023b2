"""Writing a run's files safely: each to a temporary name then renamed, and every path checked first."""

from __future__ import annotations

import contextlib
import fcntl
import json
import math
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from twin.errors import OutputError, WriteError


def write_atomic(path: Path, write: Callable[[Path], object]) -> None:
    """Call `write(tmp)` on a temporary file beside `path`, then rename it: readers never see half a file.

    What `write` returns (`Path.write_text`'s count, say) is ignored.
    """
    _refuse_special(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with temporary_beside(path) as tmp:
        write(tmp)
        os.replace(tmp, path)


@contextlib.contextmanager
def temporary_beside(path: Path) -> Iterator[Path]:
    """A temporary file name in `path`'s folder (removed on the way out unless renamed), usual permissions."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(name, 0o666 & ~umask)  # mkstemp creates 0600; give the file the usual permissions
    try:
        yield Path(name)
    finally:
        Path(name).unlink(missing_ok=True)


def finite_json(data: Any) -> Any:
    """`data` with non-finite floats as None, so the file is strict JSON (a metric that diverged reads as null)."""
    if isinstance(data, float):
        return data if math.isfinite(data) else None
    if isinstance(data, dict):
        return {k: finite_json(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [finite_json(v) for v in data]
    return data


def write_json(path: Path, data: Any) -> None:
    text = json.dumps(finite_json(data), indent=2, allow_nan=False, ensure_ascii=False) + "\n"
    write_atomic(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def _refuse_special(path: Path, option: str = "") -> None:
    """A device, FIFO or socket is never replaced by a file (renaming over /dev/null would do just that)."""
    if path.exists() and not path.is_file() and not path.is_dir():
        raise OutputError(f"{option + ' ' if option else ''}{path}: not a regular file; allowed: a file name")


def check_free_space(folder: Path, needed_bytes: int, what: str) -> None:
    """Refuse to start writing `what` where fewer than `needed_bytes` are free (a full disk stalls writers)."""
    free = shutil.disk_usage(_nearest_existing(folder)).free
    if free < needed_bytes:
        raise WriteError(f"{what}: {free / 1e6:.1f} MB free in {folder}, about {needed_bytes / 1e6:.1f} MB needed")


def _nearest_existing(path: Path) -> Path:
    path = path.absolute()
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


NAME_MAX = 255  # bytes in one file or folder name (Linux, macOS, Windows filesystems)


def overlong_name(path: Path) -> str | None:
    """Why `path` cannot exist on a file system (a name over NAME_MAX bytes), or None: the OS would say so late."""
    for part in path.parts:
        size = len(os.fsencode(part))
        if size > NAME_MAX:
            return f"{part[:20]!r}…: a name of {size} bytes; allowed: at most {NAME_MAX} bytes per name"
    return None


def check_output_dir(path: Path, option: str) -> None:
    """Refuse (OutputError naming `option`) a folder that cannot be created or written, before any work."""
    too_long = overlong_name(path)
    if too_long:
        raise OutputError(f"{option} {too_long}")
    if path.exists() and not path.is_dir():
        raise OutputError(f"{option} {path}: is a file; allowed: a folder (it is created if missing)")
    base = _nearest_existing(path)
    if not base.is_dir():
        raise OutputError(f"{option} {path}: {base} is a file, so the folder cannot be made")
    try:  # a real write, not access(): that says yes to root on a read-only mount
        with tempfile.TemporaryFile(dir=base):
            pass
    except OSError as exc:
        raise OutputError(f"{option} {path}: {base} cannot be written ({exc.strerror})") from None


def check_output_file(path: Path, option: str) -> None:
    """Refuse a file path that is a folder, a device, or lies where it cannot be written, before any work."""
    too_long = overlong_name(path)
    if too_long:
        raise OutputError(f"{option} {too_long}")
    if path.is_dir():
        raise OutputError(f"{option} {path}: is a folder; allowed: a file name")
    _refuse_special(path, option)
    check_output_dir(path.parent if str(path.parent) else Path("."), option)


@contextlib.contextmanager
def locked_folder(folder: Path) -> Iterator[None]:
    """Hold an exclusive lock on `folder` (flock on the folder itself): two saves into one folder take turns."""
    folder.mkdir(parents=True, exist_ok=True)
    fd = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing releases the lock


@contextlib.contextmanager
def staging_folder(folder: Path) -> Iterator[Path]:
    """A hidden temporary folder inside `folder` (same file system, so its files rename into place), removed after.

    Call it holding the folder's lock (`locked_folder`): a staging folder left by a save that was
    killed is then nobody's, and is removed first.
    """
    for left in folder.glob(".saving-*"):
        shutil.rmtree(left, ignore_errors=True)
    staged = Path(tempfile.mkdtemp(prefix=".saving-", dir=folder))
    try:
        yield staged
    finally:
        shutil.rmtree(staged, ignore_errors=True)
