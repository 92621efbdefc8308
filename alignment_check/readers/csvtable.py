"""CSV / text PVI tables: English and Chinese headers, K-stations, sniffed delimiters, GBK.

Columns are found by header aliases; a table with no header is read as (station, elevation
[, curve length]) unless its columns prove another layout (the FreeCAD Trails layout
station, curve length, elevation, grade in %, grade out %, recognised by its grades agreeing
with the elevations). Every assumption becomes an issue. Stations must increase; a table that
restarts its stations is accepted only where a station-equation row explains it.
"""

from __future__ import annotations

import csv
import io
import math
import os
import re

from ..errors import InputError
from ..model import PVI, Issue, Profile, ReadResult, StationEquation
from ..stations import parse_station
from ._common import UNIT_TO_M, clean_pvis, decode_text, looks_dense, read_table_bytes

ALIASES = {
    "station": ["station", "chainage", "sta", "pvi station", "pvi_station", "stationing", "kp",
                "桩号", "变坡点桩号", "里程", "里程桩号"],
    "elevation": ["elevation", "elev", "z", "level", "height", "pvi elevation", "pvi_elevation",
                  "高程", "设计高程", "变坡点高程"],
    "length": ["curve length", "curve_length", "l", "vc length", "vcl", "length", "竖曲线长度", "曲线长",
               "竖曲线长"],
    "radius": ["radius", "r", "curve radius", "vc radius", "竖曲线半径", "半径"],
}
_SPACE = re.compile(r"[^\S\n]")
_UNIT_SUFFIX = re.compile(r"\s*[\(\[（].*?[\)\]）]\s*$")


def _norm(h: str) -> str:
    return _UNIT_SUFFIX.sub("", h.strip().strip('"').lower()).strip()


def _split_rows(text: str, path: str) -> tuple[list[list[str]], str]:
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    lines = text.split("\n")
    sample = "\n".join(ln for ln in lines[:50] if ln.strip())
    if not sample:
        raise InputError(path, "empty table")
    for delim, name in ((",", "comma"), (";", "semicolon"), ("\t", "tab")):
        counts = [ln.count(delim) for ln in sample.splitlines()]
        if counts and min(counts[-min(len(counts), 5):]) >= 1:
            try:
                rows = list(csv.reader(io.StringIO(text), delimiter=delim))
            except csv.Error as exc:
                raise InputError(path, f"not a readable {name}-separated table ({exc})") from None
            if not _SPACE.search(text):  # no whitespace but line breaks: no cell to strip
                return rows, name
            return [[c.strip() for c in r] for r in rows], name
    rows = []
    for ln in lines:
        cells: list[str] = []
        for tok in ln.split():
            # "Chainage (m)" split on whitespace: a unit in brackets belongs to the name before it.
            if cells and tok[:1] in "([（" and not _is_number(cells[-1]):
                cells[-1] += " " + tok
            else:
                cells.append(tok)
        rows.append(cells)
    return rows, "whitespace"


def _is_number(cell: str) -> bool:
    try:
        parse_station(cell)
        return True
    except ValueError:
        return False


