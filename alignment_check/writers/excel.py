"""Excel workbook, written whole by XlsxWriter (imported only here): a cover (Report), Summary,
Findings, the 纵坡竖曲线表 (Grades), Issues, Failed files, Ruleset, and per detail profile a
sheet with its profile chart (纵断面示意图) and, where it was simulated, its speed chart.

Every sheet prints: A4 landscape (the grades table A3), fitted to the page width, the header
rows repeated, a footer with the report's name, the sheet and the page numbers; totals rows
where a reviewer adds up (plain numbers: the workbook holds no formula).

Text is always written as a string cell (``write_string``, and the workbook's string
conversions off), never as a formula or a link, whatever character it starts with.
``--lang zh`` gives every word of the tool in Chinese; what comes from the input files and the
ruleset files (names, reader issues, the rulesets' titles, sources and clauses) stands as given.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import time
from bisect import bisect_right
from dataclasses import dataclass, replace
from typing import NamedTuple

from .. import __version__
from ..report import Report
from ..rules import catalogue, evidence
from . import atomic_write

HEAD = {
    "file": ("文件", "File"), "alignment": ("路线", "Alignment"), "where": ("路线 / 纵断面", "Alignment / profile"), "profile": ("纵断面", "Profile"),
    "speed": ("设计速度 km/h", "Speed km/h"), "speed_source": ("速度来源", "Speed source"),
    "ruleset": ("规则集", "Ruleset"), "segments": ("坡段数", "Segments"),
    "steepest": ("最大纵坡 %", "Steepest grade %"), "longest": ("最长限长坡段 m", "Longest steep slope m"),
    "errors": ("错误", "Errors"), "warnings": ("警告", "Warnings"), "min_speed": ("模拟最低速度 km/h", "Min simulated speed km/h"),
    "passing": ("通过的最高速度 km/h", "Highest passing speed km/h"), "status": ("状态", "Status"),
    "detail": ("明细", "Detail"), "stretch": ("桩号范围", "Stations"),
    "code": ("代码", "Code"), "severity": ("级别", "Severity"), "direction": ("行驶方向", "Direction"),
    "value": ("实际值", "Value"), "limit": ("限值", "Limit"), "clause": ("条款", "Clause"),
    "message": ("说明", "Message"), "agrees": ("模拟是否一致", "Simulation agrees"),
    "no": ("序号", "No."), "pvi_k": ("变坡点桩号", "PVI station"), "elevation": ("变坡点高程 m", "PVI elevation m"),
    "i1": ("i₁ %", "i₁ %"), "i2": ("i₂ %", "i₂ %"), "di": ("Δi %", "Δi %"),
    "slope_len": ("坡长 m（至下一变坡点）", "Slope length m (to the next PVI)"), "kind": ("凸/凹", "Crest/sag"),
    "radius": ("R m", "R m"), "tangent": ("T m", "T m"), "external": ("E m", "E m"),
    "vc_start": ("竖曲线起点桩号", "Curve start station"), "vc_end": ("竖曲线终点桩号", "Curve end station"),
    "on_pvi": ("该变坡点及其后坡段的问题", "Findings on this PVI and the slope after it"),
    "location": ("位置", "Location"), "reason": ("原因", "Reason"),
    "rule": ("规则", "Rule"), "name": ("名称", "Name"), "parameter": ("参数", "Parameter"), "source": ("来源", "Source"),
    "station": ("桩号 m", "Station m"), "fwd": ("正向速度 km/h", "Forward speed km/h"),
    "rev": ("反向速度 km/h", "Reverse speed km/h"), "rev_station": ("反向桩号 m", "Reverse station m"),
    "grade_z": ("设计高程 m", "Grade line elevation m"), "pvi_x": ("变坡点桩号 m", "PVI station m"),
    "pvi_z": ("变坡点高程 m", "PVI elevation m"), "size": ("大小 字节", "Size bytes"), "sha": ("SHA-256", "SHA-256"),
    "setting": ("取值", "Value"),
}
SHEETS = {"cover": ("报告信息", "Report"), "summary": ("汇总", "Summary"), "findings": ("问题清单", "Findings"),
          "grades": ("纵坡竖曲线表", "Grades"), "issues": ("读入说明", "Issues"), "failed": ("失败文件", "Failed files"),
          "ruleset": ("规则集", "Ruleset"), "detail": ("纵断面 {n}", "Profile {n}")}
WORDS = {
    "total": ("合计", "Total"), "rows": ("{n} 行", "{n} rows"), "yes": ("是", "yes"), "no": ("否", "no"),
    "not_written": ("未写出（上限 {n}）", "not written (limit {n})"), "none": ("无", "none"),
    "unreadable": ("无法读取", "cannot be read"), "profiles_n": ("{n} 个纵断面", "{n} profiles"),
    "profile_chart": ("纵断面示意图", "Vertical profile"), "speed_chart": ("模拟速度", "Simulated speed"),
    "grade_line": ("设计线（变坡点）", "Grade line (PVIs)"), "stretch": ("{s}段", "{s} stretches"),
    "metres": ("高程 m", "Elevation m"),
    "cover_title": ("纵断面审查报告", "Vertical alignment review"),
    "version": ("工具版本", "Tool version"), "date": ("生成时间", "Written at"), "command": ("命令行", "Command line"),
    "rs_name": ("规则集", "Ruleset"), "rs_source": ("规则集来源", "Ruleset source"), "rs_file": ("规则集文件", "Ruleset file"),
    "rs_policy": ("表列之间的坡度", "Grades between table rows"), "vehicle": ("模拟车辆", "Simulated vehicle"),
    "n_files": ("文件", "Files"), "n_profiles": ("纵断面", "Profiles"),
    "n_failed": ("失败文件", "Failed files"), "n_errors": ("错误", "Errors"), "n_warnings": ("警告", "Warnings"),
    "n_disagree": ("与模拟不一致的结论", "Findings the simulation disagrees with"), "n_skipped": ("跳过的文件", "Files skipped"),
    "review": ("审核", "Review"), "reviewer": ("审核人", "Reviewer"), "signature": ("签名", "Signature"),
    "sign_date": ("日期", "Date"), "remarks": ("审核意见", "Remarks"), "inputs": ("输入文件", "Input files"),
    "ground": ("地面线：输入文件未提供，未绘制", "Ground line: not in the input, not drawn"),
    "unsym": ("不对称竖曲线：T 列为 T₁ / T₂（变坡点前 / 后的水平长度），E = T₁·T₂·|Δi| / (2(T₁+T₂))",
              "Unsymmetric curves: the T column is T₁ / T₂ (horizontal length before / after the PVI), "
              "E = T₁·T₂·|Δi| / (2(T₁+T₂))"),
}
#: Fills of the rows by status or severity (the words as the sheet shows them).
FILLS = {"error": "FFC7CE", "failed": "FFC7CE", "warning": "FFEB9C", "pass": "C6EFCE"}
#: Chart colours: distinct, and the same meaning on every chart.
COLOURS = {"fwd": "#1F4E9E", "rev": "#D9480F", "ivl": "#B8860B", "mvl": "#C00000", "pvi": "#000000",
           "error": "#E03131", "warning": "#F59F00", "info": "#1C7ED6"}
A4, A3 = 9, 8  # XlsxWriter's paper codes

#: Samples per direction on a detail sheet: enough for a chart; the JSON keeps every sample.
CHART_POINTS = 200
CURVE_CODES = ("VC-R", "VC-L")  # findings on a PVI's curve; the others are on the slopes they cover


def _t(key: str, lang: str, table=HEAD) -> str:
    zh, en = table[key]
    return zh if lang == "zh" else en


def _w(key: str, lang: str, **kw) -> str:
    return _t(key, lang, WORDS).format(**kw)


def _decimate(xs, vs, n):
    """At most about ``n`` samples, always keeping the first, the last and the slowest."""
    if len(xs) <= n:
        return list(zip(xs, vs))
    step = len(xs) / n
    keep = {int(k * step) for k in range(n)} | {0, len(xs) - 1, vs.index(min(vs))}
    return [(xs[i], vs[i]) for i in sorted(keep)]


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
G_COLS = [("no", 5, "int"),
          ("pvi_k", 12, "text"), ("elevation", 10, "num3"), ("i1", 8, "num3"), ("i2", 8, "num3"), ("di", 8, "num3"),
          ("slope_len", 11, "num3"), ("kind", 6, "text"), ("radius", 10, "num1"), ("tangent", 9, "num3"),
          ("external", 8, "num3"), ("vc_start", 12, "text"), ("vc_end", 12, "text"), ("on_pvi", 44, "wrap")]
R_COLS = [("rule", 8, "text"), ("name", 14, "wrap"), ("parameter", 22, "wrap"), ("speed", 8, "num0"),
          ("setting", 30, "wrap"), ("clause", 22, "wrap"), ("source", 46, "wrap")]
FAIL_COLS = [("file", 40, "wrap"), ("reason", 100, "wrap")]

PARAM_ZH = {"max_grade_percent": "最大纵坡 %", "max_length_m": "最大坡长 m（各坡度）", "min_length_m": "最小坡长 m",
            "relief_max_grade_percent": "缓和坡段最大纵坡 %", "relief_min_length_m": "缓和坡段最小长度 m",
            "crest_general_m": "凸形半径一般值 m", "crest_limit_m": "凸形半径极限值 m", "sag_general_m": "凹形半径一般值 m",
            "sag_limit_m": "凹形半径极限值 m", "length_general_m": "竖曲线长度一般值 m", "length_limit_m": "竖曲线长度极限值 m",
            "general_severity": "低于一般值的级别", "min_grade_percent": "最小纵坡 %", "height_steps_m": "高差分级 m",
            "max_average_percent": "最大平均纵坡 %", "window_m": "任意连续长度 m", "window_max_percent": "其平均纵坡上限 %",
            "road_classes": "适用公路等级", "ivl_kmh": "理想速度损失 km/h", "mvl_fraction": "最大速度损失（占运行速度）",
            "altitude_steps_m": "海拔分级 m", "altitude_reduction_percent": "海拔折减 %", "altitude_floor_percent": "折减后不小于 %",
            "reconstruction_allowance_percent": "改建增加 %", "reconstruction_speeds_kmh": "改建适用速度 km/h",
            "class4_altitude_m": "四级公路海拔 m", "class4_max_grade_percent": "四级公路最大纵坡 %",
            "include_end_segments": "检查首末坡段", "enabled": "启用", "note": "说明", "severity": "级别",
            "name": "名称", "between_rows": "表列之间的坡度", "notes": "说明",
            "free_grade_percent": "不限坡长的最大纵坡 %", "justified_allowance_percent": "经论证增加 %",
            "justified_speeds_kmh": "经论证适用速度 km/h", "altitude_reason": "海拔折减说明",
            "altitude_note_above_m": "提示海拔 m", "window_min_height_m": "任意连续长度适用的最小高差 m",
            "beyond_last_row": "末行之后的坡度", "limit_tolerance_fraction": "限值容差（占限值）"}


def file_rows(fr, lang: str = "en", detail_rs=None) -> dict:
    """One file's rows of the Findings and Issues sheets (lists of values), before their place
    in the workbook is known: a batch worker calls this for its files. ``detail_rs``: the
    ruleset, to render the detail sheets of its profiles too (:func:`detail_data`; for the
    files whose details the workbook shows). ``disagreements``: its findings the simulation
    disagrees with (the parent may have the findings no more)."""
    out = {"findings": [finding_row(fr, pr, f, lang) for pr in fr.profiles for f in pr.findings],
           "issues": issue_rows(fr, lang),
           "disagreements": sum(_agrees(f) is False for pr in fr.profiles for f in pr.findings)}
    if detail_rs is not None:
        out["detail"] = [detail_data(fr, pr, detail_rs, lang) if pr.geometry else None for pr in fr.profiles]
    return out


@dataclass(frozen=True)
class RowsRenderer:
    """The workbook writer's per-file render step (:class:`alignment_check.render.FileRenderer`):
    each file's rows (:func:`file_rows`; the detail sheets' data of the first ``detail_files``
    files too) rendered in the batch worker that checked it, put in ``Report.file_sheets`` in
    the parent (:func:`write` uses them as they are)."""

    lang: str = "en"
    detail_files: int = 0           # the files the worker keeps whole, whose details it renders
    findings_rendered: bool = False  # the parent's other writers (text) may still need them

    def render_file(self, report, index: int, ruleset) -> dict:
        return file_rows(report, self.lang, ruleset if index < self.detail_files else None)

    def assemble(self, report: Report, rendered) -> Report:
        rows = tuple(r if isinstance(r, dict) else file_rows(f, self.lang) for r, f in zip(rendered, report.files))
        return replace(report, file_sheets=rows)


def _agrees(f):
    return (f.simulated or {}).get("agrees")


def finding_row(fr, pr, f, lang: str) -> list:
    """The cells of the finding's Findings row, and (not a cell) its unit last."""
    agrees = _agrees(f)
    a, b = pr.display(f.start_m), pr.display(f.end_m)
    return [fr.path, f"{pr.alignment} / {pr.profile}", a if a == b else f"{a}–{b}", f.code,
            catalogue.severity(f.severity, lang), catalogue.word("direction", f.direction, lang),
            round(f.value, 3), round(f.limit, 3), f.clause,
            catalogue.message(f, lang) + (f"; {evidence.describe(f, lang)}" if f.simulated else ""),
            "" if agrees is None else _w("yes" if agrees else "no", lang), f.unit]


