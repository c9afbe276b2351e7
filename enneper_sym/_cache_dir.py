"""Where Numba caches the compiled kernels when it cannot use its own places.

Numba caches next to each source (``__pycache__``) or, failing that, in the user-wide cache
(``~/.cache/numba``); if neither is writable (a read-only install with no writable HOME and
no ``NUMBA_CACHE_DIR``) every ``cache=True`` function fails with "cannot cache function".
Then the cache goes to a private folder in the temporary directory, with a note.
"""

from __future__ import annotations

import os
import stat
import sys
import tempfile
from pathlib import Path

# The package folders that hold cache=True functions.
_FOLDERS = ("", "generated", "integrators", "bench")


def _writable(folder: Path) -> bool:
    """What Numba checks (``ensure_cache_path``): the folder can be made and written."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
        return True
    except OSError:
        return False


def _user_wide() -> Path:
    from numba.misc.appdirs import AppDirs

    return Path(AppDirs(appname="numba", appauthor=False).user_cache_dir)


def _private_temporary() -> Path:
    """A folder only this user can write (reused across processes, so the kernels compile
    once); a fresh one if the usual name is taken by someone else or not safe."""
    folder = Path(tempfile.gettempdir()) / f"enneper-sym-numba-{os.getuid()}"
    try:
        folder.mkdir(mode=0o700, exist_ok=True)
        info = folder.lstat()
        if (stat.S_ISDIR(info.st_mode) and info.st_uid == os.getuid()
                and not info.st_mode & (stat.S_IWGRP | stat.S_IWOTH) and _writable(folder)):
            return folder
    except OSError:
        pass
    return Path(tempfile.mkdtemp(prefix="enneper-sym-numba-"))


def ensure() -> str | None:
    """Point Numba at a private temporary cache if it has nowhere to write; the note said,
    or None."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    here = Path(__file__).parent
    if all(_writable(here / name / "__pycache__") for name in _FOLDERS if (here / name).is_dir()):
        return None
    if _writable(_user_wide()):
        return None
    try:
        folder = _private_temporary()
    except OSError as err:
        return f"no writable Numba cache anywhere ({err}): set NUMBA_CACHE_DIR"
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    if "numba" in sys.modules:  # numba read its configuration already
        from numba.core import config

        config.CACHE_DIR = str(folder)
    return (f"the install and the user cache ({_user_wide()}) are not writable: compiled "
            f"kernels are cached in {folder} (set NUMBA_CACHE_DIR to choose)")
