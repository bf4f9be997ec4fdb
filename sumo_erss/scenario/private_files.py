"""Files of this user's own in the shared temporary folder, safe against other users.

The system's temporary folder is shared: anyone may create a name there first, a
symbolic link included. So the files generated for a run (scenario/flows.py) live in a
folder of this user's own, ``sumo-erss-<name>-<uid>``, used only when it is a real
folder (not a link), owned by this user and closed to everyone else (mode 0700); a
file is written under a random name with exclusive creation and then renamed into
place (a rename replaces a link planted at the name, it never writes through it), and
a file found there is used only when it is a regular file of this user's whose
content is exactly what would be written. When the folder is not usable (someone
else's, open to others, a link), a new private folder is made for this call alone.

A content-named file outlives the call that wrote it (the scenario that names it can
be run again, or printed), which is why this is a per-user cache and not a per-run
folder deleted at the end: no caller is in a position to know when it is last read.
"""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path

#: what a private folder's mode may have beyond the owner's bits: nothing
_OTHERS = stat.S_IRWXG | stat.S_IRWXO


def _usable(folder: Path) -> bool:
    """``folder`` is a real folder (not a link) of this user's, closed to others."""
    try:
        fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW)
    except OSError:
        return False
    try:
        st = os.fstat(fd)
        return st.st_uid == os.getuid() and not st.st_mode & _OTHERS
    finally:
        os.close(fd)


def private_folder(name: str) -> Path:
    """This user's own folder ``sumo-erss-<name>-<uid>`` in the temporary folder, made
    (mode 0700) if missing; a new private folder of its own when that one is not usable."""
    base = Path(tempfile.gettempdir())
    folder = base / f"sumo-erss-{name}-{os.getuid()}"
    try:
        os.mkdir(folder, 0o700)  # (never follows a link at the name: EEXIST)
    except FileExistsError:
        pass
    except OSError:
        return Path(tempfile.mkdtemp(prefix=f"sumo-erss-{name}-"))
    if _usable(folder):
        return folder
    return Path(tempfile.mkdtemp(prefix=f"sumo-erss-{name}-"))


def read_own(path: Path) -> str | None:
    """The text of ``path`` if it is a regular file of this user's (not a link), else None."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW)
    except OSError:
        return None
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(f.fileno())
        if not stat.S_ISREG(st.st_mode) or st.st_uid != os.getuid():
            return None
        return f.read().decode("utf-8", errors="replace")


def write_private(folder: Path, name: str, text: str) -> Path:
    """``folder / name`` holding ``text``: kept when it already holds exactly that, else
    written under a random name (exclusive creation, mode 0600) and renamed into place,
    atomically (a concurrent writer of the same text leaves the same file)."""
    path = folder / name
    if read_own(path) == text:
        return path
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(text.encode("utf-8"))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