def issue_rows(fr, lang: str) -> list[list]:
    sev = catalogue.severity
    rows = [[fr.path, "", i.code, sev(i.severity, lang), i.location, i.message] for i in fr.issues]
    for pr in fr.profiles:
        rows += [[fr.path, pr.alignment, i.code, sev(i.severity, lang), i.location, i.message] for i in pr.issues]
        if pr.error:
            rows.append([fr.path, pr.alignment, "PROFILE-FAILED", sev("error", lang), "", pr.error])
    return rows


class DetailData(NamedTuple):
    """What a detail sheet shows: its heading, its columns and which of them each chart line
    draws (role -> (x column, y column)); a batch worker makes these for the detail files."""

    heading: str
    columns: list           # (header, values); None in values: a gap in the line
    series: dict            # role -> (x column, y column)
    x_range_m: tuple
    z_range_m: tuple
    speed_kmh: float | None  # the operating speed of the simulation; None: not simulated


def detail_data(fr, pr, rs, lang: str) -> DetailData:
    """The grade line with its PVIs and the stretches with findings by severity, and, where
    simulated, both directions' speeds (decimated) with the IVL/MVL lines."""
    g = pr.geometry
    columns: list = []
    series: dict = {}

    def add(role, x_head, xs, y_head, ys):
        series[role] = (len(columns), len(columns) + 1)
        columns.extend([(x_head, xs), (y_head, ys)])

    _speed_columns(pr, rs, lang, columns, series, add)
    # The grade line is drawn through its PVIs (the tangents): a vertical curve leaves them by
    # its E, a metre or two at most, which is below what a chart of the whole profile shows;
    # the curves themselves are in the 纵坡竖曲线表.
    add("pvi", _t("pvi_x", lang), [round(p.station_m, 3) for p in g.pvis], _t("pvi_z", lang),
        [round(p.elevation_m, 3) for p in g.pvis])
    for sev in ("error", "warning", "info"):
        xs, zs = _stretches(g, [f for f in pr.findings if f.severity == sev])
        if xs:
            word = _w("stretch", lang, s=catalogue.severity(sev, lang))
            add(sev, f"{word} {_t('station', lang)}", xs, f"{word} {_t('grade_z', lang)}", zs)
    zs = [p.elevation_m for p in g.pvis]
    speed = pr.design_speed_kmh if pr.traces else None
    return DetailData(f"{fr.path} · {pr.alignment} · {pr.profile} · {pr.design_speed_kmh:g} km/h", columns, series,
                      (float(g.start_m), float(g.end_m)), (min(zs), max(zs)), speed)


