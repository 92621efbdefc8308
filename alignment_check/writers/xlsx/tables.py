"""The table sheets: Summary, Findings, Issues, Failed files and the Ruleset (the Grades table
is :mod:`.grades`)."""

from __future__ import annotations


from typing import TYPE_CHECKING, cast

from ...report import Report
from ...rules import catalogue
from .book import Book, rounded as _r
from .grades import grades_sheet
from .words import PARAM_ZH, SHEETS, text as _t, word as _w

if TYPE_CHECKING:
    from ...ruleset import Ruleset


# Columns of the table sheets: key, width (characters), kind of cell.
# Findings: the value and the limit show their unit in their number format (numbers still).
F_COLS = [("file", 22, "wrap"), ("where", 14, "wrap"), ("stretch", 15, "wrap"), ("code", 8, "text"), ("severity", 7, "text"), ("direction", 7, "text"), ("value", 11, "num3"),
          ("limit", 11, "num3"), ("clause", 18, "wrap"), ("message", 46, "wrap"), ("agrees", 7, "text")]


UNIT_COLS = (6, 7)  # the value and the limit


I_COLS = [("file", 26, "wrap"), ("alignment", 14, "wrap"), ("code", 18, "wrap"), ("severity", 7, "text"),
          ("location", 24, "wrap"), ("message", 56, "wrap")]


S_COLS = [("file", 22, "wrap"), ("alignment", 12, "wrap"), ("profile", 8, "wrap"), ("speed", 8, "num0"),
          ("speed_source", 8, "text"), ("ruleset", 8, "text"), ("segments", 9, "int"), ("steepest", 8, "num2"),
          ("longest", 9, "num1"), ("errors", 7, "int"), ("warnings", 9, "int"), ("min_speed", 9, "num1"),
          ("passing", 9, "num0"), ("status", 7, "text"), ("detail", 14, "wrap")]


R_COLS = [("rule", 8, "text"), ("name", 14, "wrap"), ("parameter", 22, "wrap"), ("speed", 8, "num0"),
          ("setting", 30, "wrap"), ("clause", 22, "wrap"), ("source", 46, "wrap")]


FAIL_COLS = [("file", 40, "wrap"), ("reason", 100, "wrap")]


def table_sheets(book: Book, report: Report, per_file, detailed: list[int]) -> None:
    """Findings, the grades table, Issues, Failed files and the Ruleset."""
    lang = book.lang
    rows = [r for rows in per_file for r in rows["findings"]]
    book.table(_t("findings", lang, SHEETS), F_COLS, rows, status_key="severity",
               totals=_count_totals(rows, 4, len(F_COLS), lang), sparse=True, units=UNIT_COLS)
    grades_sheet(book, report, detailed)
    rows = [r for rows in per_file for r in rows["issues"]]
    book.table(_t("issues", lang, SHEETS), I_COLS, rows, status_key="severity", sparse=True,
               totals=[_w("total", lang), _w("rows", lang, n=len(rows))] + [None] * (len(I_COLS) - 2))
    rows = [[fr.path, fr.error] for fr in report.files if fr.status == "failed"]
    book.table(_t("failed", lang, SHEETS), FAIL_COLS, rows, totals=[_w("total", lang), _w("rows", lang, n=len(rows))])
    book.table(_t("ruleset", lang, SHEETS), R_COLS, _ruleset_rows(report.ruleset, lang))


def _count_totals(rows, sev_col: int, width: int, lang: str) -> list:
    """The Findings' totals row: how many, and how many of each severity."""
    counts: dict[str, int] = {}
    for r in rows:
        counts[r[sev_col]] = counts.get(r[sev_col], 0) + 1
    text = "；".join(f"{catalogue.severity(s, lang)} {counts[catalogue.severity(s, lang)]}"
                    for s in ("error", "warning", "info") if catalogue.severity(s, lang) in counts)
    out = [_w("total", lang), _w("rows", lang, n=len(rows))] + [None] * (width - 2)
    out[[k for k, _, _ in F_COLS].index("message")] = text
    return out


