"""The CSV table's header: the names of its columns (aliases), the columns it has that the
checker does not read, and the bare "length" column (a curve's or a segment's?)."""

from __future__ import annotations

import re

from ..model import Issue
from ..words import issue
from ._common import CappedIssues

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
    "radius": ["radius", "r", "curve radius", "vc radius", "vc r", "vertical curve radius", "vertical radius",
               "vert curve radius", "profile curve radius", "pvi curve radius",
               "竖曲线半径", "半径", "竖曲线半径r", "半径r"],
}
# Bare names that are a vertical curve's length in a PVI table, but could be a segment's (the
# distance between PVIs, 坡长): read as the curve length only where no column names the curve
# length outright, said in an issue, and refused where the values are the distances between PVIs.
BARE_LENGTH = ("length", "l", "len", "len.")
# Columns the checker knows and does not read: what the warning adds to say why.
_UNUSED_WHY = {
    "k": "K values are not read (give the curve length or radius)",
    "k value": "K values are not read (give the curve length or radius)",
    "grade": "grades are computed from the stations and elevations",
    "坡度": "grades are computed from the stations and elevations",
    "t": "tangent lengths are not read (give the curve length or radius)",
    "切线长": "tangent lengths are not read (give the curve length or radius)",
}

# Columns that hold no design value (remarks, numbering, the ground line): an info note, not a
# warning; the warning is for a column the checker does not know, which may hold what it misses.
_NO_DESIGN_VALUE = ("备注", "remark", "note", "说明", "description", "comment", "序号", "编号")
_GROUND = ("地面", "原地", "ground", "existing")
_NO_DESIGN_VALUE_EXACT = ("no", "no.", "id", "#", "nr", "nr.")

_UNIT_SUFFIX = re.compile(r"\s*[\(\[（].*?[\)\]）]\s*$")
# Words that mark a column as something else (ground, grade, remarks), never a design value.
_OTHER = ("地面", "原地", "ground", "existing", "坡度", "grade", "备注", "remark", "坡长")
# Substrings that identify a column when no alias matches exactly (e.g. "竖曲线半径R").
_CONTAINS = {"station": ("桩号", "里程", "station", "chainage"),
             "elevation": ("设计高程", "高程", "标高", "elev", "level", "height"),
             "length": ("曲线长", "curve length"), "radius": ("半径", "radius")}

def norm(h: str) -> str:
    """A header cell as the aliases are written: lower-case, a unit in brackets removed, "_" and
    runs of whitespace one space."""
    return " ".join(_UNIT_SUFFIX.sub("", h.strip().strip('"').lower()).replace("_", " ").split())



def unused_columns(line: int, cells: list[str], cols: dict[str, int]) -> CappedIssues:
    """An issue for each named header cell the checker does not read: a warning for a column not
    recognised or a second column for a field another column gives, a note for one known to hold
    no design value (remarks, numbering, the ground line, grades the checker computes)."""
    issues = CappedIssues()
    read_as = {i: field for field, i in cols.items()}
    for i, cell in enumerate(cells):
        key = norm(cell)
        if not key or i in read_as:
            continue
        twin = next((f for f in cols if names_field(key, f)), None)
        words = ""
        if twin is not None:
            why = f"column {cols[twin] + 1} {cells[cols[twin]]!r} is read as the {FIELD_NAMES[twin]}"
            if twin == "length" and key in BARE_LENGTH:
                why += f" (a bare {cell[:20]!r} may be a segment's length)"
            severity = "warning"  # two columns for one field: the reader chose
        else:
            why, severity, words = _why_unused(key)
        where = f"line {line}, column {i + 1}"
        if words:
            issues.append(issue("COLUMN-UNUSED", words, i + 1, repr(cell[:40]), location=where, severity=severity))
        else:
            issues.append(Issue("COLUMN-UNUSED", f"column {i + 1} {cell[:40]!r} is not read: {why}", where, severity))
    return issues


def _why_unused(key: str) -> tuple[str, str, str]:
    """Why a header cell no field takes is not read, how much it matters (``info`` for a column
    known to hold no design value or one the checker computes, ``warning`` for one it does not
    know), and the message's key in ``words.ISSUES`` where it has one ("" otherwise)."""
    known = _UNUSED_WHY.get(key) or next((w for k, w in _UNUSED_WHY.items() if len(k) > 1 and k in key), None)
    if known is not None:  # a K value or tangent length defines a curve the checker then misses
        return known, "info" if known.startswith("grades") else "warning", ""
    if any(w in key for w in _GROUND):
        return "", "info", "column-ground"
    if key in _NO_DESIGN_VALUE_EXACT or any(w in key for w in _NO_DESIGN_VALUE):
        return "", "info", "column-no-value"
    return "", "warning", "column-unknown"


def names_field(key: str, field: str) -> bool:
    """True where the normalised header cell ``key`` names ``field`` (an alias, a word it
    contains, a bare length for the curve length)."""
    if key in ALIASES[field] or (field == "length" and key in BARE_LENGTH):
        return True
    return any(part in key for part in _CONTAINS[field]) and not any(o in key for o in _OTHER)


FIELD_NAMES = {"station": "station", "elevation": "elevation", "length": "vertical curve length",
                "radius": "vertical curve radius"}



def match_columns(r: list[str]) -> dict[str, int]:
    """The column of each field a row of names gives: by an alias, else by a word its name
    contains; a bare "length" (``BARE_LENGTH``) is the curve length only where no column names
    the curve length outright."""
    normed = [norm(h) for h in r]
    cols: dict[str, int] = {}
    for i, key in enumerate(normed):
        for field, names in ALIASES.items():
            if key in names:
                cols.setdefault(field, i)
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


def column_containing(normed: list[str], parts, taken) -> int | None:
    """The first column not ``taken`` whose name contains one of ``parts`` (in turn) and no ``_OTHER``."""
    for part in parts:
        for i, h in enumerate(normed):
            if part in h and i not in taken and not any(o in h for o in _OTHER):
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
        issues.append(Issue("COLUMN-UNUSED", f"column {col + 1} {cell[:40]!r} is not read as the vertical curve "
                            "length: its values are the distances between PVIs (a segment's length); the PVIs "
                            "are read without curves", where, "warning"))
        return [(sta, z, 0.0, radius, n) for sta, z, _, radius, n in pvis_raw]
    issues.append(Issue("COLUMN-ASSUMED", f"column {col + 1} {cell[:40]!r} read as the vertical curve length "
                        "(a bare length; its values are not the distances between PVIs)", where, "info"))
    return pvis_raw