def _speed_columns(pr, rs, lang, columns, series, add) -> None:
    from ..rules import speed_thresholds_kmh

    for direction, k1, k2 in (("forward", "station", "fwd"), ("reverse", "rev_station", "rev")):
        t = next((t for t in pr.traces if t.direction == direction), None)
        if t is None:
            continue
        pts = _decimate(t.station_m, t.speed_kmh, CHART_POINTS)
        add(k2, _t(k1, lang), [round(x, 2) for x, _ in pts], _t(k2, lang), [round(v, 3) for _, v in pts])
    lines = list(speed_thresholds_kmh(rs, pr.design_speed_kmh).items())
    if not pr.traces or not lines:
        return
    # The IVL/MVL lines across the chart: the profile's two ends, a column of each line's speed.
    x = len(columns)
    g = pr.geometry
    columns.append((f"{'/'.join(code for code, _ in lines)} {_t('station', lang)}", [round(g.start_m, 2), round(g.end_m, 2)]))
    for code, value in lines:
        series[code.lower()] = (x, len(columns))
        columns.append((f"{code} km/h", [round(value, 3)] * 2))


def _tangent_elevation(g, starts, x: float) -> float:
    """The elevation [m] of the tangent through the PVIs at station ``x``."""
    s = g.segments[max(0, min(len(g.segments) - 1, bisect_right(starts, x) - 1))]
    return s.start_elevation_m + s.grade * (x - s.start_m)


