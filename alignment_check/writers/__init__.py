"""Writers: text, JSON and Excel render the same report records (``report.py``)."""

from __future__ import annotations

import os
import tempfile
from typing import Callable


def atomic_write(path: str, save: Callable[[str], None]) -> None:
    """Write through a temporary file beside ``path``, then rename it over the target.

    ``save`` writes the temporary file; on any failure (or Ctrl-C) it is removed and the old
    target, if any, is left whole.
    """
    directory = os.path.dirname(os.path.abspath(path))
    suffix = os.path.splitext(path)[1]
    fd, tmp = tempfile.mkstemp(prefix=".aligncheck-", suffix=suffix, dir=directory)
    os.close(fd)
    try:
        save(tmp)
        # mkstemp makes the file private (0600); a report gets the usual mode (umask).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
