"""Excel workbook (openpyxl, imported only here): Summary, Findings, Grades, Issues, Failed,
Ruleset and one speed sheet per simulated profile with a native line chart.

openpyxl writes the structure, the header rows, styles, conditional fills, print set-up and
the first speed sheet with its chart; the rows themselves are serialised by ``_sheetxml`` and
spliced in (ten times faster), and the other speed sheets are made like the first one there,
each with its own rows and a chart filled into the first one's XML (openpyxl takes about 4 ms
for a sheet with a chart, and a batch workbook has dozens).

Text that comes from an input file (names, messages) is always written as a string cell,
never as a formula, whatever character it starts with.
"""

from __future__ import annotations

import io
import zipfile
from typing import NamedTuple

from ..report import Report
from ..rules import evidence
from . import _sheetxml, atomic_write

HEAD = {
    "file": ("文件", "File"), "alignment": ("路线", "Alignment"), "profile": ("纵断面", "Profile"),
    "speed": ("设计速度 km/h", "Speed km/h"), "speed_source": ("速度来源", "Speed source"),
    "ruleset": ("规则集", "Ruleset"), "segments": ("坡段数", "Segments"),
    "steepest": ("最大纵坡 %", "Steepest grade %"), "longest": ("最长限长坡段 m", "Longest steep slope m"),
    "errors": ("错误", "Errors"), "warnings": ("警告", "Warnings"), "min_speed": ("模拟最低速度 km/h", "Min simulated speed km/h"),
    "passing": ("通过的最高速度 km/h", "Highest passing speed km/h"), "status": ("状态", "Status"),
    "detail": ("明细", "Detail"), "start_k": ("起点桩号", "Start station"), "end_k": ("终点桩号", "End station"),
    "start_m": ("起点 m", "Start m"), "end_m": ("终点 m", "End m"), "code": ("代码", "Code"),
    "severity": ("级别", "Severity"), "direction": ("行驶方向", "Direction"), "value": ("实际值", "Value"),
    "limit": ("限值", "Limit"), "unit": ("单位", "Unit"), "clause": ("条款", "Clause"), "message": ("说明", "Message"),
    "pvi_no": ("变坡点号", "PVI no."), "pvi_k": ("变坡点桩号", "PVI station"), "pvi_m": ("桩号 m", "Station m"),
    "elevation": ("设计高程 m", "Elevation m"), "grade": ("坡度 %", "Grade %"), "slope_len": ("坡长 m", "Slope length m"),
    "radius": ("竖曲线半径 m", "Curve radius m"), "curve_len": ("竖曲线长度 m", "Curve length m"),
    "kind": ("凸/凹", "Crest/sag"), "location": ("位置", "Location"), "reason": ("原因", "Reason"),
    "rule": ("规则", "Rule"), "parameter": ("参数", "Parameter"), "source": ("来源", "Source"),
    "station": ("桩号 m", "Station m"), "fwd": ("正向速度 km/h", "Forward speed km/h"),
    "rev": ("反向速度 km/h", "Reverse speed km/h"), "rev_station": ("反向桩号 m", "Reverse station m"),
    "simulated": ("模拟车辆表现", "Simulated vehicle"),
    "disagreements": ("规范表与模拟不一致", "Table/simulation disagreements"),
}
SHEETS = {"summary": ("汇总", "Summary"), "findings": ("问题清单", "Findings"), "grades": ("纵坡竖曲线表", "Grades"),
          "issues": ("读入说明", "Issues"), "failed": ("失败文件", "Failed files"), "ruleset": ("规则集", "Ruleset")}
RED, AMBER, GREEN, GREY = "FFC7CE", "FFEB9C", "C6EFCE", "D9D9D9"


#: Samples per direction on a speed sheet: enough for a chart; the JSON keeps every sample.
CHART_POINTS = 200


