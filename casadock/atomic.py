"""Atomic file writes: a temporary file in the target's folder, renamed over the target; and
a folder of outputs written aside and moved into place whole.

A reader (or a user after Ctrl-C) sees the whole old file or the whole new one, never a
truncated file under the final name. Temporary names come from :func:`tempfile.mkstemp`
(random, exclusive creation), not from anything a second process could share; they carry the
writer's process id (``.NAME.PID.XXXX.tmp``), so that what a killed writer (SIGKILL: no clean
up runs) left is recognised and removed by the next writer into that folder (:func:`remove_stale`).
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import shutil
import tempfile
import time
from pathlib import Path

#: A temporary entry's name: ``.NAME.PID.RANDOM.tmp``.
_TEMPORARY = re.compile(r"^\..*\.(\d+)\.[^.]+\.tmp$")
#: Age [s] beyond which a temporary entry of a process that is gone is stale (younger ones may
#: belong to a process of another PID namespace sharing the folder, mid-write).
STALE_AGE = 60.0
#: The folders already swept by this process.
_swept: set[str] = set()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True  # someone else's process, or no such number: leave it
    return True


def remove_stale(folder, age: float = STALE_AGE) -> None:
    """Remove the temporary entries (files or folders) in ``folder`` whose writer's process is
    gone and that are older than ``age`` seconds: what a SIGKILL left mid-write. Once per
    folder and process; errors (a folder one cannot list) are left to the write itself."""
    key = os.path.realpath(folder)
    if key in _swept:
        return
    _swept.add(key)
    now = time.time()
    with contextlib.suppress(OSError):
        for entry in os.scandir(folder):
            m = _TEMPORARY.match(entry.name)
            if not m or int(m.group(1)) == os.getpid() or _alive(int(m.group(1))):
                continue
            with contextlib.suppress(OSError):
                if now - entry.stat(follow_symlinks=False).st_mtime < age:
                    continue
                if entry.is_dir(follow_symlinks=False):
                    shutil.rmtree(entry.path)
                else:
                    os.unlink(entry.path)


def temporary_name(name: str) -> str:
    """The prefix of a temporary entry for ``name`` (mkstemp or mkdtemp add the random part
    and ``.tmp``)."""
    return f".{name}.{os.getpid()}."


@contextlib.contextmanager
def atomic_path(path, mode: int = 0o644):
    """Yield a temporary path beside ``path``; on a clean exit it replaces ``path``, on an
    exception it is removed."""
    path = Path(path)
    remove_stale(path.parent)
    fd, tmp = tempfile.mkstemp(prefix=temporary_name(path.name), suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError) and not exc.filename:  # a full disk's write names no file
            exc.filename = str(path)
        raise


def write_bytes(path, data: bytes, mode: int = 0o644) -> None:
    with atomic_path(path, mode) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())


def write_text(path, text: str, mode: int = 0o644) -> None:
    write_bytes(path, text.encode("utf-8"), mode)


def staging_folder(folder: Path) -> Path:
    """A new temporary folder inside ``folder`` (created if need be) for a run's outputs, which
    :func:`move_into` moves into ``folder`` whole."""
    folder.mkdir(parents=True, exist_ok=True)
    remove_stale(folder)
    return Path(tempfile.mkdtemp(prefix=temporary_name("casadock-out"), suffix=".tmp", dir=folder))


def move_into(staging: Path, folder: Path) -> None:
    """Move every entry of ``staging`` into ``folder``, replacing those of the same names, under
    an exclusive lock on ``folder``, then remove ``staging``: two runs into one folder leave
    the whole of one run's files or of the other's, never a mix; entries of other names (a
    user's own files, another command's outputs) are left alone."""
    fd = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        for entry in sorted(staging.iterdir()):
            target = folder / entry.name
            if entry.is_dir() and target.is_dir() and not target.is_symlink():
                aside = Path(tempfile.mkdtemp(prefix=temporary_name(entry.name), suffix=".tmp", dir=folder))
                os.replace(target, aside / entry.name)
                os.replace(entry, target)
                shutil.rmtree(aside, ignore_errors=True)
            else:
                os.replace(entry, target)
        staging.rmdir()
    finally:
        os.close(fd)  # releases the lock
