"""Output files written whole or not at all, and never over something that is not a regular file.

A file is written to a temporary file in its folder, `.NAME.orthoglide-PID-XXXXXXXX.tmp`, then renamed
over NAME, so that an interrupted command leaves the old file or the new one, never half of one. A
target that exists and is not a regular file (a folder, a symbolic link, a device such as /dev/null,
a FIFO, a socket) is refused with an OSError: renaming over it would destroy it, and writing through
it is no write of a file (a link to /dev/stdout would replace whatever standard output is). A
replaced file keeps its permission bits (and, where allowed, its owner); a new one gets 0666 less the
umask. A temporary file whose process no longer runs on this machine (killed before its rename) is
removed by the next write into its folder.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import stat
import tempfile
from pathlib import Path

TEMPORARY = re.compile(r"\..*\.orthoglide-(\d+)-[a-z0-9_]{8}\.tmp", re.DOTALL)
"""The names of this module's temporary files; group 1 is the writer's process id."""

NAME_KEPT = 64
"""Characters of the target's name kept in a temporary file's name (which must stay within NAME_MAX)."""

KINDS = {stat.S_ISDIR: "a folder", stat.S_ISLNK: "a symbolic link", stat.S_ISCHR: "a character device", stat.S_ISBLK: "a block device",
         stat.S_ISFIFO: "a FIFO", stat.S_ISSOCK: "a socket"}


def check_target(path: Path) -> os.stat_result | None:
    """The status of the regular file `path`, None if it does not exist; FileExistsError if it exists
    and is something else (a symbolic link included), the OSError of lstat() if it cannot be looked at."""
    try:
        status = os.lstat(path)
    except FileNotFoundError:
        return None
    if not stat.S_ISREG(status.st_mode):
        kind = next((name for test, name in KINDS.items() if test(status.st_mode)), "not a regular file")
        raise FileExistsError(errno.EEXIST, f"it exists and is {kind}, not a regular file", str(path))
    return status


def write_atomic(path: Path, data: str | bytes) -> None:
    """Write `path` whole or not at all (temporary file in the same folder, then rename); see the module."""
    existing = check_target(path)
    remove_stale(path.parent)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name[:NAME_KEPT]}.orthoglide-{os.getpid()}-", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data.encode("utf-8") if isinstance(data, str) else data)
        if existing is None:
            os.chmod(tmp, 0o666 & ~_umask())  # mkstemp's 0600 would otherwise stick
        else:
            with contextlib.suppress(OSError):  # only root may give a file away
                os.chown(tmp, existing.st_uid, existing.st_gid)
            os.chmod(tmp, stat.S_IMODE(existing.st_mode))
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def remove_stale(folder: Path) -> None:
    """Remove the temporary files of this module in `folder` whose writing process no longer runs."""
    if os.name != "posix":  # process ids are checked with kill(pid, 0)
        return
    with contextlib.suppress(OSError), os.scandir(folder) as entries:
        for entry in entries:
            match = TEMPORARY.fullmatch(entry.name)
            if match and not _running(int(match[1])) and entry.is_file(follow_symlinks=False):
                with contextlib.suppress(OSError):
                    os.unlink(entry.path)


def _running(pid: int) -> bool:
    """Whether a process `pid` runs (or may run: one of another user, an id out of range)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (OSError, OverflowError):
        return True
    return True


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
