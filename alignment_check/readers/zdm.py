"""纬地 HintCAD ``.zdm`` vertical-alignment data (纵断面数据).

Layout: first line ``HINTCAD<version>_ZDM_SHUJU``, second line the PVI count, then one row per
PVI: station, elevation, vertical-curve radius (0 = no curve) and trailing columns that are
not used here. Separators are spaces, tabs or commas.
"""

from __future__ import annotations

import io
import math
import os
import re

from ..model import PVI, Precision, Profile, ReadResult, Stationing, written_step
from ..words import both, failure, issue
from .cleanup import clean_pvis
from .csvcells import radius_signs
from .textfile import decode_text, read_table_bytes
from .units import parse_number, units_not_applied
from .options import ZdmOptions

# More PVIs than any .zdm holds (a 256 MB file of the shortest rows has fewer).
MAX_PVIS = 100_000_000
_MAGIC = re.compile(r"^HINTCAD[\w.]*_ZDM_SHUJU$", re.IGNORECASE)


def read(path: str, options: ZdmOptions | None = None) -> ReadResult:
    """Read the one profile of a 纬地 .zdm file (in metres: ``--units`` other than ``m`` is said
    not to apply)."""
    path = str(path)
    data = read_table_bytes(path)
    text, issues = decode_text(data, path)
    issues = [*issues, *units_not_applied((options or ZdmOptions()).units, 1.0, both("arg.zdm-metres"))]
    # Lines one at a time (a list of them would hold one object per line: 256 MB of blank
    # lines would be gigabytes), and no more than the columns used split off a line.
    lines = io.StringIO(text, newline=None)  # universal newlines: \r alone ends a line too (old Mac)
    count = _header(lines, path)
    pvis, precision, signed = _pvi_rows(lines, path)
    radius_signs(signed, issues)  # what a radius's sign marked, said (the PVIs hold magnitudes)
    if len(pvis) < count:  # rows missing: a truncated file, not a shorter road
        raise failure(path, "file.zdm-fewer", count, len(pvis), location="line 2")
    if len(pvis) > count:  # every row is read; the count is the file's slip
        issues.append(issue("ZDM-COUNT", "zdm-count", count, len(pvis), location="line 2", severity="warning"))
    pvis, more = clean_pvis(pvis, path, "zdm", Stationing())  # 纬地 files: metres, K notation
    issues.extend(more)
    name = os.path.splitext(os.path.basename(path))[0]
    return ReadResult((Profile(source=path, alignment=name, name="design", pvis=tuple(pvis), precision=precision),),
                      tuple(issues))


def _header(lines: io.StringIO, path: str) -> int:
    """The PVI count the first two lines announce (the first names the format)."""
    first = lines.readline()
    if not first or not _MAGIC.match(first[:200].strip()):
        raise failure(path, "file.zdm-head", location="line 1")
    return _count(lines.readline(), path)


def _count(line: str, path: str) -> int:
    """Line 2: the PVI count, a whole number from 0 to MAX_PVIS."""
    count_text = line[:200].replace(",", " ").split()
    if not count_text:
        raise failure(path, "file.zdm-no-count", location="line 2")
    count = parse_number(count_text[0], path, "line 2")
    if count != int(count) or not 0 <= count <= MAX_PVIS:
        raise failure(path, "file.zdm-count", repr(count_text[0][:20]), MAX_PVIS, location="line 2")
    return int(count)


def _pvi_rows(lines: io.StringIO, path: str) -> tuple[list[PVI], Precision, list]:
    """One PVI per row from line 3 on (blank lines skipped); radius 0 is no curve. With them, how
    finely the file writes stations, elevations and radii (the finest last decimal of each)."""
    stationing = Stationing()  # 纬地 writes metres (K notation where it writes K)
    pvis = []
    signed = []  # (station, elevation, 0, signed radius or None, line): radius_signs' rows
    steps = [math.inf, math.inf, math.inf]
    new = tuple.__new__  # every PVI field in its order: no keyword matching (a row each)
    for n, line in enumerate(lines, start=3):
        parts = line.replace(",", " ").split(None, 3)
        if not parts:
            continue
        if len(parts) < 3:
            raise failure(path, "file.zdm-row", location=f"line {n}")
        try:
            sta = stationing.parse(parts[0])
        except ValueError:
            raise failure(path, "file.not-a-station", repr(parts[0][:30]), location=f"line {n}") from None
        z, r_signed = _number(parts[1], path, n, 2), _number(parts[2], path, n, 3)
        r = abs(r_signed)
        location = f"line {n}"
        signed.append((sta, z, 0.0, r_signed or None, n))
        pvis.append(new(PVI, (sta, z, 0.0, 0.0, r if r > 0 else None, "circular" if r > 0 else None, location)))
        for k in range(3):  # the finest step of each column so far
            step = written_step(parts[k])
            if step < steps[k]:
                steps[k] = step
    sta_m, z_m, r_m = (v if math.isfinite(v) else None for v in steps)
    return pvis, Precision(sta_m, z_m, None, r_m), signed


def _number(text: str, path: str, n: int, column: int) -> float:
    """A row's number (:func:`units.parse_number`, the place worded only for an error: the
    cell is split off already, so ``float`` reads it as ``parse_number`` does)."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if math.isfinite(value):
        return value
    return parse_number(text, path, f"line {n}, column {column}")  # raises, naming the place
