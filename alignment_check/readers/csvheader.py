"""The CSV table's header: the names of its columns (aliases), the columns it has that the
checker does not read, and the bare "length" column (a curve's or a segment's?)."""

from __future__ import annotations

import math
import re

from ..model import Ground, Issue
from ..words import both, issue
from .cleanup import CappedIssues, ground_line

# Header names as designers and their tools write them (compared by ``norm``: lower-case, a unit
# in brackets removed, "_" and runs of spaces read as one space: "VC_Length (ft)" is "vc length").
# Civil 3D's PVI grid and reports: "PVI Station", "PVI Elevation", "Profile Curve Length",
# "Curve Radius" (its "K Value", "Grade In/Out" and "A" are not read); OpenRoads: "VPI Station",
# "VPI Elevation", "VC Length"; 12d: "IP Chainage", "Height", "VC Length"; 纬地/鸿业 tables:
# 变坡点桩号, 变坡点高程, 竖曲线半径 (R), 竖曲线长度 (L), with 切线长 T, 外距 E, 坡长 not read.
ALIASES = {
    "station": ["station", "chainage", "sta", "sta.", "pvi station", "pvi sta", "pvi sta.", "pvi chainage",
                "vpi station", "vpi sta", "ip chainage", "ip station", "stationing", "kp",
                "km", "pk", "progressive", "progressiva", "abscisse", "station (m)", "dist", "distance",
                "桩号", "变坡点桩号", "里程", "里程桩号", "变坡点里程", "中桩桩号"],
    "elevation": ["elevation", "elev", "elev.", "z", "level", "height", "rl", "reduced level", "pvi elevation",
                  "pvi elev", "pvi elev.", "pvi level", "pvi height", "vpi elevation", "vpi elev", "ip level",
                  "ip height", "design elevation", "design level", "höhe", "hoehe", "quota",
                  "cota", "altitude", "cote",
                  "高程", "设计高程", "变坡点高程", "标高", "设计标高", "变坡点标高", "路面标高", "设计高"],
    "length": ["curve length", "vc length", "vcl", "lvc", "vc", "vc len", "curve len", "vertical curve length",
               "vert curve length", "vert. curve length", "profile curve length", "pvi curve length",
               "length of curve", "length of vertical curve", "vc l",
               "竖曲线长度", "曲线长", "竖曲线长", "曲线长度", "竖曲线长度l", "曲线长l"],
    # K = L/A, the length per percent of grade change (AASHTO; Civil 3D's "K Value"): L = K·|A|.
    "k": ["k", "k value", "k-value", "kvalue", "k factor", "rate of vertical curvature"],
    "radius": ["radius", "r", "curve radius", "vc radius", "vc r", "vertical curve radius", "vertical radius",
               "vert curve radius", "profile curve radius", "pvi curve radius",
               "竖曲线半径", "半径", "竖曲线半径r", "半径r"],
}
# Bare names that are a vertical curve's length in a PVI table, but could be a segment's (the
# distance between PVIs, 坡长): read as the curve length only where no column names the curve
# length outright, said in an issue, and refused where the values are the distances between PVIs.
BARE_LENGTH = ("length", "l", "len", "len.")
# Columns the checker knows and does not read: why, and how much it matters (a K value or a
# tangent length defines a curve the checker then misses: a warning; what it computes: a note).
_CURVE_NOT_READ = "warning"
_COMPUTED = "info"
# ... each as its phrasebook key (``issue.``) and its severity.
_UNUSED_WHY = {
    "t": ("column-tangent", _CURVE_NOT_READ),
    "tangent length": ("column-tangent", _CURVE_NOT_READ),
    "切线长": ("column-tangent", _CURVE_NOT_READ),
    "grade": ("column-grade", _COMPUTED),
    "坡度": ("column-grade", _COMPUTED),
    "坡长": ("column-slope-length", _COMPUTED),
    "segment length": ("column-slope-length", _COMPUTED),
}

# The columns above the checker computes, by what they hold: a slope's grade, a slope's length
# (``suggest --out FIXED.csv`` rewrites them where it can tell their convention).
_COMPUTED_KINDS = {"grade": ("grade", "坡度", "纵坡"), "slope length": ("坡长", "segment length", "slope length")}


def computed_kind(cell: str) -> str | None:
    """Whether a header cell names a column the checker computes: ``"grade"`` (坡度, Grade In,
    grade (%)), ``"slope length"`` (坡长), else None."""
    key = norm(cell)
    for kind, words in _COMPUTED_KINDS.items():
        if key and any(w in key for w in words):
            return kind
    return None


