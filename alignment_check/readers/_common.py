"""Helpers shared by the readers: length units, numbers, text decoding, PVI clean-up."""

from __future__ import annotations

import math

from ..errors import InputError
from ..model import PVI, Issue

# Length units to metres. Exact by definition: international foot 0.3048 m, US survey foot
# 1200/3937 m (US Metric Law of 1866), inch 0.0254 m, mile 1609.344 m.
UNIT_TO_M = {
    "millimeter": 0.001,
    "millimetre": 0.001,
    "mm": 0.001,
    "centimeter": 0.01,
    "centimetre": 0.01,
    "cm": 0.01,
    "meter": 1.0,
    "metre": 1.0,
    "m": 1.0,
    "kilometer": 1000.0,
    "kilometre": 1000.0,
    "km": 1000.0,
    "foot": 0.3048,
    "feet": 0.3048,
    "ft": 0.3048,
    "ussurveyfoot": 1200.0 / 3937.0,
    "usft": 1200.0 / 3937.0,
    "inch": 0.0254,
    "in": 0.0254,
    "mile": 1609.344,
}

# Beyond these an elevation is not on this planet's roads (Dead Sea shore to above Everest);
# flagged, not refused: datum-shifted drawings exist.
ELEVATION_RANGE_M = (-500.0, 9000.0)
# A PVI table or .zdm file is kilobytes (20 000 survey points are 0.4 MB); beyond this a file
# is not a profile table, and reading it whole would only exhaust memory.
MAX_TABLE_BYTES = 256 * 1024 * 1024

# No road profile is longer than this; beyond it the units or the columns are wrong (and a
# simulation over it would never end).
MAX_PROFILE_LENGTH_M = 2_000_000.0


def unit_factor(name: str, path: str, location: str) -> float:
    key = name.strip().replace(" ", "").replace("_", "").lower()
    if key not in UNIT_TO_M:
        raise InputError(path, f"unknown length unit {name!r} (known: millimeter, centimeter, "
                         "meter, kilometer, foot, USSurveyFoot, inch, mile)", location)
    return UNIT_TO_M[key]


def parse_number(text: str, path: str, location: str) -> float:
    """A finite float from text such as ``0.``, ``\\n 12.5``; InputError naming the place otherwise."""
    s = text.strip()
    try:
        value = float(s)
    except ValueError:
        raise InputError(path, f"{s[:40]!r} is not a number", location) from None
    if not math.isfinite(value):
        raise InputError(path, f"{s[:40]!r} is not a finite number", location)
    return value


def read_table_bytes(path: str) -> bytes:
    """The bytes of a text table, refusing files too large to be one."""
    import os

    try:
        size = os.path.getsize(path)
        if size > MAX_TABLE_BYTES:
            raise InputError(path, f"{size / 2**20:.0f} MB: larger than any profile table "
                             f"(limit {MAX_TABLE_BYTES // 2**20} MB)")
        with open(path, "rb") as fh:
            return fh.read()
    except OSError as exc:
        raise InputError(path, f"cannot read: {exc.strerror or exc}") from None


def decode_text(data: bytes, path: str) -> tuple[str, list[Issue]]:
    """Decode a text file: UTF-8 (with or without BOM), then GB18030 (a superset of GBK)."""
    issues: list[Issue] = []
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    if b"\x00" in data[:4096]:
        raise InputError(path, "binary data (NUL bytes): not a text table")
    head = data[:200].lstrip().lower()
    if head.startswith(b"<?xml") or head.startswith(b"<landxml"):
        raise InputError(path, "this is XML (LandXML?), not a text table: give it the .xml suffix")
    if head.startswith(b"0\r\nsection") or head.startswith(b"0\nsection"):
        raise InputError(path, "this is a DXF drawing, not a text table: give it the .dxf suffix")
    try:
        return data.decode("utf-8"), issues
    except UnicodeDecodeError:
        pass
    try:
        text = data.decode("gb18030")
    except UnicodeDecodeError as exc:
        raise InputError(path, f"neither UTF-8 nor GBK/GB18030 text (bad byte at offset {exc.start})") from None
    issues.append(Issue("ENCODING", "not UTF-8; read as GBK/GB18030", "", "info"))
    return text, issues