def _stretches(g, findings) -> tuple[list, list]:
    """The grade line through the PVIs over the stretches with findings, overlapping stretches
    joined, apart by a gap (None). A finding at one station (a grade change with no curve) is
    drawn 1 % of the profile long, to be seen."""
    starts = [s.start_m for s in g.segments]
    half = max(5.0, 0.005 * (g.end_m - g.start_m))
    spans = sorted((max(a, g.start_m), min(b, g.end_m)) for a, b in
                   ((f.start_m, f.end_m) if f.end_m - f.start_m > 1e-6 else (f.start_m - half, f.end_m + half)
                    for f in findings))
    joined: list[list[float]] = []
    for a, b in spans:
        if joined and a <= joined[-1][1]:
            joined[-1][1] = max(joined[-1][1], b)
        else:
            joined.append([a, b])
    xs: list = []
    zs: list = []
    for a, b in joined:
        for x in [a, *(x for x in starts if a < x < b), b]:
            xs.append(round(x, 2))
            zs.append(round(_tangent_elevation(g, starts, x), 3))
        xs.append(None)
        zs.append(None)
    return xs, zs


def preload() -> None:
    """Import what :func:`write` needs: a batch does it while its workers check the files."""
    import xlsxwriter  # noqa: F401


class _Book:
    """The workbook being written: its formats, the language, the footer and the print set-up."""

    def __init__(self, path: str, lang: str, report_name: str):
        import xlsxwriter

        # No string turns into a formula, a number or a link: text from the input stays text.
        self.wb = xlsxwriter.Workbook(path, {"in_memory": True, "strings_to_formulas": False, "strings_to_urls": False,
                                             "strings_to_numbers": False, "nan_inf_to_errors": False})
        self.lang = lang
        self.footer = "&L" + report_name.replace("&", "&&") + "&C&A&R" + (
            "第 &P 页，共 &N 页" if lang == "zh" else "Page &P of &N")
        base = {"font_size": 10, "valign": "top", "border": 1, "border_color": "#BFBFBF"}
        kinds = {"text": {}, "wrap": {"text_wrap": True}, "num3": {"num_format": "0.000"}, "num2": {"num_format": "0.00"},
                 "num1": {"num_format": "0.0"}, "num0": {"num_format": "0"}, "int": {"num_format": "0"}}
        self.fmt = {k: self.wb.add_format({**base, **v}) for k, v in kinds.items()}
        self.total = {k: self.wb.add_format({**base, **v, "bold": True, "top": 2}) for k, v in kinds.items()}
        self.head = self.wb.add_format({**base, "bold": True, "text_wrap": True, "bg_color": "#D9D9D9", "valign": "vcenter"})
        self.link = self.wb.add_format({**base, "font_color": "#0563C1", "underline": 1})
        self.title = self.wb.add_format({"bold": True, "font_size": 16})
        self.title_row = self.wb.add_format({"bold": True, "font_size": 10, "valign": "bottom"})
        self.bold = self.wb.add_format({"bold": True, "font_size": 11})
        self.label = self.wb.add_format({**base, "bold": True, "bg_color": "#F2F2F2"})
        self.sign = self.wb.add_format({**base, "bottom": 1, "bottom_color": "#000000"})
        self.left = self.wb.add_format({**base, "align": "left"})
        self.mono = self.wb.add_format({**base, "font_name": "Consolas", "font_size": 9})
        self.units: dict = {}
        self.fills = {k: self.wb.add_format({"bg_color": "#" + c}) for k, c in FILLS.items()}

    def unit_format(self, unit: str):
        """A number to 3 decimals with its unit (a dimensionless share: none)."""
        fmt = self.units.get(unit)
        if fmt is None:
            shown = "" if unit == "share" else ' "' + unit.replace('"', '') + '"'
            fmt = self.units[unit] = self.wb.add_format({"font_size": 10, "valign": "top", "border": 1,
                                                         "border_color": "#BFBFBF", "num_format": f"0.000{shown}"})
        return fmt

    def sheet(self, name: str, paper: int = A4, title_rows: tuple[int, int] | None = (0, 0)):
        ws = self.wb.add_worksheet(name)
        ws.set_paper(paper)
        ws.set_landscape()
        ws.fit_to_pages(1, 0)
        ws.set_margins(left=0.4, right=0.4, top=0.5, bottom=0.6)
        ws.set_footer(self.footer)
        if title_rows is not None:
            ws.repeat_rows(*title_rows)
        return ws

    def table(self, name: str, cols, rows, paper: int = A4, status_key: str | None = None,
              totals: list | None = None, special: dict | None = None, sparse: bool = False, units=(),
              filter: bool = True):
        """A table sheet: one header row, ``rows`` of values, an optional totals row; rows
        filled by the word in the ``status_key`` column; ``special``: the formats of some rows."""
        ws = self.sheet(name, paper)
        self.header(ws, cols)
        formats = [self.fmt[kind] for _, _, kind in cols]
        wraps = [(c, w) for c, (_, w, kind) in enumerate(cols) if kind == "wrap"]
        write_rows(ws, 1, rows, formats, special, wraps, sparse, (units, self.unit_format) if units else None)
        last = len(rows)
        if rows and filter:
            ws.autofilter(0, 0, last, len(cols) - 1)
        if totals is not None:
            write_rows(ws, last + 1, [totals], [self.total[kind] for _, _, kind in cols], wraps=wraps)
        if status_key is not None and rows:
            self.status_fills(ws, [k for k, _, _ in cols].index(status_key), last, len(cols))
        return ws

    def header(self, ws, cols) -> None:
        """The header row (its height for the wrapped words), frozen."""
        heads = [_t(key, self.lang) for key, _, _ in cols]
        for c, (key, width, _) in enumerate(cols):
            ws.set_column(c, c, width)
            ws.write_string(0, c, heads[c], self.head)
        ws.set_row(0, row_height(heads, [(c, w - 1) for c, (_, w, _) in enumerate(cols)]) or LINE_PT + 4)
        ws.freeze_panes(1, 0)

    def status_fills(self, ws, col: int, last: int, width: int) -> None:
        from xlsxwriter.utility import xl_col_to_name

        letter = xl_col_to_name(col)
        for key, fill in self.fills.items():
            word = catalogue.status(key, self.lang)
            ws.conditional_format(1, 0, last, width - 1, {"type": "formula", "criteria": f'=${letter}2="{word}"',
                                                          "format": fill})