# Columns that hold no design value (remarks, numbering, the ground line): an info note, not a
# warning; the warning is for a column the checker does not know, which may hold what it misses.
_NO_DESIGN_VALUE = ("备注", "remark", "note", "说明", "description", "comment", "序号", "编号")
# The ground line (existing, original, natural ground): by a word it contains, or a whole word.
_GROUND = ("地面", "原地", "ground", "existing", "natural", "surface")
_GROUND_WORDS = frozenset(("eg", "og", "ns", "ngl", "egl", "ogl", "nsl"))
_HORIZONTAL = ("平曲线", "horizontal")
_NO_DESIGN_VALUE_EXACT = ("no", "no.", "id", "#", "nr", "nr.")

_UNIT_SUFFIX = re.compile(r"\s*[\(\[（].*?[\)\]）]\s*$")
# Words that mark a column as something else (ground, a horizontal curve, grade, remarks), never
# a design value.
_OTHER = _GROUND + _HORIZONTAL + ("坡度", "grade", "备注", "remark", "坡长")
# Words that mark the design line where two columns name one field ("Elevation", "FG Elevation").
_DESIGN_WORDS = ("design", "设计", "fg", "fgl", "finished", "proposed", "pgl")
# Substrings that identify a column when no alias matches exactly (e.g. "竖曲线半径R").
_CONTAINS = {"station": ("桩号", "里程", "station", "chainage"),
             "elevation": ("设计高程", "高程", "标高", "elev", "level", "height"),
             "length": ("曲线长", "curve length"), "radius": ("半径", "radius"), "k": ()}

def norm(h: str) -> str:
    """A header cell as the aliases are written: lower-case, a unit in brackets removed, "_" and
    runs of whitespace one space."""
    return " ".join(_UNIT_SUFFIX.sub("", h.strip().strip('"').lower()).replace("_", " ").split())



def ground_column(cells: list[str], cols: dict[str, int]) -> int | None:
    """The column of the ground line's elevations ("地面高程", "EG Elevation", "Natural Surface
    Level"): the first header cell no design field takes that names the ground and no station."""
    taken = set(cols.values())
    for i, cell in enumerate(cells):
        key = norm(cell)
        if key and i not in taken and _is_ground(key) and not any(w in key for w in _CONTAINS["station"]):
            return i
    return None


def unused_columns(line: int, cells: list[str], cols: dict[str, int]) -> CappedIssues:
    """An issue for each named header cell the checker does not read: a warning for a column not
    recognised or a second column for a field another column gives, a note for one known to hold
    no design value (remarks, numbering, the ground line, grades the checker computes). The
    ground line's column (:func:`ground_column`) is read, to be drawn: a note says so."""
    issues = CappedIssues()
    read_as = {i: field for field, i in cols.items()}
    ground = ground_column(cells, cols)
    for i, cell in enumerate(cells):
        key = norm(cell)
        if not key or i in read_as:
            continue
        if i == ground:
            issues.append(issue("COLUMN-GROUND", "column-ground-read", i + 1, repr(cell[:40]),
                                location=f"line {line}, column {i + 1}"))
            continue
        twin = next((f for f in cols if names_field(key, f)), None)
        where = f"line {line}, column {i + 1}"
        if twin is not None:  # two columns for one field: the reader chose (a warning)
            bare = twin == "length" and key in BARE_LENGTH
            issues.append(issue("COLUMN-UNUSED", "column-twin-bare" if bare else "column-twin", i + 1,
                                repr(cell[:40]), cols[twin] + 1, repr(cells[cols[twin]]), both(FIELD_NAMES[twin]),
                                repr(cell[:20]), location=where, severity="warning"))
            continue
        severity, words = _why_unused(key)
        issues.append(issue("COLUMN-UNUSED", words, i + 1, repr(cell[:40]), location=where, severity=severity))
    return issues


def _why_unused(key: str) -> tuple[str, str]:
    """How much a header cell no field takes matters (``info`` for a column known to hold no
    design value or one the checker computes, ``warning`` for one it does not know), and its
    message's key in the phrasebook (``issue.``), which says why it is not read."""
    known = _UNUSED_WHY.get(key) or next((w for k, w in _UNUSED_WHY.items() if len(k) > 1 and k in key), None)
    if known is not None:
        return known[1], known[0]
    if _is_ground(key):
        return "info", "column-ground"
    if any(w in key for w in _HORIZONTAL):
        return "info", "column-horizontal"
    if key in _NO_DESIGN_VALUE_EXACT or any(w in key for w in _NO_DESIGN_VALUE):
        return "info", "column-no-value"
    return "warning", "column-unknown"


