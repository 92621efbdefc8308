"""Command line: the only place that prints, reads argv or exits.

stdout is the product (findings, JSON, tables); stderr is for people (progress, notes, errors).
Exit codes: 0 no error-level finding, 1 at least one, 2 usage/ruleset error or an unreadable
input (2 wins over 1); 130 for Ctrl-C, 128 + the signal for SIGTERM and SIGHUP.

``parsers`` holds the one argparse tree, ``commands`` the commands, ``output`` stdout, stderr
and the files ``--out`` names; this module sets the process up (signals, encodings, library
log lines) and turns every exception into its one line and exit code.
"""

from __future__ import annotations

import os
import sys
from types import FrameType
from typing import Any, cast
from collections.abc import Callable

from ..errors import AlignCheckError, ConfigError
from .output import err as _err
from .parsers import SUBCOMMANDS, parse

__all__ = ["SUBCOMMANDS", "collect", "entry", "main"]


def collect(paths: list[str], refused: dict[str, str] | None = None) -> tuple[list[str], int]:
    """Files to check, in a stable order, and how many other files a folder walk skipped
    (``api.collect``: unreadable folders and symlinks out of the folder go to ``refused``)."""
    from ..api import collect as api_collect

    return api_collect(paths, refused)


class _Terminated(KeyboardInterrupt):
    """SIGTERM (or SIGHUP), raised like Ctrl-C so the batch ends the same way: workers
    ended, nothing written."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _on_signal(signum: int, frame: FrameType | None) -> None:
    raise _Terminated(signum)


def _setup_process(argv: list[str]) -> dict[int, Any]:
    """Signals, output encodings and library log lines for a run of the command line; the
    signal handlers it replaced are returned (:func:`main` puts them back)."""
    import signal

    # A file-size limit (ulimit -f) makes writes fail with EFBIG instead of killing us;
    # SIGTERM and SIGHUP end a batch like Ctrl-C.
    wanted: dict[str, Any] = {"SIGXFSZ": signal.SIG_IGN, "SIGTERM": _on_signal, "SIGHUP": _on_signal}
    old: dict[int, Any] = {}
    for name, handler in wanted.items():
        if hasattr(signal, name):
            try:
                old[getattr(signal, name)] = signal.signal(getattr(signal, name), handler)
            except ValueError:  # not the main thread (an embedding program): leave its signals
                pass
    old[_UNRAISABLE] = sys.unraisablehook
    sys.unraisablehook = _unraisable(verbose=bool({"-v", "--verbose"} & set(argv)))
    for stream in (sys.stdout, sys.stderr):
        try:  # a terminal that cannot show a character gets an escape, never an exception
            stream.reconfigure(errors="backslashreplace")  # type: ignore[union-attr]
        except (AttributeError, ValueError, OSError):
            pass
    _route_library_logs(quiet=bool({"-q", "--quiet"} & set(argv)), verbose=bool({"-v", "--verbose"} & set(argv)))
    return old


_UNRAISABLE = -1  # the key under which _setup_process keeps the replaced sys.unraisablehook


def _unraisable(verbose: bool):
    """``sys.unraisablehook`` for a run: an error no one can catch (a library's ``__del__``
    closing a file on a full disk or past ``ulimit -f``: XlsxWriter leaves its zip open when a
    write fails) is one line, not 'Exception ignored ... Traceback'; an OSError says nothing
    (its cause was said where the write failed). ``-v``: Python's own report."""
    def hook(u) -> None:
        if verbose:
            sys.__unraisablehook__(u)
        elif not isinstance(u.exc_value, OSError):
            _err(f"aligncheck: ignored in {type(u.object).__name__}: {u.exc_type.__name__}: {u.exc_value}")
    return hook