def read(path: str, units: str | None = None, **options) -> ReadResult:
    """Read one PVI table. ``units``: ``m``, ``ft`` or ``usft`` where the file cannot say (default m)."""
    path = str(path)
    data = read_table_bytes(path)
    text, issues = decode_text(data, path)
    rows, delim = _split_rows(text, path)
    numbered = [(i + 1, r) for i, r in enumerate(rows) if any(r)]
    if not numbered:
        raise InputError(path, "empty table")
    factor = 1.0
    if units:
        key = {"m": "m", "ft": "ft", "usft": "usft"}.get(units)
        if key is None:
            raise InputError(path, f"--units must be m, ft or usft, not {units!r}")
        factor = UNIT_TO_M[key]
    else:
        issues.append(Issue("UNITS-ASSUMED", "a table cannot state its units: read as metres "
                            "(use --units ft|usft otherwise)", "", "info"))

    name = None
    equations_raw: list[tuple[float, float, int]] = []
    header_line, cols = _find_header(numbered)
    if cols is not None:
        data_rows = [(n, r) for n, r in numbered if n > header_line]
        layout = "header"
        for n, r in numbered:
            if n < header_line and r and r[0] and not _is_number(r[0]):
                name = r[0]
    else:
        # No header: rows before the first full data row are a name or a station equation.
        width = max(len([c for c in r if c]) for _, r in numbered)
        data_rows = []
        for n, r in numbered:
            filled = [c for c in r if c]
            if not data_rows and len(filled) < min(width, 3):
                if not _is_number(filled[0]):
                    name = filled[0]
                    issues.append(Issue("TABLE-NAME", f"row {n} read as the alignment name {name!r}", f"line {n}", "info"))
                elif len(filled) == 2 and all(_is_number(c) for c in filled):
                    equations_raw.append((float(filled[0]), float(filled[1]), n))
                    issues.append(Issue("STATION-EQUATION", f"row {n} read as a station equation: back "
                                        f"{filled[0]}, ahead {filled[1]}", f"line {n}", "info"))
                else:
                    raise InputError(path, f"cannot read row {n}: {','.join(r)[:60]!r}", f"line {n}")
                continue
            data_rows.append((n, r))
        cols, layout = _guess_layout(data_rows, path)
        issues.append(Issue("NO-HEADER", f"no header row: columns read as {layout}", "", "info"))

    pvis_raw: list[tuple[float, float, float, float | None, int]] = []
    i_sta, i_z = cols["station"], cols["elevation"]
    i_len, i_rad = cols.get("length"), cols.get("radius")
    if i_len is None and i_rad is None:
        # The common dense table (station, elevation, plain numbers) in one pass; anything
        # else (K-stations, blanks, bad cells) goes through the row-by-row checks below.
        try:
            stas = [float(r[i_sta]) for _, r in data_rows]
            zs = [float(r[i_z]) for _, r in data_rows]
        except (ValueError, IndexError):
            pass
        else:
            if all(map(math.isfinite, stas)) and all(map(math.isfinite, zs)):
                pvis_raw = [(sta, z, 0.0, None, n) for sta, z, (n, _) in zip(stas, zs, data_rows)]
                data_rows = []
    for n, r in data_rows:
        width = len(r)
        sta_text = r[i_sta] if i_sta < width else ""
        z_text = r[i_z] if i_z < width else ""
        if not sta_text and not z_text and not any(r):
            continue
        try:
            sta = parse_station(sta_text)
        except ValueError:
            raise InputError(path, f"station {sta_text[:30]!r} is not a station", f"line {n}, column {i_sta + 1}") from None
        z = _num(z_text, path, n, i_z, "elevation")
        len_text = r[i_len] if i_len is not None and i_len < width else ""
        rad_text = r[i_rad] if i_rad is not None and i_rad < width else ""
        length = _num(len_text, path, n, i_len, "curve length") if len_text else 0.0
        radius = _num(rad_text, path, n, i_rad, "radius") if rad_text else None
        if length < 0:
            raise InputError(path, f"negative curve length {length:g}", f"line {n}")
        pvis_raw.append((sta, z, length, abs(radius) if radius else None, n))
    if not pvis_raw:
        raise InputError(path, "no data rows")

    equations: list[StationEquation] = []
    pvis: list[PVI] = []
    offset = 0.0
    eq_iter = list(equations_raw)
    prev_display = None
    if not eq_iter:  # no station equation: every row as it is
        # tuple.__new__ with all seven fields: a PVI without the Python-level constructor (a
        # dense survey has tens of thousands of rows).
        new = tuple.__new__
        pvis = [new(PVI, (sta * factor, z * factor, length * factor / 2, length * factor / 2,
                          radius * factor if radius else None,
                          "parabolic" if length else ("circular" if radius else None), f"line {n}"))
                for sta, z, length, radius, n in pvis_raw]
        pvis_raw = []
    for sta, z, length, radius, n in pvis_raw:
        if prev_display is not None and sta < prev_display - 1e-9 and eq_iter:
            back, ahead, eq_row = eq_iter.pop(0)
            if sta >= ahead:
                equations.append(StationEquation((back + offset) * factor, back * factor, ahead * factor))
                offset += back - ahead
                issues.append(Issue("STATION-EQUATION-APPLIED", f"stations restart at row {n}: station "
                                    f"equation of row {eq_row} applied (internal = {back:g} + (station − {ahead:g}))",
                                    f"line {n}", "info"))
        prev_display = sta
        internal = (sta + offset) * factor
        kind = "parabolic" if length else ("circular" if radius else None)
        pvis.append(PVI(internal, z * factor, length * factor / 2, length * factor / 2,
                        radius * factor if radius else None, kind, f"line {n}"))
    pvis, more = clean_pvis(pvis, path, "table")
    issues.extend(more)
    alignment = name or os.path.splitext(os.path.basename(path))[0]
    kind = "points" if looks_dense(pvis) else "pvi"
    if kind == "points":
        issues.append(Issue("DENSE-POINTS", f"{len(pvis)} closely spaced points with no curves: read as a sampled "
                            "grade line and fitted into tangents and vertical curves", "", "info"))
    return ReadResult((Profile(source=path, alignment=alignment, name="design", pvis=tuple(pvis), kind=kind,
                               station_equations=tuple(equations)),), tuple(issues))