def summary_sheet(book: Book, report: Report, names: dict, detail_sheets: int) -> None:
    lang, rs = book.lang, cast("Ruleset", report.ruleset)
    rows: list[list] = []
    links: dict[int, str] = {}
    for i, (fr, pr) in enumerate(report.profiles):
        if i in names:
            links[len(rows)] = names[i]
        # A manifest row's own ruleset; a profile that could not be checked: why, in its row.
        rows.append(_summary_row(fr, pr, fr.ruleset or rs.name, lang, pr.error[:200] if pr.error else
                                 names.get(i) or _w("not_written", lang, n=detail_sheets)))
    rows += [[fr.path, "", "", None, "", fr.ruleset or rs.name, None, None, None, None, None, None, None,
              catalogue.status("failed", lang), (fr.error or "")[:200]] for fr in report.files if fr.status == "failed"]
    ws = book.table(_t("summary", lang, SHEETS), S_COLS, rows, status_key="status",
                    totals=_summary_totals([p for _, p in report.profiles], lang))
    col = len(S_COLS) - 1
    for r, name in links.items():
        ws.write_url(r + 1, col, "internal:" + _quote(name) + "!A1", book.link, string=name)


def _summary_row(fr, pr, ruleset_name: str, lang: str, detail: str) -> list:
    return [fr.path, pr.alignment, pr.profile, pr.design_speed_kmh, catalogue.word("speed_source", pr.speed_source, lang),
            ruleset_name, pr.segment_count, _r(pr.steepest_percent, 3), _r(pr.longest_steep_m, 1), pr.errors,
            pr.warnings, _r(pr.min_speed_kmh, 2), pr.max_passing_speed_kmh, catalogue.status(pr.status, lang), detail]


def _summary_totals(profs, lang: str) -> list:
    """How many profiles, their segments, the steepest grade, the errors and warnings, the lowest speed."""
    mins = [p.min_speed_kmh for p in profs if p.min_speed_kmh is not None]
    steepest = [p.steepest_percent for p in profs if p.steepest_percent is not None]
    return [_w("total", lang), _w("profiles_n", lang, n=len(profs)), None, None, None, None,
            sum(p.segment_count or 0 for p in profs), _r(max(steepest), 3) if steepest else None, None,
            sum(p.errors for p in profs), sum(p.warnings for p in profs), _r(min(mins), 2) if mins else None,
            None, None, None]


def _quote(name: str) -> str:
    return "'" + name.replace("'", "''") + "'"


def _ruleset_rows(rs, lang: str) -> list[list]:
    def pname(key):
        return PARAM_ZH.get(key, key) if lang == "zh" else key

    rows = [["", _t("ruleset", lang), pname("name"), None, rs.name, rs.title, rs.source],
            ["", _t("ruleset", lang), pname("between_rows"), None, rs.between_rows, "", rs.between_rows_reason]]
    rows += [["", _t("ruleset", lang), pname("notes"), None, n, "", ""] for n in rs.notes]
    for code, rc in rs.rules.items():
        name, clause, source = catalogue.rule_name(code, lang), rc.params["clause"], rc.params["source"]
        for key, val in rc.params.items():
            if key in ("clause", "source", "severity"):
                continue
            if isinstance(val, dict):
                for sp, v in val.items():
                    text = ", ".join(f"{g} %: {x:g} m" for g, x in v.items()) if isinstance(v, dict) else v
                    rows.append([code, name, pname(key), int(sp), text, clause, source])
            else:
                shown = (catalogue.severity(val, lang) if key == "general_severity" else
                         _w("yes" if val else "no", lang) if isinstance(val, bool) else str(val))
                rows.append([code, name, pname(key), None, shown, clause, source])
        rows.append([code, name, pname("severity"), None, catalogue.severity(rc.params["severity"], lang), clause, source])
    # A rule's clause and source on its first row only: the printed table would repeat them
    # on every speed and grade.
    for k in range(len(rows) - 1, 0, -1):
        if rows[k][0] and rows[k][0] == rows[k - 1][0]:
            rows[k][5:7] = ["", ""]
    return rows
