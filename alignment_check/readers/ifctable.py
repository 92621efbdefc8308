"""The IFC segment table: the vertical segments of an IFC 4.3 alignment as CSV.

IFC 4.3 tooling exports the ``IfcAlignmentVerticalSegment`` attributes as a table with the
header ``Entity, PredefinedType, Start Dist Along, Horizontal Length, Start Height, Start
Gradient, End Gradient, RadiusOfCurvature`` (column order free, spaces and case as they come,
a BOM and quoted numbers allowed). Reached through the CSV reader (``.csv``), which hands over
a table whose header names ``Start Dist Along`` and ``Start Gradient``.

* Gradients are ratios (0.043 = 4.3 %), as in IFC; distances along are the stations.
* ``CONSTANTGRADIENT`` (or ``LINE``) rows are tangents; ``PARABOLICARC`` rows are symmetric
  parabolas whose PVI is at the middle of the row; ``CIRCULARARC`` rows are circular arcs whose
  PVI is where the tangents of their ends meet, with L the row's horizontal length.
* The radius's sign: IFC exports differ (the 12d and geometrygym files of the shared corpus
  give positive radii for crests and sags alike), so the sign is not used: crest or sag
  follows from the start and end gradients, the radius's size is checked against L/|Δg| and a
  disagreement over 1 % is reported.
* Rows of other entities (horizontal segments, cant) are skipped, counted in an issue;
  vertical clothoids are refused (no vertical transition curve is checked here).
"""

from __future__ import annotations

import csv
import io
import math
import os
import re

from ..errors import InputError
from ..model import PVI, Issue, Profile, ReadResult
from ._common import UNIT_TO_M, clean_pvis, parse_number

_FIELDS = {"entity": "entity", "predefinedtype": "type", "startdistalong": "start", "horizontallength": "length",
           "startheight": "height", "startgradient": "g1", "endgradient": "g2", "radiusofcurvature": "radius"}
_REQUIRED = ("type", "start", "length", "height", "g1")
#: Elevation and station mismatches between a row's end and the next row's start closed
#: silently below this [m], reported above it.
JOIN_M = 0.001


def _key(cell: str) -> str:
    return re.sub(r"[\s_\"']", "", cell).lower()


def _first_line(text: str) -> str:
    for ln in text.splitlines()[:5]:
        if ln.strip():
            return ln
    return ""


def matches(text: str) -> bool:
    """True where the table's header is the IFC segment table's."""
    head = _key(_first_line(text[:4096]))
    return "startdistalong" in head and "startgradient" in head


def read_text(path: str, text: str, issues: list[Issue], units: str | None) -> ReadResult:
    factor = 1.0 if not units else UNIT_TO_M.get(units, 0.0)
    if not factor:
        raise InputError(path, f"--units must be m, ft or usft, not {units!r}")
    if units is None:
        issues.append(Issue("UNITS-ASSUMED", "IFC segment table read in metres (IFC's length unit is the "
                            "project's; use --units ft|usft otherwise)", "", "info"))
    delim = max((",", ";", "\t"), key=_first_line(text).count)
    rows = list(csv.reader(io.StringIO(text), delimiter=delim))
    lines = [(n + 1, r) for n, r in enumerate(rows) if any(c.strip() for c in r)]
    (header_line, header), body = lines[0], lines[1:]
    cols = {_FIELDS[_key(c)]: i for i, c in enumerate(header) if _key(c) in _FIELDS}
    missing = [name for name in _REQUIRED if name not in cols]
    if missing:
        raise InputError(path, f"IFC segment table without the column(s) {', '.join(missing)}", f"line {header_line}")
    segments = _vertical_rows(path, body, cols, factor, issues)
    if not segments:
        raise InputError(path, "no IfcAlignmentVerticalSegment row")
    issues.append(Issue("IFC-TABLE", f"read as an IFC segment table: {len(segments)} vertical segments; gradients "
                        "as ratios; radius signs not used (crest or sag from the gradients)", "", "info"))
    pvis = _pvis(path, segments, issues)
    pvis, more = clean_pvis(pvis, path, "table")
    issues.extend(more)
    name = os.path.splitext(os.path.basename(path))[0]
    return ReadResult((Profile(source=path, alignment=name, name="design", pvis=tuple(pvis)),), tuple(issues))


def _vertical_rows(path, body, cols, factor, issues) -> list:
    segments, skipped = [], 0
    for n, r in body:
        entity = _cell(r, cols.get("entity"))
        if entity and "vertical" not in entity.lower():
            skipped += 1
            continue
        segments.append(_segment(path, n, r, cols, factor))
    if skipped:
        issues.append(Issue("IFC-OTHER-ROWS", f"{skipped} row(s) of other entities (horizontal segments, cant) "
                            "skipped", "", "info"))
    return segments