LINE_PT = 14.0  # the height of a line of 10-point text (CJK fonts are the tallest)


_BREAKS = re.compile(r"[^\s/-]*[\s/-]*")  # a word and the spaces, slashes or hyphens after it


def _units(text: str) -> float:
    """The width of ``text`` in Latin characters of the cells' 10-point font: a CJK character is
    2.6 of them (one plus 0.8 for each UTF-8 byte beyond the first). Measured on LibreOffice's
    pages: a column ``w`` characters wide (11-point digits) holds about 1.35·w Latin characters
    of a 10-point message and 0.52·w CJK characters."""
    return len(text) + 0.8 * (len(text.encode()) - len(text))


def lines(text: str, width: float) -> int:
    """Lines ``text`` takes wrapped in a column ``width`` characters wide: words go whole onto a
    line (breaking after spaces, slashes and hyphens, as LibreOffice and Excel do), a word longer
    than a line (CJK text has no spaces) is broken anywhere. Neither Excel nor LibreOffice fits a
    row's height to wrapped text it did not lay out itself, so the rows are given their heights."""
    per_line = max(1.0, 1.3 * width)  # 1.35 measured, a little to spare
    total = 0
    for part in text.split("\n"):
        count, used = 1, 0.0
        for word in _BREAKS.findall(part):
            fit = _units(word.rstrip())
            if used and used + fit > per_line:
                count, used = count + 1, 0.0
            if fit > per_line:
                extra = math.ceil(fit / per_line) - 1
                count, used = count + extra, fit - extra * per_line
            used += _units(word) - fit if fit > per_line else _units(word)
        total += count
    return total


def row_height(row, wraps) -> float | None:
    """The height [pt] of a row whose wrapped cells need more than one line, else None."""
    n = 1
    for c, w in wraps:
        v = row[c] if c < len(row) else None
        if type(v) is str and len(v) > 0.4 * w:
            n = max(n, _lines_cached(v, w))
    return n * LINE_PT + 2 if n > 1 else None


_LINES: dict = {}


def _lines_cached(text: str, width: float) -> int:
    """:func:`lines`, remembered for the texts that recur (paths, names, clauses) on every row."""
    key = (text, width)
    n = _LINES.get(key)
    if n is None:
        if len(_LINES) > 20000:
            _LINES.clear()
        n = _LINES[key] = lines(text, width)
    return n


def write_rows(ws, first: int, rows, formats, other: dict | None = None, wraps=(), sparse: bool = False,
               units=None) -> None:
    """Rows of plain values from row ``first``: text always as a string cell, numbers as numbers
    (a value that is not finite is left out), None as an empty cell with the column's format.
    ``other``: the formats of some rows (index in ``rows``) instead; ``wraps``: (column, width)
    of the wrapped columns, whose text sets the row's height; ``sparse``: no cell at all for
    an empty value (a long sheet: a third fewer cells to write, the empty cells unbordered);
    ``units``: (columns, unit -> format): each row ends in a unit (not a cell), the format of
    those columns."""
    other = other or {}
    for k, row in enumerate(rows):
        r, fmts = first + k, other.get(k, formats)
        if units:
            row, fmts = _unit_formats(row, fmts, units)
        height = row_height(row, wraps) if wraps else None
        if height:
            ws.set_row(r, height)
        _cells(ws, r, row, fmts, sparse)


def _unit_formats(row, fmts, units):
    """The row without its trailing unit, and the formats with the unit's in ``units[0]``."""
    fmts = list(fmts)
    for c in units[0]:
        fmts[c] = units[1](row[-1])
    return row[:-1], fmts


_INF = (float("inf"), float("-inf"))


#: Excel's limit on the characters of a cell, and the mark a text cut to it ends with.
CELL_LIMIT = 32767
CUT_MARK = " …[cut: {n} characters]"


def cell_text(v: str) -> str:
    """Text as a cell may hold it: within Excel's 32 767 characters, a cut text marked so."""
    if len(v) <= CELL_LIMIT:
        return v
    mark = CUT_MARK.format(n=len(v))
    return v[:CELL_LIMIT - len(mark)] + mark


def _cells(ws, r: int, row, fmts, sparse: bool) -> None:
    s, n = ws.write_string, ws.write_number
    for c, v in enumerate(row):
        if type(v) is str:
            if v or not sparse:
                s(r, c, v if len(v) <= CELL_LIMIT else cell_text(v), fmts[c])
        elif v is not None and v == v and v not in _INF:
            n(r, c, v, fmts[c])
        elif not sparse:
            ws.write_blank(r, c, None, fmts[c])


def write(report: Report, path: str, lang: str = "en", detail_sheets: int = 50, command: list[str] | None = None) -> None:
    """Write the workbook atomically: a temporary file beside the target, then a rename.
    ``command``: the command line, for the cover."""
    import gc

    # XlsxWriter keeps every cell as an object until the file is closed; the cyclic collector
    # would walk those hundreds of thousands of live objects again and again (an eighth of the
    # time), and none of them is garbage. Reference counting still frees what goes.
    enabled = gc.isenabled()
    gc.disable()
    try:
        atomic_write(path, lambda tmp: _write(report, tmp, lang, detail_sheets, command, os.path.basename(path)))
    finally:
        if enabled:
            gc.enable()


def _write(report: Report, tmp: str, lang: str, detail_sheets: int, command, name: str) -> None:
    from xlsxwriter.exceptions import FileCreateError

    try:
        _compose(report, tmp, lang, detail_sheets, command, name)
    except FileCreateError as exc:  # XlsxWriter's name for an OSError on closing the file
        cause = exc.__context__ if isinstance(exc.__context__, OSError) else None
        raise OSError(getattr(cause, "errno", None), getattr(cause, "strerror", None) or str(exc)) from None