def _decimate(xs, vs, n):
    """At most about ``n`` samples, always keeping the first, the last and the slowest."""
    if len(xs) <= n:
        return list(zip(xs, vs))
    step = len(xs) / n
    keep = {int(k * step) for k in range(n)} | {0, len(xs) - 1, vs.index(min(vs))}
    return [(xs[i], vs[i]) for i in sorted(keep)]


def _t(key: str, lang: str, table=HEAD) -> str:
    zh, en = table[key]
    return zh if lang == "zh" else en


F_KEYS = ["file", "alignment", "profile", "start_k", "end_k", "start_m", "end_m", "code", "severity",
          "direction", "value", "limit", "unit", "clause", "message", "simulated"]
I_KEYS = ["file", "alignment", "code", "severity", "location", "message"]
# Column widths of the sheets whose rows a batch worker renders (no values at hand to measure).
F_WIDTHS = {"file": 30, "alignment": 16, "profile": 12, "start_k": 14, "end_k": 14, "start_m": 11, "end_m": 11,
            "code": 9, "severity": 9, "direction": 10, "value": 10, "limit": 10, "unit": 7, "clause": 24,
            "message": 80, "simulated": 60}
I_WIDTHS = {"file": 30, "alignment": 16, "code": 24, "severity": 9, "location": 20, "message": 90}


def file_rows(fr, speed: tuple | None = None) -> dict[str, list]:
    """One file's rows of the Findings and Issues sheets, rendered (``_sheetxml.row_bodies``)
    before their place in the workbook is known: a batch worker calls this for its files.
    ``speed``: (ruleset, lang) to render the speed sheets of its simulated profiles too
    (:func:`speed_data`; for the files whose details the workbook shows)."""
    findings = [[fr.path, pr.alignment, pr.profile, pr.display(f.start_m), pr.display(f.end_m), round(f.start_m, 3),
                 round(f.end_m, 3), f.code, f.severity, f.direction or "", round(f.value, 3), round(f.limit, 3),
                 f.unit, f.clause, f.message, evidence.describe(f)] for pr in fr.profiles for f in pr.findings]
    issues = [[fr.path, "", i.code, i.severity, i.location, i.message] for i in fr.issues]
    for pr in fr.profiles:
        issues += [[fr.path, pr.alignment, i.code, i.severity, i.location, i.message] for i in pr.issues]
        if pr.error:
            issues.append([fr.path, pr.alignment, "PROFILE-FAILED", "error", "", pr.error])
    out = {"findings": _sheetxml.row_bodies(findings), "issues": _sheetxml.row_bodies(issues)}
    if speed is not None:
        out["speed"] = [speed_data(fr, pr, *speed) if pr.traces and pr.geometry else None for pr in fr.profiles]
    return out


def preload() -> None:
    """Import what :func:`write` needs (openpyxl takes about 0.15 s): a batch does it while its
    workers check the files."""
    import importlib

    for name in ("openpyxl", "openpyxl.chart", "openpyxl.formatting.rule"):
        importlib.import_module(name)


