"""Where the command line's output goes: the report on stdout (kept going past a closed pipe),
lines for people on stderr, the workbook and the files ``--out`` names (checked before any
work), the progress line."""

from __future__ import annotations

import errno
import io
import os
import sys
import time
from collections.abc import Iterable


from ..phrasebook import say
from ..files import os_reason, refuse_input_out
from ..words import term, usage


def write_all(out, data: bytes) -> None:
    """``data`` written whole to the binary stream ``out``. An unbuffered stdout (``python -u``,
    ``PYTHONUNBUFFERED``) is the file itself, whose ``write`` may take only part of it — at a
    file-size limit or on a full disk — and says so only in its count: the rest is written on
    until the stream raises the reason (the report was cut at 1024 bytes, exit 1, not a word)."""
    view = memoryview(data)
    while view:
        n = out.write(view)
        if not n:  # None: it would block; 0: it takes nothing
            raise OSError(errno.EAGAIN if n is None else errno.EIO, "stdout takes no more output")
        view = view[n:]


def err(msg: str) -> None:
    """A line for people on stderr, control characters and non-UTF-8 bytes escaped."""
    from ..writers.text import safe

    try:
        print(safe(msg), file=sys.stderr, flush=True)
    except (OSError, ValueError, AttributeError):
        pass  # stderr closed: nowhere left to say it


class Output:
    """stdout for the report: the first failed write (closed pipe, full disk, closed stdout)
    is kept, not raised, so the workbook is still written; the run then ends with exit 2 and
    one line saying so — except a pipe its reader closed (``| head``), which ends quietly with
    the report's exit code."""

    def __init__(self, lang: str = "en") -> None:
        self.error: str | None = None
        self.lang = lang

    def _fail(self, exc: BaseException | None) -> None:
        from ..files import os_reason
        from ..phrasebook import say

        if self.error is None:
            if isinstance(exc, BrokenPipeError):
                # `aligncheck … | head`: the reader has what it wanted. Nothing more is written and
                # nothing is said: the run ends with the report's exit code, as other Unix tools
                # end quietly on a closed pipe (the workbook is still written).
                self.error = ""
            elif exc is None:
                self.error = say("cli.stdout-closed", self.lang)
            else:
                why = os_reason(exc) if isinstance(exc, OSError) else None
                self.error = say("cli.stdout-cannot-write", self.lang, str(exc) if why is None else
                                 (why.zh if self.lang == "zh" else why.en))

    def lines(self, lines: Iterable[str]) -> None:
        if self.error is not None:  # a write failed before (or the pipe was closed: "")
            return
        raw = getattr(sys.stdout, "buffer", None)
        if isinstance(raw, io.RawIOBase):  # unbuffered (python -u): the text layer drops a short write
            return self._raw_lines(raw, lines)
        self._text_lines(lines)

    def _raw_lines(self, raw, lines: Iterable[str]) -> None:
        """The lines encoded as stdout's text layer would, each written whole."""
        enc, errors = sys.stdout.encoding or "utf-8", sys.stdout.errors or "strict"
        try:
            sys.stdout.flush()
            for line in lines:
                write_all(raw, (line + "\n").encode(enc, errors))
        except (OSError, ValueError) as exc:
            self._fail(exc)

    def _text_lines(self, lines: Iterable[str]) -> None:
        if self.error is not None:
            return
        if sys.stdout is None:
            return self._fail(None)
        try:
            write = sys.stdout.write
            for line in lines:
                write(line + "\n")
            sys.stdout.flush()
        except (OSError, ValueError) as exc:
            self._fail(exc)

    def data(self, data: bytes) -> None:
        """A line of UTF-8 output (the JSON report) as it is, whatever stdout's text encoding."""
        if self.error is not None:
            return
        if sys.stdout is None:
            return self._fail(None)
        try:
            sys.stdout.flush()
            out = getattr(sys.stdout, "buffer", None)
            if out is None:
                sys.stdout.write(data.decode("utf-8") + "\n")
                sys.stdout.flush()
                return
            write_all(out, data + b"\n")
            out.flush()
        except (OSError, ValueError) as exc:
            self._fail(exc)

    def finish(self, code: int) -> int:
        """``code``, or 2 (said on stderr) where the report could not be written whole (a pipe
        its reader closed is no failure: ``code``, quietly)."""
        if self.error:
            from ..phrasebook import say

            err(say("cli.error", self.lang, self.error))
            return 2
        return code


def write_workbook(report, out: str, simulation: bool = False, **kwargs) -> None:
    """The workbook (``simulation``: ``simulate``'s), or a one-line UsageError (full disk,
    file-size limit, folder gone)."""
    from ..writers import xlsx as excel

    try:
        (excel.write_simulation if simulation else excel.write)(report, out, **kwargs)
    except OSError as exc:
        raise usage("usage.workbook-left", out, os_reason(exc)) from None


def check_out(out: str | None, inputs: list[str]) -> None:
    """Refuse an ``--out`` that cannot be written, or that names an input (a manifest too),
    before any file is checked: a batch is never run for a report that cannot be saved."""
    if not out:
        return
    target = os.path.abspath(out)
    folder = os.path.dirname(target)
    if not os.path.isdir(folder):
        raise usage("usage.out-no-folder", out, folder)
    if os.path.isdir(target):
        raise usage("usage.out-is-folder", out)
    if os.path.exists(target):
        _check_replaceable(out, target, inputs)
    if not out.lower().endswith(".xlsx"):
        raise usage("usage.out-xlsx", out)
    _check_writable(out, folder)


def _check_replaceable(out: str, target: str, inputs: list[str]) -> None:
    """An existing ``--out`` is replaced only where it is a regular file and no input."""
    refuse_input_out(out, inputs)
    if not os.path.isfile(target):
        raise usage("usage.out-not-regular", out)


def _check_writable(out: str, folder: str) -> None:
    """The report is written beside the target and renamed: that must be possible."""
    import tempfile

    try:
        fd, probe = tempfile.mkstemp(prefix=".aligncheck-probe-", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise usage("usage.out-cannot-write", out, folder, os_reason(exc)) from None


def check_toml_out(out: str | None, inputs: list[str], what: str = "vehicle") -> None:
    """Refuse a ``--out`` (a vehicle or ruleset file) that is not a .toml file or that names an input."""
    if not out:
        return
    if not out.lower().endswith(".toml"):
        raise usage("usage.out-toml", out, term(what))
    refuse_input_out(out, inputs, "usage.out-names-input")


def progress(done: int, total: int, failed: int, started: float, lang: str = "en") -> None:
    """The batch's progress on stderr (a bar on a terminal, a line per file otherwise), in
    ``lang``."""
    try:
        _show_progress(done, total, failed, started, lang)
    except (OSError, ValueError, AttributeError):
        pass  # stderr closed: the batch goes on without progress


def _show_progress(done: int, total: int, failed: int, started: float, lang: str = "en") -> None:
    elapsed = time.monotonic() - started
    eta = elapsed / done * (total - done) if done else 0.0
    # "failed" as the summary line counts it: the files and the profiles that could not be checked.
    line = say("cli.progress", lang, done=done, total=total, failed=failed, eta=eta)
    if sys.stderr.isatty():
        width = 30
        filled = int(width * done / total) if total else width
        print(f"\r[{'#' * filled}{'.' * (width - filled)}] {line}", end="" if done < total else "\n",
              file=sys.stderr, flush=True)
    else:
        print(line, file=sys.stderr, flush=True)