def _compose(report: Report, tmp: str, lang: str, detail_sheets: int, command, name: str) -> None:
    book = _Book(tmp, lang, name)
    per_file = report.file_sheets or tuple(file_rows(fr, lang) for fr in report.files)
    detailed = [i for i in report.detail_profiles(detail_sheets) if report.profiles[i][1].geometry is not None]
    names = {i: _t("detail", lang, SHEETS).format(n=n) for n, i in enumerate(detailed, start=1)}
    _cover(book, report, command, per_file)
    _summary(book, report, names, detail_sheets)
    _tables(book, report, per_file, detailed)
    _details(book, report, per_file, names)
    book.wb.close()


def _tables(book: _Book, report: Report, per_file, detailed: list[int]) -> None:
    """Findings, the grades table, Issues, Failed files and the Ruleset."""
    lang = book.lang
    rows = [r for rows in per_file for r in rows["findings"]]
    book.table(_t("findings", lang, SHEETS), F_COLS, rows, status_key="severity",
               totals=_count_totals(rows, 4, len(F_COLS), lang), sparse=True, units=UNIT_COLS)
    _grades(book, report, detailed)
    rows = [r for rows in per_file for r in rows["issues"]]
    book.table(_t("issues", lang, SHEETS), I_COLS, rows, status_key="severity", sparse=True,
               totals=[_w("total", lang), _w("rows", lang, n=len(rows))] + [None] * (len(I_COLS) - 2))
    rows = [[fr.path, fr.error] for fr in report.files if fr.status == "failed"]
    book.table(_t("failed", lang, SHEETS), FAIL_COLS, rows, totals=[_w("total", lang), _w("rows", lang, n=len(rows))])
    book.table(_t("ruleset", lang, SHEETS), R_COLS, _ruleset_rows(report.ruleset, lang))


def _details(book: _Book, report: Report, per_file, names: dict) -> None:
    """The detail sheets, from what the batch workers rendered where they did."""
    given = {}
    for fr, rows in zip(report.files, per_file):
        given.update(zip([id(p) for p in fr.profiles], rows.get("detail") or ()))
    profiles = report.profiles
    for i, sheet_name in names.items():
        fr, pr = profiles[i]
        _detail_sheet(book, sheet_name, given.get(id(pr)) or detail_data(fr, pr, report.ruleset, book.lang))


def _count_totals(rows, sev_col: int, width: int, lang: str) -> list:
    """The Findings' totals row: how many, and how many of each severity."""
    counts = {}
    for r in rows:
        counts[r[sev_col]] = counts.get(r[sev_col], 0) + 1
    text = "；".join(f"{catalogue.severity(s, lang)} {counts[catalogue.severity(s, lang)]}"
                    for s in ("error", "warning", "info") if catalogue.severity(s, lang) in counts)
    out = [_w("total", lang), _w("rows", lang, n=len(rows))] + [None] * (width - 2)
    out[[k for k, _, _ in F_COLS].index("message")] = text
    return out


def _cover(book: _Book, report: Report, command, per_file) -> None:
    """报告信息: what was checked, with what, by which version and command; the counts; the
    reviewer's place; every input with its size and SHA-256."""
    lang, rs = book.lang, report.ruleset
    ws = book.sheet(_t("cover", lang, SHEETS), title_rows=None)
    for c, width in enumerate((24, 64, 14, 68)):
        ws.set_column(c, c, width)
    ws.write_string(0, 0, _w("cover_title", lang), book.title)
    s = report.summary()
    disagree = sum(rows.get("disagreements", 0) for rows in per_file)
    import shlex

    info = [("version", f"aligncheck {__version__}"),
            ("date", time.strftime("%Y-%m-%d %H:%M:%S %z", time.localtime())),
            ("command", shlex.join(command) if command else ""),
            ("rs_name", f"{rs.name}: {rs.title}"), ("rs_source", rs.source), ("rs_file", rs.path or ""),
            ("rs_policy", f"{rs.between_rows}: {rs.between_rows_reason}"), ("vehicle", _vehicles(report, lang))]
    counts = [("n_files", s["files"]), ("n_profiles", s["profiles"]), ("n_failed", s["failed"]),
              ("n_errors", s["errors"]), ("n_warnings", s["warnings"]), ("n_disagree", disagree),
              ("n_skipped", report.skipped)]
    r = 2
    for key, value in info + counts:
        ws.write_string(r, 0, _w(key, lang), book.label)
        _merged(ws, r, value, book.fmt["wrap"] if isinstance(value, str) else book.left)
        if isinstance(value, str) and lines(value, 146) > 1:
            ws.set_row(r, lines(value, 146) * LINE_PT + 2)
        r += 1
    r += 1
    ws.write_string(r, 0, _w("review", lang), book.bold)
    for key in ("reviewer", "signature", "sign_date", "remarks"):
        r += 1
        ws.write_string(r, 0, _w(key, lang), book.label)
        ws.merge_range(r, 1, r, 3, "", book.sign)
        ws.set_row(r, 60 if key == "remarks" else 30)
    r += 2
    ws.write_string(r, 0, _w("inputs", lang), book.bold)
    r += 1
    for c, key in enumerate(("no", "file", "size", "sha")):
        ws.write_string(r, c, _t(key, lang), book.head)
    ws.repeat_rows(r, r)
    failed = {fr.path for fr in report.files if fr.status == "failed"}
    for n, path in enumerate(_inputs(report), start=1):
        r += 1
        size, digest = _digest(path, read=path not in failed)
        ws.write_number(r, 0, n, book.left)
        ws.write_string(r, 1, path, book.fmt["wrap"])
        if lines(path, 64) > 1:
            ws.set_row(r, lines(path, 64) * LINE_PT + 2)
        ws.write(r, 2, size if size is not None else _w("unreadable", lang), book.fmt["int"])
        ws.write_string(r, 3, digest, book.mono)