def write(report: Report, path: str, lang: str = "en", detail_sheets: int = 50) -> None:
    """Write the workbook atomically: a temporary file beside the target, then a rename.

    openpyxl's write-only mode writes the structure, the header rows and styles, and the
    first speed sheet with its chart; the rows (plain values, a number format or a link style
    per column) are serialised by ``_sheetxml`` and spliced in, ten times faster, where the
    other speed sheets are added like the first (``_sheetxml.LikeSheet``).
    """
    from openpyxl import Workbook
    from openpyxl.cell import WriteOnlyCell
    from openpyxl.formatting.rule import FormulaRule
    from openpyxl.styles import Font, PatternFill
    from openpyxl.utils import get_column_letter

    wb = Workbook(write_only=True)
    bulk: dict[str, str] = {}  # sheet title -> its data rows as SpreadsheetML
    hyperlinks: dict[str, str] = {}  # sheet title -> its <hyperlinks>

    def style_id(ws, fmt, font=None):
        """openpyxl's index of a cell style, for the rows ``_sheetxml`` writes."""
        if not fmt and not font:
            return None
        c = WriteOnlyCell(ws, 0)
        if fmt:
            c.number_format = fmt
        if font:
            c.font = font
        return c.style_id

    bold = Font(bold=True)
    link_font = Font(color="0563C1", underline="single")
    fills = {k: PatternFill("solid", fgColor=c) for k, c in
             {"error": RED, "failed": RED, "warning": AMBER, "pass": GREEN, "head": GREY}.items()}

    def cell(ws, value, font=None, fill=None):
        """A header cell: styled, and text is always a string cell, never a formula."""
        c = WriteOnlyCell(ws, value)
        if isinstance(value, str):
            c.data_type = "s"
        if font:
            c.font = font
        if fill:
            c.fill = fill
        return c

    def sheet(title, keys, rows, formats=None, widths=None, status_col=None, links=None, bodies=None):
        """A table sheet: ``rows`` of values (``links``: row -> (column, place in the workbook)),
        or ``bodies``, the rows already rendered (``file_rows``)."""
        ws = wb.create_sheet(title)
        count = len(bodies) if bodies is not None else len(rows)
        formats = formats or {}
        for c, k in enumerate(keys, start=1):
            width = (widths or {}).get(k)
            if width is None:
                longest = max([len(str(_t(k, lang)))] + [len(str(r[c - 1])) for r in rows[:500] if r[c - 1] is not None])
                width = min(60, max(8, longest + 2))
            ws.column_dimensions[get_column_letter(c)].width = width
        ws.freeze_panes = "A2"
        # Write-only: what the file puts before the rows (sheet properties, views, columns)
        # must be set before the first append.
        _print_setup(ws, "1:1")
        ws.append([cell(ws, _t(k, lang), font=bold, fill=fills["head"]) for k in keys])
        fmts = [formats.get(k) for k in keys]
        if bodies is not None:
            bulk[title] = _sheetxml.number_rows(bodies, 2)
        else:
            if links:
                link_style = style_id(ws, None, link_font)
                rows = [list(row) for row in rows]
                for r, (col, _) in links.items():
                    rows[r][col] = _sheetxml.Styled(rows[r][col], link_style)
                hyperlinks[title] = _sheetxml.hyperlinks_xml(
                    [(f"{get_column_letter(col + 1)}{r + 2}", place) for r, (col, place) in sorted(links.items())])
            bulk[title] = _sheetxml.rows_xml(rows, 2, [style_id(ws, f) for f in fmts])
        if count:
            ws.auto_filter.ref = f"A1:{get_column_letter(len(keys))}{count + 1}"
        if status_col is not None and count:
            # Conditional fills on the whole row, keyed on the status/severity column.
            col = get_column_letter(status_col + 1)
            span = f"A2:{get_column_letter(len(keys))}{count + 1}"
            for value in ("error", "failed", "warning", "pass"):
                ws.conditional_formatting.add(span, FormulaRule(formula=[f'${col}2="{value}"'], fill=fills[value]))
        return ws

    rs = report.ruleset
    profs = report.profiles
    detail_names: dict[int, str] = {}
    detailed = report.detail_profiles(detail_sheets)
    for n, i in enumerate([i for i in detailed if profs[i][1].min_speed_kmh is not None], start=1):
        detail_names[i] = f"Speed {n}"

    s_keys = ["file", "alignment", "profile", "speed", "speed_source", "ruleset", "segments", "steepest", "longest",
              "errors", "warnings", "min_speed", "passing", "status", "detail", "disagreements"]
    s_rows, links = [], {}
    for i, (fr, pr) in enumerate(profs):
        longest = None if pr.longest_steep_m is None else round(pr.longest_steep_m, 1)
        detail = detail_names.get(i, "" if pr.min_speed_kmh is None else f"not written (limit {detail_sheets})")
        if i in detail_names:
            links[len(s_rows)] = (s_keys.index("detail"), f"'{detail_names[i]}'!A1")
        s_rows.append([fr.path, pr.alignment, pr.profile, pr.design_speed_kmh, pr.speed_source, rs.name,
                       pr.segment_count,
                       round(pr.steepest_percent, 3) if pr.steepest_percent is not None else None, longest,
                       pr.errors, pr.warnings, round(pr.min_speed_kmh, 2) if pr.min_speed_kmh is not None else None,
                       pr.max_passing_speed_kmh, pr.status, detail,
                       pr.disagreements if pr.min_speed_kmh is not None else None])
    for fr in report.files:
        if fr.status == "failed":
            s_rows.append([fr.path, "", "", None, "", rs.name, None, None, None, None, None, None, None, "failed",
                           (fr.error or "")[:200], None])
    sheet(_t("summary", lang, SHEETS), s_keys, s_rows, {"steepest": "0.000", "min_speed": "0.0"},
          {"file": 40, "detail": 16}, status_col=s_keys.index("status"), links=links)

    # Each file's Findings and Issues rows: rendered by the batch workers, or here.
    per_file = report.file_sheets or tuple(file_rows(fr) for fr in report.files)
    sheet(_t("findings", lang, SHEETS), F_KEYS, None, widths=F_WIDTHS, status_col=F_KEYS.index("severity"),
          bodies=[b for rows in per_file for b in rows["findings"]])

    g_keys = ["file", "alignment", "profile", "pvi_no", "pvi_k", "pvi_m", "elevation", "grade", "slope_len",
              "radius", "curve_len", "kind"]
    g_rows = []
    # The 纵坡竖曲线表 of the detail profiles (the same limit as the speed sheets: a batch of
    # hundreds would otherwise write tens of thousands of rows nobody pages).
    for n in detailed:
        fr, pr = profs[n]
        g = pr.geometry
        curves = {round(c.pvi_m, 6): c for c in g.curves}
        for k, p in enumerate(g.pvis):
            seg = g.segments[k] if k < len(g.segments) else None
            c = curves.get(round(p.station_m, 6))
            g_rows.append([fr.path, pr.alignment, pr.profile, k + 1, pr.display(p.station_m), round(p.station_m, 3),
                           round(p.elevation_m, 3), round(100 * seg.grade, 3) if seg else None,
                           round(seg.length_m, 3) if seg else None, round(c.radius_m, 1) if c else None,
                           round(c.length_m, 3) if c else None,
                           ("凸" if c.kind == "crest" else "凹") if (c and lang == "zh") else (c.kind if c else "")])
    sheet(_t("grades", lang, SHEETS), g_keys, g_rows, {"pvi_m": "0.000", "elevation": "0.000", "grade": "0.000",
                                                      "slope_len": "0.000", "radius": "0.0", "curve_len": "0.000"},
          {"file": 30})

    sheet(_t("issues", lang, SHEETS), I_KEYS, None, widths=I_WIDTHS, status_col=I_KEYS.index("severity"),
          bodies=[b for rows in per_file for b in rows["issues"]])

    sheet(_t("failed", lang, SHEETS), ["file", "reason"],
          [[fr.path, fr.error] for fr in report.files if fr.status == "failed"], widths={"file": 40, "reason": 100})

    r_keys = ["rule", "parameter", "speed", "value", "clause", "source"]
    r_rows = [["ruleset", "name", None, rs.name, rs.title, rs.source],
              ["ruleset", "between_rows", None, rs.between_rows, "", rs.between_rows_reason]]
    r_rows += [["ruleset", "note", None, n, "", ""] for n in rs.notes]
    for code, rc in rs.rules.items():
        for key, val in rc.params.items():
            if key in ("clause", "source", "severity"):
                continue
            if isinstance(val, dict):
                for sp, v in val.items():
                    text = ", ".join(f"{g} %: {x:g} m" for g, x in v.items()) if isinstance(v, dict) else v
                    r_rows.append([code, key, int(sp), text, rc.params["clause"], rc.params["source"]])
            else:
                r_rows.append([code, key, None, str(val), rc.params["clause"], rc.params["source"]])
        r_rows.append([code, "severity", None, rc.params["severity"], rc.params["clause"], rc.params["source"]])
    sheet(_t("ruleset", lang, SHEETS), r_keys, r_rows, widths={"source": 80, "value": 40, "clause": 30})

    charts = _SpeedCharts()
    # Speed sheets the batch workers rendered (for the files they kept whole), by profile index.
    speed_of = {i: d for i, d in enumerate(d for fr, rows in zip(report.files, per_file)
                                           for d in rows.get("speed") or [None] * len(fr.profiles)) if d}
    # The first speed sheet is openpyxl's; the others are made like it in the splice
    # (_sheetxml.LikeSheet), each with its rows and its chart.
    like: list = []
    heading_style = None
    for n, (i, name) in enumerate(detail_names.items()):
        fr, pr = profs[i]
        d = speed_of.get(i) or speed_data(fr, pr, rs, lang)
        if n == 0:
            ws = _speed_sheet(wb, name, d, charts, get_column_letter)
            heading_style = style_id(ws, None, bold)
        rows = _sheetxml.rows_xml([[d.heading], d.header], 1, [heading_style] * len(d.header)) + d.rows_xml
        if n == 0:
            bulk[name] = rows
        else:
            like.append(_sheetxml.LikeSheet(name, rows, charts.xml(name, d.chart_title, d.labels, d.counts,
                                                                    *d.x_range_m)))

    # openpyxl's save_workbook without its compression: the parts are read back at once by
    # the splice, which compresses the finished file (once, not twice).
    from openpyxl.writer.excel import ExcelWriter

    buffer = io.BytesIO()
    ExcelWriter(wb, zipfile.ZipFile(buffer, "w", zipfile.ZIP_STORED, allowZip64=True)).save()
    first = next(iter(detail_names.values()), None)
    atomic_write(path, lambda tmp: _sheetxml.splice(buffer.getvalue(), bulk, tmp, hyperlinks, first, like))


