"""Opening input files safely: only regular files, never blocking (a value-level helper).

The readers open their inputs through :func:`open_regular`, and the workbook's cover hashes the
inputs it lists through it: a FIFO, a device or a folder is refused, named for what it is, before
anything reads it (``docs/security.md``). Outputs never replace an input (:func:`refuse_input_out`,
the CLI's ``--out`` and the API's ``to_excel``/``out=`` alike).
"""

from __future__ import annotations

import errno
import os
import stat
from collections.abc import Iterable

from .errors import InputError, UsageError
from .phrasebook import BOOK, Both, say


#: What a path that is no regular file is (the phrasebook's ``arg.`` ids).
_KINDS = ((stat.S_ISDIR, "arg.folder"), (stat.S_ISFIFO, "arg.fifo"), (stat.S_ISCHR, "arg.char-device"),
          (stat.S_ISBLK, "arg.block-device"), (stat.S_ISSOCK, "arg.socket"))


def os_reason(exc: OSError) -> Both:
    """Why the system could not open or read a file, in both languages: its own words (the
    ``strerror``) and, for the usual errno values, the phrasebook's Chinese (``os.`` ids)."""
    en = exc.strerror or str(exc)
    key = "os." + errno.errorcode.get(exc.errno or 0, "")
    return Both(en, say(key, "zh") if exc.strerror and key in BOOK else en)


def _both(key: str) -> Both:
    return Both(say(key, "en"), say(key, "zh"))


def _failure(path: str, key: str, *args) -> InputError:
    """An input error from the phrasebook's ``key`` (``words.failure``, for a module that
    imports only values)."""
    return InputError(path, say(key, "en", *(a.en if isinstance(a, Both) else a for a in args)), None,
                      (key, *args))


def _not_regular(path: str, mode: int) -> InputError:
    kind = next((name for test, name in _KINDS if test(mode)), "arg.not-regular")
    if stat.S_ISDIR(mode):
        try:
            os.listdir(path)
        except OSError as exc:
            return _failure(path, "file.folder-unreadable", os_reason(exc))
    return _failure(path, "file.not-regular", _both(kind))


def check_regular(path: str) -> None:
    """Refuse anything but a regular file (after following symlinks) before it is opened.

    A FIFO blocks its reader for ever, a device such as /dev/zero never ends (and says its
    size is 0), a folder is no input: each is an :class:`InputError` saying what it is.
    """
    try:
        mode = os.stat(path).st_mode
    except OSError as exc:
        raise _failure(path, "file.cannot-read", os_reason(exc)) from None
    except ValueError:  # a NUL byte: the API's caller's string, no file can be named so
        raise _failure(path, "file.nul-path") from None
    if not stat.S_ISREG(mode):
        raise _not_regular(path, mode)


def open_regular(path: str):
    """A binary file object for a regular file, else an :class:`InputError` (nothing blocks).

    Checked before opening (:func:`check_regular`) and again on the opened descriptor, opened
    non-blocking, so a file swapped for a FIFO between the two cannot hang the reader.
    """
    check_regular(path)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise _failure(path, "file.cannot-read", os_reason(exc)) from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        raise _not_regular(path, mode)
    return os.fdopen(fd, "rb")


def names_an_input(out: str, inputs: Iterable[str | None]) -> bool:
    """Whether writing ``out`` would replace one of ``inputs``: the same path, or the same file
    under another name (a symlink or a hard link to it: ``os.path.samefile``)."""
    try:
        target = os.path.abspath(out)
    except ValueError:  # a NUL byte: names no file
        return False
    for p in inputs:
        if not p:
            continue
        try:
            if os.path.abspath(p) == target or (
                    os.path.exists(p) and os.path.exists(target) and os.path.samefile(p, target)):
                return True
        except (OSError, ValueError):
            pass
    return False


def refuse_input_out(out: str, inputs: Iterable[str | None],
                     key: str = "usage.out-is-input") -> None:
    """A :class:`UsageError` (the phrasebook's ``key``, naming ``out``) where ``out`` names an
    input (:func:`names_an_input`): inputs are never overwritten, from the CLI or the API."""
    if names_an_input(out, inputs):
        raise UsageError(say(key, "en", out), (key, out))
