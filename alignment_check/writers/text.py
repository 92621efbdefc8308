"""Text output: one parsable line per finding, failed files, and one summary line.

The line's shape is the same in every language (``path:alignment:START–END: CODE severity value
> limit (clause): message``); ``lang="zh"`` gives the tool's words in Chinese (severities,
``failed``, the summary, the findings' messages from ``rules.catalogue``).
"""

from __future__ import annotations

from ..numbers import apart
from ..report import Report
from ..rules import catalogue

WORDS = {
    "failed": ("失败", "failed"),
    "checked": ("按 {speed:g} km/h（{source}）检查，{n} 个坡段，最大纵坡 {steep:.2f} %，MLS/LSL 通过的最高速度 {passing}",
                "checked at {speed:g} km/h ({source}), {n} segments, steepest {steep:.2f} %, MLS/LSL pass at up to {passing}"),
    "none_passing": ("无", "none of the tabulated speeds"),
    "summary": ("aligncheck：{files} 个文件，{profiles} 个纵断面，{failed} 个失败，{errors} 个错误，{warnings} 个警告",
                "aligncheck: {files} file(s), {profiles} profile(s), {failed} failed, {errors} error(s), {warnings} warning(s)"),
    "skipped": ("，跳过 {n} 个", ", {n} skipped"),
    "ruleset": (" [规则集 {name}，{policy}]", " [ruleset {name}, {policy}]"),
}


def _w(key: str, lang: str, **kw) -> str:
    zh, en = WORDS[key]
    return (zh if lang == "zh" else en).format(**kw)


def where(fr, pr, multi: bool) -> str:
    """`path:alignment`, and `/profile` where the alignment has more than one (``multi``)."""
    return f"{fr.path}:{pr.alignment}/{pr.profile}" if multi else f"{fr.path}:{pr.alignment}"


def _issue(at: str, i, lang: str) -> str:
    return f"{at}: {catalogue.severity(i.severity, lang)}: {i.code}: {i.message}" + (f" [{i.location}]" if i.location else "")


def _finding(at: str, pr, f, lang: str) -> str:
    unit = catalogue.word("unit", f.unit, lang)
    unit = " %" if unit == "%" else f" {unit}"
    op = "<" if f.code in ("MIN-LEN", "VC-R", "VC-L", "DRAIN") else ">"
    value, limit = apart(f.value, f.limit)
    return (f"{at}:{pr.display(f.start_m)}–{pr.display(f.end_m)}: {f.code} {catalogue.severity(f.severity, lang)} "
            f"{value}{unit} {op} {limit}{unit} ({f.clause}): {catalogue.message(f, lang)}")


def _checked(pr, lang: str) -> str:
    passing = f"{pr.max_passing_speed_kmh:g} km/h" if pr.max_passing_speed_kmh else _w("none_passing", lang)
    return _w("checked", lang, speed=pr.design_speed_kmh, source=catalogue.word("speed_source", pr.speed_source, lang),
              n=pr.segment_count, steep=pr.steepest_percent, passing=passing)


def render(report: Report, verbose: bool = False, lang: str = "en") -> list[str]:
    lines: list[str] = []
    for fr in report.files:
        if fr.status == "failed":
            lines.append(f"{fr.path}: {_w('failed', lang)}: {fr.error}")
            continue
        counts: dict[str, int] = {}
        for pr in fr.profiles:
            counts[pr.alignment] = counts.get(pr.alignment, 0) + 1
        lines += [_issue(fr.path, i, lang) for i in fr.issues if verbose or i.severity != "info"]
        for pr in fr.profiles:
            at = where(fr, pr, counts[pr.alignment] > 1)
            if pr.error:
                lines.append(f"{at}: {_w('failed', lang)}: {pr.error}")
                continue
            if verbose:
                lines.append(f"{at}: {_checked(pr, lang)}")
            lines += [_issue(at, i, lang) for i in pr.issues if verbose or i.severity != "info"]
            lines += [_finding(at, pr, f, lang) for f in pr.findings]
    lines.append(summary_line(report, lang))
    return lines


def summary_line(report: Report, lang: str = "en") -> str:
    s = report.summary()
    return (_w("summary", lang, **s) + (_w("skipped", lang, n=report.skipped) if report.skipped else "")
            + _w("ruleset", lang, name=report.ruleset.name, policy=report.ruleset.between_rows))