def names_field(key: str, field: str) -> bool:
    """True where the normalised header cell ``key`` names ``field`` (an alias, a word it
    contains, a bare length for the curve length)."""
    if key in ALIASES[field] or (field == "length" and key in BARE_LENGTH):
        return True
    return any(part in key for part in _CONTAINS[field]) and not is_other(key)


#: Each field's name in both languages (the phrasebook's ``arg.`` id).
FIELD_NAMES = {"station": "arg.station", "elevation": "arg.elevation", "length": "arg.vertical-curve-length",
               "radius": "arg.vertical-curve-radius", "k": "arg.K-value"}



def is_other(key: str) -> bool:
    """A column that holds something beside the design line (the ground, a horizontal curve, a
    grade, a remark): never taken for a design field by a word it contains."""
    return any(o in key for o in _OTHER) or _is_ground(key)


def _is_ground(key: str) -> bool:
    """A name of the ground line ("EG Elevation", "地面高程", "Natural Surface Level")."""
    return any(w in key for w in _GROUND) or not _GROUND_WORDS.isdisjoint(key.split())


def _is_design(key: str) -> bool:
    """A name marked as the design line: an English design word as a whole word ("FG Level"),
    设计 anywhere ("设计高程")."""
    words = key.split()
    return any((w in words) if w.isascii() else (w in key) for w in _DESIGN_WORDS)


def _design_first(normed: list[str]) -> list[int]:
    """The columns in the order the aliases are tried: those marked as the design line first
    ("FG Elevation" before "Elevation"), then the rest, each in table order."""
    marked = [i for i, key in enumerate(normed) if _is_design(key)]
    return marked + [i for i in range(len(normed)) if i not in marked]


def find_header(numbered: list[tuple[int, list[str]]]) -> tuple[int, dict[str, int]] | None:
    """(index, columns) of the first of the first ten rows that names a station and an elevation."""
    for at, (_, r) in enumerate(numbered[:10]):
        cols = match_columns(r)
        if "station" in cols and "elevation" in cols:
            return at, cols
    return None


def match_columns(r: list[str]) -> dict[str, int]:
    """The column of each field a row of names gives: by an alias (the design line's columns
    first), else by a word its name contains; a bare "length" (``BARE_LENGTH``) is the curve
    length only where no column names the curve length outright."""
    normed = [norm(h) for h in r]
    cols = _by_alias(normed)
    for field, parts in _CONTAINS.items():
        if field not in cols:
            hit = column_containing(normed, parts, cols.values())
            if hit is not None:
                cols[field] = hit
    if "length" not in cols:
        bare = next((i for i, key in enumerate(normed) if key in BARE_LENGTH and i not in cols.values()), None)
        if bare is not None:
            cols["length"] = bare
    return cols


def _by_alias(normed: list[str]) -> dict[str, int]:
    """The fields whose alias a column's name is ("FG Elevation" an elevation's), the columns
    marked as the design line tried first."""
    cols: dict[str, int] = {}
    for i in _design_first(normed):
        key = normed[i]
        for field, names in ALIASES.items():
            if key in names or (field == "elevation" and _strip_design(key) in names):
                cols.setdefault(field, i)
    return cols


def _strip_design(key: str) -> str:
    """``fg elevation`` → ``elevation``: the design word taken off an English name."""
    words = key.split()
    return " ".join(w for w in words if w not in _DESIGN_WORDS) if len(words) > 1 else key


def column_containing(normed: list[str], parts, taken) -> int | None:
    """The first column not ``taken`` whose name contains one of ``parts`` (in turn) and no ``_OTHER``."""
    for part in parts:
        for i, h in enumerate(normed):
            if part in h and i not in taken and not is_other(h):
                return i
    return None



def bare_length(pvis_raw, bare: tuple[int, int, str], issues: list[Issue]):
    """The rows with the bare-named length column (``BARE_LENGTH``) read as the curve length,
    said; where every length given is the distance to the PVI before or after (a segment's
    length, 坡长), the column is not read, and a warning says so."""
    line, col, cell = bare
    given = [(k, row[2]) for k, row in enumerate(pvis_raw) if row[2]]
    where = f"line {line}, column {col + 1}"

    def is_gap(k: int, length: float) -> bool:
        gaps = [abs(pvis_raw[j][0] - pvis_raw[k][0]) for j in (k - 1, k + 1) if 0 <= j < len(pvis_raw)]
        return any(abs(length - g) <= 1e-3 * max(1.0, g) for g in gaps)

    if len(given) >= 2 and all(is_gap(k, length) for k, length in given):
        issues.append(issue("COLUMN-UNUSED", "column-bare-segment", col + 1, repr(cell[:40]), location=where,
                            severity="warning"))
        return [(sta, z, 0.0, radius, n) for sta, z, _, radius, n in pvis_raw]
    issues.append(issue("COLUMN-ASSUMED", "column-bare-length", col + 1, repr(cell[:40]), location=where))
    return pvis_raw