class SpeedData(NamedTuple):
    """What a speed sheet shows, rendered (a batch worker makes these for the detail files)."""

    heading: str                      # the sheet's first row
    header: list[str]                 # its second: the columns
    rows_xml: str                     # the data rows from row 3 (``_sheetxml.rows_xml``)
    labels: tuple                     # the chart's series labels (``_build_speed_chart``)
    counts: tuple[int, int, int]      # rows of the forward, reverse and elevation columns
    chart_title: str
    x_range_m: tuple[float, float]    # the station axis


def speed_data(fr, pr, rs, lang: str) -> SpeedData:
    """Both directions' speeds (decimated for the chart), the elevation and the IVL/MVL lines of
    a simulated profile, as the speed sheet shows them."""
    from ..rules import speed_thresholds_kmh

    g = pr.geometry
    fwd = next((t for t in pr.traces if t.direction == "forward"), None)
    rev = next((t for t in pr.traces if t.direction == "reverse"), None)
    columns: list[list] = []  # column-wise data from row 3 on
    header = []
    for t, k1, k2 in ((fwd, "station", "fwd"), (rev, "rev_station", "rev")):
        pts = _decimate(t.station_m, t.speed_kmh, CHART_POINTS) if t else []
        columns += [[round(x, 2) for x, _ in pts], [round(v, 3) for _, v in pts]]
        header += [_t(k1, lang), _t(k2, lang)]
    # The grade line at each piece's start, and at the middle of a curve (the chart draws lines).
    elev = [(x, pc.elevation_at(x)) for pc in g.pieces
            for x in ((pc.start_m, 0.5 * (pc.start_m + pc.end_m)) if pc.k_per_m else (pc.start_m,))] + \
        [(g.pieces[-1].end_m, g.pieces[-1].elevation_at(g.pieces[-1].end_m))]
    columns += [[round(x, 2) for x, _ in elev], [round(z, 3) for _, z in elev], []]
    header += [_t("station", lang), _t("elevation", lang), ""]
    lines = list(speed_thresholds_kmh(rs, pr.design_speed_kmh).items())
    for label, val in lines:
        columns += [[round(g.start_m, 2), round(g.end_m, 2)], [round(val, 3)] * 2]
        header += [f"{label} station m", f"{label} km/h"]
    data = [[c[r] if r < len(c) else None for c in columns] for r in range(max(len(c) for c in columns))]
    labels = (_t("fwd", lang) if fwd else None, _t("rev", lang) if rev else None, _t("elevation", lang),
              _t("station", lang), tuple(label for label, _ in lines))
    return SpeedData(f"{fr.path} · {pr.alignment} · {pr.profile} · {pr.design_speed_kmh:g} km/h", header,
                     _sheetxml.rows_xml(data, 3), labels, (len(columns[0]), len(columns[2]), len(elev)),
                     f"{pr.alignment}: {'速度与高程' if lang == 'zh' else 'speed and elevation'}",
                     (float(g.start_m), float(g.end_m)))


