"""纬地 HintCAD ``.zdm`` vertical-alignment data (纵断面数据).

Layout: first line ``HINTCAD<version>_ZDM_SHUJU``, second line the PVI count, then one row per
PVI: station, elevation, vertical-curve radius (0 = no curve) and trailing columns that are
not used here. Separators are spaces, tabs or commas.
"""

from __future__ import annotations

import os
import re

from ..errors import InputError
from ..model import PVI, Issue, Profile, ReadResult
from ..stations import parse_station
from ._common import clean_pvis, decode_text, parse_number, read_table_bytes

_MAGIC = re.compile(r"^HINTCAD[\w.]*_ZDM_SHUJU$", re.IGNORECASE)


def read(path: str, **options) -> ReadResult:
    path = str(path)
    data = read_table_bytes(path)
    text, issues = decode_text(data, path)
    lines = text.splitlines()
    if not lines or not _MAGIC.match(lines[0].strip()):
        raise InputError(path, "first line is not HINTCAD<version>_ZDM_SHUJU", "line 1")
    if len(lines) < 2:
        raise InputError(path, "missing the PVI count", "line 2")
    count_text = lines[1].replace(",", " ").split()
    if not count_text:
        raise InputError(path, "missing the PVI count", "line 2")
    count = int(parse_number(count_text[0], path, "line 2"))
    pvis = []
    for n, line in enumerate(lines[2:], start=3):
        parts = line.replace(",", " ").split()
        if not parts:
            continue
        if len(parts) < 3:
            raise InputError(path, "expected station, elevation, radius", f"line {n}")
        try:
            sta = parse_station(parts[0])
        except ValueError:
            raise InputError(path, f"station {parts[0][:30]!r} is not a station", f"line {n}") from None
        z = parse_number(parts[1], path, f"line {n}, column 2")
        r = abs(parse_number(parts[2], path, f"line {n}, column 3"))
        pvis.append(PVI(sta, z, 0.0, 0.0, r if r > 0 else None, "circular" if r > 0 else None, f"line {n}"))
    if len(pvis) != count:
        issues.append(Issue("ZDM-COUNT", f"line 2 announces {count} PVIs, the file has {len(pvis)}", "line 2"))
    pvis, more = clean_pvis(pvis, path, "zdm")
    issues.extend(more)
    name = os.path.splitext(os.path.basename(path))[0]
    return ReadResult((Profile(source=path, alignment=name, name="design", pvis=tuple(pvis)),), tuple(issues))