# Units a header may state in brackets after a station or elevation name: "Station (ft)".
_STATED = re.compile(r"[\(\[（]\s*([^\)\]）]*?)\s*[\)\]）]\s*$")
_UNIT_WORDS = {"ft": "ft", "feet": "ft", "foot": "ft", "'": "ft", "英尺": "ft", "us ft": "usft", "usft": "usft",
               "us survey ft": "usft", "survey ft": "usft", "us survey feet": "usft", "sft": "usft",
               "us survey foot": "usft", "survey foot": "usft", "survey feet": "usft", "us feet": "usft",
               "us foot": "usft", "美国测量英尺": "usft", "international foot": "ft", "international feet": "ft",
               "m": "m", "metre": "m", "meter": "m", "metres": "m", "meters": "m", "米": "m"}


def stated_unit(cells: list[str], cols: dict[str, int]) -> tuple[str, int] | None:
    """(unit, column) that the station's (else the elevation's) header states in brackets:
    ``m``, ``ft`` or ``usft``; None where neither states one the reader knows."""
    for i in (cols[f] for f in ("station", "elevation") if f in cols and cols[f] < len(cells)):
        m = _STATED.search(cells[i])
        unit = _UNIT_WORDS.get(" ".join(m.group(1).lower().replace(".", " ").split())) if m else None
        if unit:
            return unit, i
    return None


def k_lengths(pvis_raw, data_rows, k_col: tuple[int, int, str], number, issues: list[Issue]):
    """The rows with a K value (K = L/A: the curve length per percent of grade change) and
    neither a curve length nor a radius given: their curve length L = K·|A|, A the grade change
    [%] between the rows either side; said once. ``number(text, line, col, what)`` reads a cell.
    A row with a length or radius keeps it; a profile's end rows have no curve (they are ignored
    and said so by the geometry)."""
    line, col, cell = k_col
    out, used = list(pvis_raw), 0
    for k in range(1, len(pvis_raw) - 1):
        (s0, z0), (s1, z1, length, radius, n), (s2, z2) = pvis_raw[k - 1][:2], pvis_raw[k], pvis_raw[k + 1][:2]
        r = data_rows[k][1]
        text = r[col].strip() if col < len(r) else ""
        if not text or length or radius or not s0 < s1 < s2:
            continue  # no K, the row's own curve, or stations out of order (the checks name them)
        a_percent = 100 * abs((z2 - z1) / (s2 - s1) - (z1 - z0) / (s1 - s0))
        out[k] = (s1, z1, abs(number(text, n, col, "K value")) * a_percent, radius, n)
        used += 1
    if used:
        issues.append(issue("K-VALUE", "column-k-value", col + 1, repr(cell[:40]), used,
                            location=f"line {line}, column {col + 1}"))
    return out


def read_ground(header_row, cols, data_rows, pvis, factor: float, issues: list[Issue]) -> Ground | None:
    """The ground line of a table with a ground column (:func:`ground_column`): each
    row's ground elevation at the row's internal station (station equations applied, as its
    PVI's: ``pvis`` before cleaning, one a row); rows without one are skipped."""
    line, cells = header_row
    col = ground_column(cells, cols)
    if col is None:
        return None
    source, where = f"column {col + 1} {cells[col][:40]!r}", f"line {line}, column {col + 1}"
    station_of = {p.location: p.station_m for p in pvis}
    xs, zs = [], []
    for n, r in data_rows:
        text = (r[col] if col < len(r) else "")
        if not text or f"line {n}" not in station_of:
            continue
        try:
            z = float(text)
            if not math.isfinite(z):
                raise ValueError(text)
        except ValueError:
            issues.append(issue("GROUND-UNREAD", "ground-nan", source, repr(text[:20]), location=f"line {n}, column {col + 1}",
                                severity="warning"))
            return None
        xs.append(station_of[f"line {n}"])
        zs.append(z * factor)
    ground, more = ground_line(xs, zs, source, where)
    issues.extend(more)
    return ground
