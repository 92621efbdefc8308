"""IfcOpenShell in a child process: a crash or a hang there is an InputError here."""

from __future__ import annotations

from typing import Any

from ...errors import InputError
from ...model import Issue, ReadResult
from ...words import both, detail_both, failure, issue, joined
from .profile import read_model
from .step import CANDIDATES, Log, NO_VERTICAL, RawStep, SAME_AS_ADD2


#: IfcOpenShell parses STEP in C++; a damaged file can crash it (a segmentation fault found by
#: fuzzing: a broken FILE_SCHEMA line with a broken instance). So it runs in a child process:
#: a crash or a hang there is an InputError here, not the end of the batch. Seconds allowed:
_PARSE_SECONDS = 120.0


def isolated(path: str, text: str, schema: str, header_at: tuple[int, int]) -> ReadResult:
    """:func:`_parse` in a child process (forked where the platform can: IfcOpenShell is imported
    first, so the child starts at once); in this process only where it may have no children."""
    import multiprocessing as mp

    if mp.current_process().daemon:  # a multiprocessing.Pool worker: no children allowed
        return _parse(path, text, schema, header_at)
    import ifcopenshell  # noqa: F401  (loaded once, inherited by every forked child)

    ctx: Any = mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")
    receive, send = ctx.Pipe(duplex=False)
    child = ctx.Process(target=_child, args=(send, path, text, schema, header_at), daemon=True)
    child.start()
    send.close()
    kind, value = _answer(receive, child, path)
    if kind == "error":
        raise InputError(path, *value)
    return value


def _answer(receive, child, path: str):
    """What the child sends: an InputError where it hangs or crashes (it is ended either way)."""
    try:
        if not receive.poll(_PARSE_SECONDS):
            raise failure(path, "file.ifc-timeout", f"{_PARSE_SECONDS:g}")
        return receive.recv()
    except EOFError:  # the child ended without answering: it crashed
        child.join(5)
        raise failure(path, "file.ifc-crashed", child.exitcode) from None
    finally:
        receive.close()
        if child.is_alive():
            child.kill()
        child.join(5)


def _child(send, path: str, text: str, schema: str, header_at: tuple[int, int]) -> None:
    import faulthandler

    faulthandler.disable()  # a crash here is reported by the parent; no dump of this process's stack
    answer: tuple[str, ReadResult | tuple[str, str | None, tuple]]
    try:
        answer = ("ok", _parse(path, text, schema, header_at))
    except InputError as exc:
        answer = ("error", (exc.reason, exc.location, exc.words))
    except Exception as exc:  # a bug: reported as the pipeline reports a reader's bugs
        why = f"{type(exc).__name__}: {exc}"
        answer = ("error", (f"internal error while reading ({why})", None, ("file.internal-reading", why)))
    send.send(answer)
    send.close()


def _parse(path: str, text: str, schema: str, header_at: tuple[int, int]) -> ReadResult:
    issues: list[Issue] = []
    model, raw, log = _open(text, schema, header_at, path, issues)
    error: Exception | None = None
    try:
        profiles, failed = read_model(model, raw, path, issues)
    except Exception as exc:  # said below, once IfcOpenShell's log is read
        error = exc
    # IfcOpenShell parses instances as they are first used: its log is complete only now.
    logged = log.finish()
    if log.bad_token:  # its lexer stops at the token: every instance after it is lost, so any
        token, line = log.bad_token  # other failure (no vertical alignment...) follows from it
        raise failure(path, "file.ifc-bad-token", repr(token), location=f"line {line}")
    if isinstance(error, RuntimeError):  # IfcOpenShell: an instance it cannot parse, when first used
        raise failure(path, "file.ifc-cannot-read", log.problems[-1] if log.problems else error) from None
    if error is not None:
        raise error
    if not profiles:  # nothing to check: the file fails, naming each alignment and why
        raise failure(path, "file.as-given", joined([both("file.ifc-alignment-failed", repr(f.alignment),
                                                          detail_both(f.location, f.reason, f.words)) for f in failed],
                                                    "; ", "；"))
    # A profile that cannot be read beside others that can: a failed profile of the report, named.
    return ReadResult(tuple(profiles), tuple(issues + logged), tuple(failed))


def _open(text: str, schema: str, at: tuple[int, int], path: str, issues: list[Issue]):
    """The file opened with IfcOpenShell (as IFC4X3_ADD2), its log, and the raw text."""
    _check_schema(schema, path, issues)
    import ifcopenshell

    source = text[:at[0]] + "IFC4X3_ADD2" + text[at[1]:]
    log = Log(text, at[1], len("IFC4X3_ADD2") - (at[1] - at[0]))
    try:
        model = ifcopenshell.file.from_string(source)
        model.by_type("IfcProject")  # a header IfcOpenShell could not use leaves no schema loaded
    except Exception as exc:  # IfcOpenShell raises RuntimeError and its own error classes
        problems = log.finish(raw=True)
        if log.bad_token:
            token, line = log.bad_token
            raise failure(path, "file.ifc-bad-token", repr(token), location=f"line {line}") from None
        why = problems[0] if problems else str(exc)
        raise failure(path, "file.ifc-cannot-read", why, location="HEADER") from None
    return model, RawStep(text), log


def _check_schema(schema: str, path: str, issues: list[Issue]) -> None:
    """Refuse a schema without IfcAlignmentVertical or not IFC 4.3; say which is read as IFC4X3_ADD2."""
    if schema in NO_VERTICAL or schema.startswith("IFC4X3_RC1"):
        raise failure(path, "file.ifc-old-schema", schema, location="HEADER/FILE_SCHEMA")
    if schema not in SAME_AS_ADD2 and not CANDIDATES.match(schema):
        raise failure(path, "file.ifc-not-43", repr(schema), location="HEADER/FILE_SCHEMA")
    level = SAME_AS_ADD2.get(schema, "warning")
    if level:
        issues.append(issue("IFC-SCHEMA", "ifc-schema", schema, "IFC4X3_ADD2", "IfcOpenShell",
                            location="HEADER/FILE_SCHEMA", severity=level))