def _speed_sheet(wb, name: str, d: SpeedData, charts, get_column_letter):
    """A speed sheet's structure: columns, frozen header rows, print set-up and the chart (the
    rows, from the heading on, are spliced in: ``SpeedData``)."""
    ws = wb.create_sheet(name)
    for col in range(1, 12):
        ws.column_dimensions[get_column_letter(col)].width = 13
    ws.freeze_panes = "A3"
    _print_setup(ws, "2:2")
    ws.add_chart(charts.chart(name, d.chart_title, d.labels, d.counts, *d.x_range_m), "M3")
    return ws


def _build_speed_chart(sheet: str, title: str, labels: tuple, counts: tuple[int, int, int], x_min: float,
                       x_max: float):
    """The speed sheet's chart (openpyxl): both directions' speeds, the IVL/MVL lines (dashed)
    and the elevation on a second axis, over the sheet's columns (see :func:`_speed_sheet`)."""
    from openpyxl.chart import Reference, ScatterChart, Series
    from openpyxl.utils import get_column_letter, quote_sheetname

    fwd_label, rev_label, elev_label, station_label, line_labels = labels
    q = quote_sheetname(sheet)

    def series(x_col: str, y_col: str, last_row: int, label: str):
        s = Series(Reference(range_string=f"{q}!${y_col}$3:${y_col}${last_row}"),
                   Reference(range_string=f"{q}!${x_col}$3:${x_col}${last_row}"), title=label)
        s.marker.symbol = "none"
        return s

    chart = ScatterChart()
    chart.title = title
    chart.x_axis.title = station_label
    chart.y_axis.title = "km/h"
    chart.style = 13
    chart.height, chart.width = 12, 26
    for (x_col, y_col), label, n in ((("A", "B"), fwd_label, counts[0]), (("C", "D"), rev_label, counts[1])):
        if label is not None and n:
            chart.series.append(series(x_col, y_col, 2 + n, label))
    for n_line, label in enumerate(line_labels):
        s = series(get_column_letter(8 + 2 * n_line), get_column_letter(9 + 2 * n_line), 4, label)
        s.graphicalProperties.line.dashStyle = "dash"
        chart.series.append(s)
    elev_chart = ScatterChart()
    elev_chart.series.append(series("E", "F", 2 + counts[2], elev_label))
    elev_chart.y_axis.axId = 200
    elev_chart.y_axis.title = elev_label
    elev_chart.y_axis.crosses = "max"
    elev_chart.x_axis.delete = True  # shares the speed chart's station axis
    chart.x_axis.scaling.min = x_min
    chart.x_axis.scaling.max = x_max
    chart += elev_chart
    return chart