def _cell(r, i) -> str:
    return r[i].strip().strip('"').strip() if i is not None and i < len(r) else ""


def _number(path, n, r, cols, field, required=True) -> float | None:
    text = _cell(r, cols.get(field))
    if not text or text == "$":
        if required:
            raise InputError(path, f"no {field} value", f"line {n}")
        return None
    m = re.fullmatch(r"[A-Za-z]+\((.*)\)", text)  # IFCPOSITIVELENGTHMEASURE(500.)
    return parse_number(m.group(1) if m else text, path, f"line {n}", field)


def _segment(path, n, r, cols, factor):
    kind = _cell(r, cols["type"]).strip(".").upper()
    if kind not in ("CONSTANTGRADIENT", "LINE", "PARABOLICARC", "CIRCULARARC"):
        raise InputError(path, f"vertical segment type {kind!r} is not supported (CONSTANTGRADIENT, "
                         "PARABOLICARC, CIRCULARARC)", f"line {n}")
    start = _number(path, n, r, cols, "start") * factor
    length = _number(path, n, r, cols, "length") * factor
    height = _number(path, n, r, cols, "height") * factor
    g1 = _number(path, n, r, cols, "g1")
    g2 = _number(path, n, r, cols, "g2", required=False)
    radius = _number(path, n, r, cols, "radius", required=False)
    if length <= 0:
        raise InputError(path, f"horizontal length {length:g} m: must be positive", f"line {n}")
    for name, g in (("start gradient", g1), ("end gradient", g2)):
        if g is not None and abs(g) > 1.0:
            raise InputError(path, f"{name} {g:g}: IFC gradients are ratios (0.05 = 5 %); above 1 it is "
                             "no road (a percentage?)", f"line {n}")
    if kind in ("CONSTANTGRADIENT", "LINE"):
        g2 = g1
    elif g2 is None:
        raise InputError(path, f"{kind} without an end gradient", f"line {n}")
    return kind, start, length, height, g1, g2, (abs(radius) * factor if radius else None), n


def _end_height(kind, length, height, g1, g2) -> float:
    if kind == "CIRCULARARC" and g1 != g2:
        # On a circle sin θ varies linearly along x: Δz = ∫tan θ dx = L·(cos θ1 − cos θ2)/(sin θ2 − sin θ1).
        t1, t2 = math.atan(g1), math.atan(g2)
        return height + length * (math.cos(t1) - math.cos(t2)) / (math.sin(t2) - math.sin(t1))
    return height + 0.5 * (g1 + g2) * length  # a tangent or a parabola: the mean gradient


def _pvis(path, segments, issues) -> list[PVI]:
    first = segments[0]
    pvis = [PVI(first[1], first[3], location=f"line {first[7]}")]
    end = None
    g_end = first[4]
    for kind, start, length, height, g1, g2, radius, n in segments:
        if end is not None:
            ds, dz = start - end[0], height - end[1]
            if abs(ds) > JOIN_M or abs(dz) > JOIN_M:
                issues.append(Issue("IFC-DISCONTINUITY", f"segment starts {ds:+.3f} m along and {dz:+.3f} m up "
                                    "from the end of the one before", f"line {n}", "warning"))
            if abs(g1 - g_end) > 1e-6:  # a grade break without a curve: a PVI at the joint
                pvis.append(PVI(start, height, location=f"line {n}"))
        g_end = g2
        z1 = _end_height(kind, length, height, g1, g2)
        end = (start + length, z1)
        if kind in ("CONSTANTGRADIENT", "LINE") or abs(g2 - g1) < 1e-12:
            continue
        if radius and abs(radius * abs(g2 - g1) - length) > 0.01 * length and kind == "PARABOLICARC":
            issues.append(Issue("IFC-RADIUS", f"radius {radius:.3f} m disagrees with L/|Δg| = "
                                f"{length / abs(g2 - g1):.3f} m; the length is used", f"line {n}", "warning"))
        # The PVI: where the tangents at the segment's ends meet (the middle for a parabola).
        s = (z1 - height + g1 * start - g2 * end[0]) / (g1 - g2)
        zp = height + g1 * (s - start)
        circ = kind == "CIRCULARARC"
        pvis.append(PVI(s, zp, s - start, end[0] - s, radius if circ else None,
                        "circular" if circ else ("parabolic" if abs(2 * s - start - end[0]) < 1e-6 else "unsymmetric"),
                        f"line {n}"))
    kind, start, length, height, g1, g2, _, n = segments[-1]
    pvis.append(PVI(start + length, _end_height(kind, length, height, g1, g2), location=f"line {n}"))
    return pvis
