"""The lock that holds a run folder for one writer: ``.NAME.lock`` beside ``--out``.

The lock file is opened without following a link (a link planted at its name is
refused, never written through), created with mode 0600, and removed when the writer
is done, so no run leaves it behind.

Removing a lock file races with a second writer that opened it just before: that one
would then lock a file no longer in the folder while a third creates a new one, and
both would write. So the holder removes the file while it still holds the lock, and a
writer that gets the lock checks that the name still leads to the file it locked
(same device and inode); when it does not, the lock it got is a removed one and it
opens the name again.
"""

from __future__ import annotations

import errno
import fcntl
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from sumo_erss.errors import InputError

#: how often a writer opens the lock again after finding its lock file removed
_REOPENS = 20


def _open_lock(lock_path: Path, out_dir: Path) -> int:
    flags = os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC
    try:
        return os.open(lock_path, flags, 0o600)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputError(
                f"--out {out_dir}: {lock_path} is a symbolic link, not a lock file; "
                "remove it or give another --out"
            ) from None
        raise InputError(f"--out {out_dir}: folder cannot be written ({exc.strerror})") from None


def _still_there(fd: int, lock_path: Path) -> bool:
    """The name ``lock_path`` still leads to the file open as ``fd``."""
    try:
        st = os.stat(lock_path, follow_symlinks=False)
    except FileNotFoundError:
        return False
    mine = os.fstat(fd)
    return (st.st_dev, st.st_ino) == (mine.st_dev, mine.st_ino)


@contextmanager
def folder_lock(out_dir: Path) -> Iterator[None]:
    """Hold ``.NAME.lock`` beside ``out_dir`` for the block; InputError when another
    writer holds it. The parent folder must exist."""
    lock_path = out_dir.parent / f".{out_dir.name}.lock"
    for _ in range(_REOPENS):
        fd = _open_lock(lock_path, out_dir)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise InputError(
                f"--out {out_dir}: another run is writing this folder; wait for it or give "
                "another --out"
            ) from None
        if _still_there(fd, lock_path):
            break
        os.close(fd)  # a lock file its holder removed: open the name again
    else:
        raise InputError(f"--out {out_dir}: the lock {lock_path} keeps changing; try again")
    try:
        yield
    finally:
        try:
            if _still_there(fd, lock_path):  # (never a file put in its place)
                os.unlink(lock_path)  # while still locked: see the module's docstring
        except OSError:
            pass
        finally:
            os.close(fd)