class _SpeedCharts:
    """The speed sheets' charts, one openpyxl chart rendered per shape and the rest filled in.

    openpyxl takes about 4 ms to build and serialise a chart; a batch workbook has dozens that
    differ only in their sheet, row counts, title and station range. The first of each shape
    (which series there are, their labels) is built with recognisable stand-ins for those,
    serialised once, and each sheet's chart is that XML with its own values put in; a stand-in
    not found where expected means the chart is built by openpyxl as usual.
    """

    _SHEET, _TITLE = "ZQX SHEET", "ZQXTITLEZQX"
    _ROWS = (900001, 900002, 900003)  # row numbers no sheet of ours reaches
    _RANGE = (900004.25, 900005.25)

    def __init__(self):
        from openpyxl.chart import ScatterChart
        from openpyxl.xml.functions import fromstring

        class Rendered(ScatterChart):
            """A chart whose XML is rendered already; openpyxl only places it."""

            def __init__(self, xml: str):
                super().__init__()
                self.height, self.width = 12, 26
                self._xml = xml

            def _write(self):
                return fromstring(self._xml.encode("utf-8"))

        self._rendered = Rendered
        self._templates: dict[tuple, str | None] = {}

    def chart(self, sheet: str, title: str, labels: tuple, counts: tuple[int, int, int], x_min: float, x_max: float):
        """The chart for openpyxl to place."""
        return self._rendered(self.xml(sheet, title, labels, counts, x_min, x_max))

    def xml(self, sheet: str, title: str, labels: tuple, counts: tuple[int, int, int], x_min: float,
            x_max: float) -> str:
        """The chart part (for a sheet made like another, ``_sheetxml.LikeSheet``)."""
        from openpyxl.compat import safe_string
        from openpyxl.utils import quote_sheetname
        from openpyxl.xml.functions import tostring

        key = (labels, tuple(n > 0 for n in counts))
        if key not in self._templates:
            self._templates[key] = self._template(labels, counts)
        xml = self._templates[key]
        if xml is None:
            return tostring(_build_speed_chart(sheet, title, labels, counts, x_min, x_max)._write()).decode("utf-8")
        for token, value in ((quote_sheetname(self._SHEET), _sheetxml.xml_text(quote_sheetname(sheet))),
                             (self._TITLE, _sheetxml.xml_text(title)),
                             *((f"${r}<", f"${2 + n}<") for r, n in zip(self._ROWS, counts)),
                             *((f'val="{safe_string(t)}"', f'val="{safe_string(v)}"')
                               for t, v in zip(self._RANGE, (x_min, x_max)))):
            xml = xml.replace(token, value)
        return xml

    def _template(self, labels: tuple, counts: tuple[int, int, int]) -> str | None:
        from openpyxl.compat import safe_string
        from openpyxl.utils import quote_sheetname
        from openpyxl.xml.functions import tostring

        rows = [r if n else 0 for r, n in zip(self._ROWS, counts)]
        chart = _build_speed_chart(self._SHEET, self._TITLE, labels, tuple(r - 2 if r else 0 for r in rows),
                                   *self._RANGE)
        xml = tostring(chart._write()).decode("utf-8")
        tokens = [quote_sheetname(self._SHEET), self._TITLE, *(f"${r}<" for r in rows if r),
                  *(f'val="{safe_string(v)}"' for v in self._RANGE)]
        if any(t not in xml for t in tokens) or xml.count(self._TITLE) != 1:
            return None
        return xml


def _print_setup(ws, title_rows: str) -> None:
    """Landscape, fit to the page width, header rows repeated on every printed page."""
    ws.page_setup.orientation = "landscape"
    ws.page_setup.fitToWidth = 1
    ws.page_setup.fitToHeight = 0
    ws.sheet_properties.pageSetUpPr.fitToPage = True
    ws.print_title_rows = title_rows


__all__ = ["write"]