def _num(text: str, path: str, line: int, col: int | None, what: str) -> float:
    try:
        return _finite(float(text))
    except (ValueError, OverflowError):
        pass
    try:
        value = float(text)
    except ValueError:
        raise InputError(path, f"{what} {text[:30]!r} is not a number", f"line {line}, column {(col or 0) + 1}") from None
    if not math.isfinite(value):
        raise InputError(path, f"{what} {text[:30]!r} is not a finite number", f"line {line}, column {(col or 0) + 1}")
    return value


# Words that mark a column as something else (ground, grade, remarks), never a design value.
_OTHER = ("地面", "原地", "ground", "existing", "坡度", "grade", "备注", "remark", "坡长")
# Substrings that identify a column when no alias matches exactly (e.g. "竖曲线半径R").
_CONTAINS = {"station": ("桩号", "里程", "station", "chainage"), "elevation": ("设计高程", "高程", "elev"),
             "length": ("曲线长", "curve length"), "radius": ("半径", "radius")}


def _finite(value: float) -> float:
    if value - value != 0.0:  # nan or inf
        raise OverflowError
    return value


def _find_header(numbered: list[tuple[int, list[str]]]) -> tuple[int, dict[str, int] | None]:
    for n, r in numbered[:10]:
        cols: dict[str, int] = {}
        for i, h in enumerate(r):
            key = _norm(h)
            for field, names in ALIASES.items():
                if key in names and field not in cols:
                    cols[field] = i
        for field, parts in _CONTAINS.items():
            if field in cols:
                continue
            for part in parts:
                hit = [i for i, h in enumerate(r) if i not in cols.values() and part in _norm(h)
                       and not any(o in _norm(h) for o in _OTHER)]
                if hit:
                    cols[field] = hit[0]
                    break
        if "station" in cols and "elevation" in cols:
            return n, cols
    return 0, None


def _guess_layout(rows: list[tuple[int, list[str]]], path: str) -> tuple[dict[str, int], str]:
    """Headerless columns: (station, elevation[, curve length]) unless the Trails layout proves itself."""
    if not rows:
        raise InputError(path, "no data rows")
    width = min(len(r) for _, r in rows)
    if width < 2:
        raise InputError(path, "a PVI table needs at least station and elevation columns", f"line {rows[0][0]}")
    if width >= 5:
        # station, curve length, elevation, grade in %, grade out %: check the grades.
        try:
            vals = [(float(r[0]), float(r[2]), float(r[3]), float(r[4])) for _, r in rows]
            agree = total = 0
            for a, b in zip(vals, vals[1:]):
                if b[0] <= a[0]:
                    continue
                g = 100 * (b[1] - a[1]) / (b[0] - a[0])
                total += 1
                agree += abs(g - a[3]) < 0.05 and abs(g - b[2]) < 0.05
            if total and agree >= 0.8 * total:
                return {"station": 0, "length": 1, "elevation": 2}, \
                    "station, curve length, elevation, grade in %, grade out % (grades agree with the elevations)"
        except ValueError:
            pass
    cols = {"station": 0, "elevation": 1}
    if width >= 3:
        cols["length"] = 2
        return cols, "station, elevation, curve length"
    return cols, "station, elevation"
