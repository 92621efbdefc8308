"""Text output: one parsable line per finding, failed files, and one summary line."""

from __future__ import annotations

import re

from ..rules import evidence
from ..numbers import apart
from ..report import Report
from ..rules import symbol

# What must not reach a terminal as it is: C0 and C1 control characters (ESC starts the
# terminal's own commands, CR and LF would break the one-line-per-finding format), DEL, the
# bidirectional overrides that reorder what is shown, and lone surrogates (the bytes of a file
# name that is not UTF-8).
_UNSAFE = re.compile("[\x00-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069\ud800-\udfff]")


def _escape(m: re.Match) -> str:
    c = ord(m.group())
    if 0xDC80 <= c <= 0xDCFF:  # a byte of a non-UTF-8 name (surrogateescape)
        return f"\\x{c - 0xDC00:02x}"
    return f"\\x{c:02x}" if c < 0x100 else f"\\u{c:04x}"


def safe(text: str) -> str:
    """Text as it may be printed: every character in ``_UNSAFE`` written as an escape
    (``\\x1b``, ``\\u202e``, a non-UTF-8 name's byte as ``\\xe9``); the rest as it is."""
    return _UNSAFE.sub(_escape, text)


def _where(fr, pr, multi: bool) -> str:
    return f"{fr.path}:{pr.alignment}/{pr.profile}" if multi else f"{fr.path}:{pr.alignment}"


def _issue(where: str, i) -> str:
    return f"{where}: {i.severity}: {i.code}: {i.message}" + (f" [{i.location}]" if i.location else "")


def render(report: Report, verbose: bool = False) -> list[str]:
    lines: list[str] = []
    for fr in report.files:
        if fr.status == "failed":
            lines.append(f"{fr.path}: failed: {fr.error}")
            continue
        counts: dict[str, int] = {}
        for pr in fr.profiles:
            counts[pr.alignment] = counts.get(pr.alignment, 0) + 1
        lines += [_issue(fr.path, i) for i in fr.issues if verbose or i.severity != "info"]
        for pr in fr.profiles:
            where = _where(fr, pr, counts[pr.alignment] > 1)
            if pr.error:
                lines.append(f"{where}: failed: {pr.error}")
                continue
            if verbose:
                own = f" under ruleset {fr.ruleset}" if fr.ruleset and fr.ruleset != report.ruleset.name else ""
                lines.append(f"{where}: checked at {pr.design_speed_kmh:g} km/h ({pr.speed_source}){own}, "
                             f"{pr.segment_count} segments, steepest {pr.steepest_percent:.2f} %, "
                             "MLS/LSL pass at up to "
                             + (f"{pr.max_passing_speed_kmh:g} km/h" if pr.max_passing_speed_kmh else "none of the tabulated speeds"))
            lines += [_issue(where, i) for i in pr.issues if verbose or i.severity != "info"]
            for f in pr.findings:
                unit = " %" if f.unit == "%" else f" {f.unit}"
                op = symbol(f.code)
                value, limit = apart(f.value, f.limit)
                lines.append(f"{where}:{pr.display(f.start_m)}–{pr.display(f.end_m)}: {f.code} {f.severity} "
                             f"{value}{unit} {op} {limit}{unit} ({f.clause}): {f.message}"
                             + (f"; {evidence.describe(f)}" if f.simulated else ""))
    lines.append(summary_line(report))
    return [safe(line) for line in lines]


def summary_line(report: Report) -> str:
    s = report.summary()
    return (f"aligncheck: {s['files']} file(s), {s['profiles']} profile(s), {s['failed']} failed, "
            f"{s['errors']} error(s), {s['warnings']} warning(s)"
            + (f", {report.skipped} skipped" if report.skipped else "")
            + (f", {report.disagreements()} disagreement(s) between table and simulation"
               if report.disagreements() else "")
            + f" [ruleset {report.ruleset.name}, {report.ruleset.between_rows}]")