def clean_pvis(pvis: list[PVI], path: str, where: str) -> tuple[list[PVI], list[Issue]]:
    """Check station order, merge duplicate PVIs, flag absurd values.

    Stations must increase: a decrease is an error naming both places (never sorted silently).
    A repeated station with the same elevation (within 1 mm) is merged, keeping the curve of
    either; with a different elevation it is an error (a vertical step cannot be driven).
    """
    issues: list[Issue] = []
    out: list[PVI] = []
    xs, zs = [p[0] for p in pvis], [p[1] for p in pvis]
    clean = bool(xs) and ELEVATION_RANGE_M[0] <= min(zs) and max(zs) <= ELEVATION_RANGE_M[1] and \
        all(b - a > 1e-3 for a, b in zip(xs, xs[1:]))
    if clean:
        pvis, out = [], list(pvis)  # in range and strictly increasing: nothing for the loop to do
    for p in pvis:
        if not (ELEVATION_RANGE_M[0] <= p.elevation_m <= ELEVATION_RANGE_M[1]):
            issues.append(Issue("ELEVATION-RANGE", f"elevation {p.elevation_m:.3f} m is outside "
                                f"{ELEVATION_RANGE_M[0]:g}..{ELEVATION_RANGE_M[1]:g} m", p.location))
        if out:
            prev = out[-1]
            if p.station_m < prev.station_m - 1e-6:
                raise InputError(path, f"station {p.station_m:.3f} m comes after {prev.station_m:.3f} m "
                                 f"({prev.location}): stations must increase", p.location or where)
            if abs(p.station_m - prev.station_m) <= 1e-3:
                if abs(p.elevation_m - prev.elevation_m) <= 1e-3:
                    keep = prev if prev.curve_length_m or prev.radius_m else p
                    out[-1] = keep
                    issues.append(Issue("PVI-DUPLICATE", f"duplicate PVI at station {p.station_m:.3f} m "
                                        "merged", p.location))
                    continue
                raise InputError(path, f"two PVIs at station {p.station_m:.3f} m with elevations "
                                 f"{prev.elevation_m:.3f} and {p.elevation_m:.3f} m", p.location or where)
        out.append(p)
    if len(out) < 2:
        raise InputError(path, f"{len(out)} distinct point(s): a profile needs at least two", where)
    if abs(out[0].station_m) > MAX_PROFILE_LENGTH_M or out[-1].station_m - out[0].station_m > MAX_PROFILE_LENGTH_M:
        raise InputError(path, f"stations {out[0].station_m:.6g} to {out[-1].station_m:.6g} m: longer than any road "
                         f"({MAX_PROFILE_LENGTH_M / 1000:.0f} km); check the units and columns", where)
    if not clean:  # the loop merged or dropped points
        xs, zs = [p[0] for p in out], [p[1] for p in out]
    steep = [k for k in range(len(out) - 1) if abs(zs[k + 1] - zs[k]) > xs[k + 1] - xs[k]]
    for a, b in ((out[k], out[k + 1]) for k in steep):
        g = (b.elevation_m - a.elevation_m) / (b.station_m - a.station_m)
        if abs(g) > 1.0:
            issues.append(Issue("GRADE-ABSURD", f"grade {100 * g:.1f} % between {a.station_m:.3f} and "
                                f"{b.station_m:.3f} m is steeper than 100 %: check units and columns",
                                b.location, "warning"))
    return out, issues


#: A table or drawn line whose points are closer than this (median) and carry no curves is a
#: dense sampling of the grade line, not a list of PVIs.
DENSE_SPACING_M = 25.0


def looks_dense(pvis) -> bool:
    """True for sampled points (fitted into tangents and curves), False for a PVI list."""
    if len(pvis) <= 3 or any(p.length_in_m or p.length_out_m or p.radius_m for p in pvis):
        return False
    spans = sorted(b.station_m - a.station_m for a, b in zip(pvis, pvis[1:]))
    return spans[len(spans) // 2] < DENSE_SPACING_M