def _merged(ws, r: int, value, fmt) -> None:
    if isinstance(value, str):
        ws.merge_range(r, 1, r, 3, value, fmt)
    else:
        ws.merge_range(r, 1, r, 3, "", fmt)
        ws.write_number(r, 1, value, fmt)


def _inputs(report: Report) -> list[str]:
    """The files checked, then the ruleset file."""
    out = [fr.path for fr in report.files]
    if getattr(report.ruleset, "path", None):
        out.append(str(report.ruleset.path))
    return out


def _digest(path: str, read: bool = True) -> tuple[int | None, str]:
    """Size and SHA-256 of an input that was read (``read``): a file that failed is not opened
    again (a FIFO, a device, a symlink out of the folder), nor is anything but a regular file."""
    import stat

    if not read:
        return None, ""
    h = hashlib.sha256()
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return None, ""
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as fh:
            if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):
                return None, ""
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
        return os.path.getsize(path), h.hexdigest()
    except OSError:
        return None, ""


def _vehicles(report: Report, lang: str) -> str:
    seen = {}
    for _, pr in report.profiles:
        if pr.vehicle:
            seen.setdefault(pr.vehicle.get("name"), pr.vehicle)
    if not seen:
        return _w("none", lang)
    return "\n".join(f"{name}: " + ", ".join(f"{k} {v:g}" for k, v in v.items() if k != "name" and isinstance(v, (int, float)))
                     for name, v in seen.items())


def _summary(book: _Book, report: Report, names: dict, detail_sheets: int) -> None:
    lang, rs = book.lang, report.ruleset
    rows, links = [], {}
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


def _r(x, n):
    return None if x is None else round(x, n)


def _quote(name: str) -> str:
    return "'" + name.replace("'", "''") + "'"


def _grades(book: _Book, report: Report, detailed: list[int]) -> None:
    """The 纵坡竖曲线表 of the detail profiles (the limit of the detail sheets: a batch of
    hundreds would otherwise write tens of thousands of rows nobody pages), with a totals row
    (the slope lengths added up) after each profile."""
    lang = book.lang
    rows: list[list] = []
    special, unsym = {}, False
    title = [book.title_row] * len(G_COLS)
    total = [book.total[kind] for _, _, kind in G_COLS]
    for i in detailed:
        fr, pr = report.profiles[i]
        # A title row per profile (one cell: its text runs on over the empty ones beside it).
        special[len(rows)] = title
        rows.append([f"{fr.path} · {pr.alignment} · {pr.profile} · {pr.design_speed_kmh:g} km/h"])
        prof_rows, has_unsym = grade_rows(pr, lang)
        unsym |= has_unsym
        rows += prof_rows
        special[len(rows)] = total
        rows.append([_w("total", lang), None, None, None, None, None,
                     round(sum(s.length_m for s in pr.geometry.segments), 3)] + [None] * 7)
    ws = book.table(_t("grades", lang, SHEETS), G_COLS, rows, paper=A3, special=special, filter=False)
    if unsym:
        ws.write_string(len(rows) + 2, 0, _w("unsym", lang))


def grade_rows(pr, lang: str) -> tuple[list[list], bool]:
    """One profile's rows of the 纵坡竖曲线表, and whether it has an unsymmetric curve.

    Per PVI: i₁ the grade before it, i₂ after it, Δi = i₂ − i₁ (> 0 sag, < 0 crest), the slope
    length to the next PVI; for its curve R (the geometry's), T = L/2 and E = T²/(2R) (the
    parabola's external distance; for a circular curve the same to the small-angle order the
    grades have). An unsymmetric curve shows T₁ / T₂ and E = T₁·T₂·|Δi| / (2(T₁+T₂)), the
    parabola's offset at the PVI.
    """
    g = pr.geometry
    curves = {round(c.pvi_m, 6): c for c in g.curves}
    on = _findings_by_pvi(g, pr.findings, lang)
    rows, unsym = [], False
    for k, p in enumerate(g.pvis):
        g1 = g.segments[k - 1].grade if k > 0 else None
        g2 = g.segments[k].grade if k < len(g.segments) else None
        c = curves.get(round(p.station_m, 6))
        row = [k + 1, pr.display(p.station_m), round(p.elevation_m, 3),
               _r(100 * g1, 3) if g1 is not None else None, _r(100 * g2, 3) if g2 is not None else None,
               round(100 * (g2 - g1), 3) if g1 is not None and g2 is not None else None,
               round(g.segments[k].length_m, 3) if g2 is not None else None]
        row += _curve_cells(pr, c, lang) + [on.get(k, "")]
        unsym |= c is not None and c.curve_type == "unsymmetric"
        rows.append(row)
    return rows, unsym


def _curve_cells(pr, c, lang: str) -> list:
    if c is None:
        return [None] * 6
    t1, t2 = c.pvi_m - c.start_m, c.end_m - c.pvi_m
    kind = ("凸" if c.kind == "crest" else "凹") if lang == "zh" else c.kind
    if c.curve_type == "unsymmetric" and abs(t1 - t2) > 1e-6:
        tangent = f"{t1:.3f} / {t2:.3f}"
        external = t1 * t2 * abs(c.grade_out - c.grade_in) / (2 * (t1 + t2))
    else:
        t = c.length_m / 2
        tangent = round(t, 3)
        external = t * t / (2 * c.radius_m) if c.radius_m else None
    return [kind, round(c.radius_m, 1), tangent, _r(external, 3), pr.display(c.start_m), pr.display(c.end_m)]


def _findings_by_pvi(g, findings, lang: str) -> dict[int, str]:
    """Row k: the findings on PVI k's curve (VC-R, VC-L: at or around the PVI) and on the slope
    from PVI k to the next one (the others: every slope their stretch overlaps)."""
    xs = [p.station_m for p in g.pvis]
    out: dict[int, list[str]] = {}
    for f in findings:
        if f.code in CURVE_CODES:
            ks = [min(range(len(xs)), key=lambda k: abs(xs[k] - 0.5 * (f.start_m + f.end_m)))]
        else:
            ks = [k for k in range(len(xs) - 1) if min(f.end_m, xs[k + 1]) - max(f.start_m, xs[k]) > 1e-6]
        text = f"{f.code} {catalogue.severity(f.severity, lang)}"
        for k in ks:
            if text not in out.setdefault(k, []):
                out[k].append(text)
    return {k: "；".join(v) if lang == "zh" else "; ".join(v) for k, v in out.items()}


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