class _LibraryLog:
    """Library log lines (ezdxf's, openpyxl's) through -q/-v: none under -q, errors by default
    (a reader reports what the library repaired as issues already), warnings too under -v
    (ezdxf's notes are dozens a drawing); each as one escaped line (their text can carry a
    drawing's control bytes)."""

    handler: Any = None

    @classmethod
    def install(cls, level: int | None) -> None:
        import logging

        class Handler(logging.Handler):
            def emit(self, record: logging.LogRecord) -> None:
                try:
                    _err(f"aligncheck: {record.name}: {record.levelname.lower()}: {record.getMessage()}")
                except Exception:
                    pass
        root = logging.getLogger()
        if cls.handler is None:
            cls.handler = Handler()
            root.addHandler(cls.handler)
        cls.handler.setLevel(logging.CRITICAL + 1 if level is None else level)
        for name in ("ezdxf", "openpyxl"):
            logging.getLogger(name).setLevel(logging.CRITICAL + 1 if level is None else level)


def _route_library_logs(quiet: bool, verbose: bool) -> None:
    """Library log lines through -q/-v (:class:`_LibraryLog`), set up when :mod:`logging` is
    first imported (by ezdxf, openpyxl...), not before: a run that loads no such library never
    imports it (a fifth of a small file's start-up)."""

    def install() -> None:
        import logging

        _LibraryLog.install(None if quiet else (logging.WARNING if verbose else logging.ERROR))

    if "logging" in sys.modules:
        install()
    else:
        _AfterImport.watch("logging", install)


class _AfterImport:
    """A meta-path finder that runs a callback once a module has been imported (executed), so
    that a library's set-up waits until something imports the library."""

    def __init__(self, name: str, callback: Callable[[], None]):
        self.name, self.callback = name, callback

    @classmethod
    def watch(cls, name: str, callback: Callable[[], None]) -> None:
        sys.meta_path[:] = [f for f in sys.meta_path if not (isinstance(f, cls) and f.name == name)]
        sys.meta_path.insert(0, cls(name, callback))

    def find_spec(self, fullname: str, path: Any = None, target: Any = None) -> Any:
        if fullname != self.name:
            return None
        sys.meta_path.remove(self)  # once: the real finders find the module
        from importlib.util import find_spec

        spec = find_spec(fullname)
        loader = getattr(spec, "loader", None)
        if spec is None or loader is None or not hasattr(loader, "exec_module"):
            return spec
        execute, callback = loader.exec_module, self.callback

        class _Then:  # the module's own loader, then the callback
            def __getattr__(self, attr: str) -> Any:
                return getattr(loader, attr)

            def exec_module(self, module: Any) -> None:
                execute(module)
                callback()

        spec.loader = cast(Any, _Then())
        return spec


def _run(argv: list[str]) -> int:
    """The command ``argv`` names (``check`` where it names none), its exit code."""
    from .commands import COMMANDS

    args = parse(argv)
    return COMMANDS[args.command](args, ["aligncheck", *argv])


def main(argv: list[str] | None = None) -> int:
    import signal

    argv = list(sys.argv[1:] if argv is None else argv)
    old_handlers: dict[int, Any] = {}
    try:
        old_handlers = _setup_process(argv)
        return _run(argv)
    except SystemExit as exc:  # argparse: --help (0) or a usage error (2)
        return int(exc.code or 0) if isinstance(exc.code, int) else 2
    except AlignCheckError as exc:  # input, ruleset/vehicle or usage: the message, exit 2
        from ..phrasebook import say
        from ..words import said

        lang = _lang(argv)
        _err(say("cli.config-error" if isinstance(exc, ConfigError) else "cli.error", lang, said(exc, lang)))
        return 2
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM/SIGHUP (_Terminated)
        return _interrupted(exc, _lang(argv))
    except MemoryError:
        pass  # said below: inside this block the error's frames still hold the memory
    except Exception as exc:  # an OSError of ours (a ruleset, the output) or a bug: exit 2, one line
        return _failure(exc, verbose=bool({"-v", "--verbose"} & set(argv)), lang=_lang(argv))
    finally:
        sys.unraisablehook = old_handlers.pop(_UNRAISABLE, sys.unraisablehook)
        for signum, handler in old_handlers.items():
            signal.signal(signum, handler)
    from ..phrasebook import template

    _err(template("cli.out-of-memory", _lang(argv)))  # a stored line: nothing to format
    return 2