# The detail sheet: heading row, the two charts, then (from a new page) the chart's numbers.
CHART_W, CHART_H = 1060, 300
TABLE_ROW = 33  # the table's header row: below the charts (row 1 on, 20 px a row)


def _detail_sheet(book: _Book, name: str, d: DetailData) -> None:
    lang = book.lang
    ws = book.sheet(name, title_rows=(TABLE_ROW, TABLE_ROW))
    ws.set_column(0, max(len(d.columns), 14) - 1, 10)
    ws.write_string(0, 0, d.heading, book.bold)
    ws.insert_chart(1, 0, _profile_chart(book, name, d), {"x_offset": 2, "y_offset": 4})
    if d.speed_kmh is not None:
        ws.insert_chart(16, 0, _speed_chart(book, name, d), {"x_offset": 2, "y_offset": 4})
    # Profiles carry no ground line (the readers skip ProfSurf): the sheet says so.
    ws.write_string(TABLE_ROW - 1, 0, _w("ground", lang))
    ws.set_h_pagebreaks([TABLE_ROW])
    ws.set_row(TABLE_ROW, 45)
    for c, (head, _) in enumerate(d.columns):
        ws.write_string(TABLE_ROW, c, head, book.head)
    depth = max(len(v) for _, v in d.columns)
    data = [[v[r] if r < len(v) else None for _, v in d.columns] for r in range(depth)]
    # Only the cells there are: a shorter column ends (no empty bordered cells below it).
    n, f = ws.write_number, book.fmt["num3"]
    for r, row in enumerate(data, TABLE_ROW + 1):
        for c, v in enumerate(row):
            if v is not None:
                n(r, c, v, f)
    ws.freeze_panes(TABLE_ROW + 1, 0)


def _ref(name: str, col: int, first: int, n: int) -> list:
    return [name, first, col, first + n - 1, col]


def _line(book, name, d: DetailData, role: str, label: str, width: float = 1.5, dash: str | None = None,
          marker: str | None = None) -> dict:
    x, y = d.series[role]
    n = len(d.columns[y][1])
    s = {"name": label, "categories": _ref(name, x, TABLE_ROW + 1, n), "values": _ref(name, y, TABLE_ROW + 1, n),
         "line": {"color": COLOURS[role], "width": width, **({"dash_type": dash} if dash else {})},
         "marker": {"type": "none"}, "smooth": False}
    if marker:
        s["marker"] = {"type": marker, "size": 5, "border": {"color": COLOURS[role]}, "fill": {"color": COLOURS[role]}}
    return s


def _axes(chart, d: DetailData, lang: str, y_title: str, y_range=None) -> None:
    chart.set_x_axis({"name": _t("station", lang), "min": d.x_range_m[0], "max": d.x_range_m[1],
                      "num_font": {"size": 8}, "name_font": {"size": 9}, "major_gridlines": {"visible": True,
                                                                                           "line": {"color": "#E0E0E0"}}})
    y = {"name": y_title, "num_font": {"size": 8}, "name_font": {"size": 9},
         "major_gridlines": {"visible": True, "line": {"color": "#E0E0E0"}}}
    if y_range:
        y.update(min=y_range[0], max=y_range[1])
    chart.set_y_axis(y)
    chart.set_legend({"position": "bottom", "font": {"size": 8}})
    chart.show_blanks_as("gap")
    chart.set_size({"width": CHART_W, "height": CHART_H})


def _nice_range(lo: float, hi: float) -> tuple[float, float]:
    """An axis range around [lo, hi] on round numbers (a tenth of the span padded on each side)."""
    span = max(hi - lo, 1.0)
    step = 10 ** math.floor(math.log10(span / 2))
    return math.floor((lo - 0.1 * span) / step) * step, math.ceil((hi + 0.1 * span) / step) * step


def _profile_chart(book: _Book, name: str, d: DetailData):
    """纵断面示意图: the grade line with its PVIs marked, and the stretches with findings by severity."""
    lang = book.lang
    chart = book.wb.add_chart({"type": "scatter", "subtype": "straight"})
    chart.add_series(_line(book, name, d, "pvi", _w("grade_line", lang), 1.75, marker="diamond"))
    for sev in ("error", "warning", "info"):
        if sev in d.series:
            chart.add_series(_line(book, name, d, sev, _w("stretch", lang, s=catalogue.severity(sev, lang)), 4.5))
    chart.set_title({"name": _w("profile_chart", lang),
                     "name_font": {"size": 11, "bold": True}})
    _axes(chart, d, lang, _w("metres", lang), _nice_range(*d.z_range_m))
    return chart


def _speed_chart(book: _Book, name: str, d: DetailData):
    """Both directions' simulated speeds and the IVL/MVL lines (dashed), straight lines between
    the samples (no smoothing); the profile chart above it has the same station axis."""
    lang = book.lang
    chart = book.wb.add_chart({"type": "scatter", "subtype": "straight"})
    for role in ("fwd", "rev"):
        if role in d.series:
            chart.add_series(_line(book, name, d, role, _t(role, lang), 2))
    for role in ("ivl", "mvl"):
        if role in d.series:
            chart.add_series(_line(book, name, d, role, f"{role.upper()} km/h", 1.25, dash="dash"))
    chart.set_title({"name": _w("speed_chart", lang),
                     "name_font": {"size": 11, "bold": True}})
    top = 10 * (int(d.speed_kmh * 1.1) // 10 + 1)
    _axes(chart, d, lang, "km/h", (0, top))
    return chart


__all__ = ["write", "file_rows", "detail_data", "preload", "DetailData"]