def _lang(argv: list[str]) -> str:
    """The language the command line asks for (``--lang zh``), for the lines said before or
    without its parsed options (an error, an interruption); argparse's usage errors are worded
    by the parsers themselves (``parsers.argparse_zh``)."""
    for k, a in enumerate(argv):
        if a == "--":
            break
        if a.startswith("--lang="):
            return a.partition("=")[2]
        if a == "--lang" and k + 1 < len(argv):
            return argv[k + 1]
    return "en"


def _interrupted(exc: KeyboardInterrupt, lang: str = "en") -> int:
    """Ctrl-C (130) or SIGTERM/SIGHUP (128 + the signal, :class:`_Terminated`), said on stderr."""
    from ..phrasebook import say

    signum = getattr(exc, "signum", None)
    _err(say("cli.terminated", lang, signum) if signum else say("cli.interrupted", lang))
    return 128 + signum if signum else 130


def _failure(exc: Exception, verbose: bool, lang: str = "en") -> int:
    """One line for an exception no one else handled (exit 1 means only an error-level
    finding): an OSError names the file; anything else is an internal error, its traceback
    shown under -v."""
    if isinstance(exc, BrokenPipeError) and not exc.filename:  # `aligncheck rules | head`: quietly, as check
        return 0
    if isinstance(exc, OSError):
        from ..files import os_reason
        from ..phrasebook import say

        where = f" {exc.filename}" if exc.filename else ""
        reason = os_reason(exc)
        _err(say("cli.cannot-read-write", lang, where, reason.zh if lang == "zh" else reason.en))
        return 2
    if verbose:
        import traceback

        _err(traceback.format_exc().rstrip())
    from ..phrasebook import say

    _err(say("cli.internal", lang, f"{type(exc).__name__}: {str(exc)[:200]}",
             "" if verbose else say("cli.traceback-hint", lang)))
    return 2


#: the line for a run that ran out of memory outside any one file's check
OUT_OF_MEMORY = "out of memory (MemoryError): nothing written"


def entry() -> None:
    """The ``aligncheck`` process: :func:`main`, with what it sets for its run (a file-size
    limit an error, not SIGXFSZ; unraisable errors one line) kept until the process ends,
    where the interpreter's last flush and collection still write and close files."""
    import gc
    import signal

    # A check makes hundreds of thousands of small values that live until the report is written
    # and almost no reference cycles: the cyclic collector's passes over the young objects
    # (every 700 allocations by default) walked the same live values again and again, 5 % of a
    # batch's CPU. Passes ten times rarer: what cycles there are (a parser and its handlers)
    # are still collected.
    gc.set_threshold(7000, 10, 10)
    if hasattr(signal, "SIGXFSZ"):
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    sys.unraisablehook = _unraisable(verbose=bool({"-v", "--verbose"} & set(sys.argv[1:])))
    try:
        code = main()
    except MemoryError:  # raised again while saying the first: the plainest line there is
        code = 2
        try:
            os.write(2, f"aligncheck: {OUT_OF_MEMORY}\n".encode())
        except OSError:
            pass
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        pass  # its reader closed the pipe (`| head`): the report's code, quietly
    except (OSError, ValueError, AttributeError):
        code = code or 2
    # The interpreter's last cyclic collection, as it exits, walks every object still alive (the
    # modules' functions and tables, the caches): 27 M instructions of the 100 km road's 580 M.
    # Frozen, they are passed over; the rest of the exit is as before (atexit, files flushed and
    # closed as their objects go, which needs no collection: what the command wrote is closed).
    gc.freeze()
    _quiet_exit(code)


def _quiet_exit(code: int) -> None:
    """Exit without the interpreter's own flush of a stdout that is gone (it would print
    "Exception ignored ..." and change the exit code)."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass
    sys.exit(code)
