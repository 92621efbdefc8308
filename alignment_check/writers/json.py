"""JSON output: the interface's schema_version 1 report, rendered from the report records.

A batch has tens of thousands of segments, curves and findings and hundreds of thousands of
speed samples. Each such array is formatted with one ``%`` operation over a template
(:func:`_records`, :class:`Samples`) instead of one dict and one ``round`` per value; the
numbers come out with the decimals the interface gives them (stations and lengths 3, grades
and finding values 4), which parse to the same floats ``round`` would give.
"""

from __future__ import annotations

import math
from functools import lru_cache
from itertools import chain, groupby
from typing import NamedTuple

import orjson

from .. import __version__
from ..model import Finding, Issue, SpeedTrace
from ..report import FileReport, ProfileReport, Report


class Samples(NamedTuple):
    """A long run of numbers printed with ``decimals`` decimals, in one go."""

    values: tuple[float, ...]
    decimals: int = 3


def _default(obj):
    if isinstance(obj, Samples):
        values = obj.values
        if not all(map(math.isfinite, values)):  # never from the simulator: null, as orjson writes
            return [round(x, obj.decimals) if math.isfinite(x) else None for x in values]
        return orjson.Fragment("[" + ",".join([f"%.{obj.decimals}f"] * len(values)) % tuple(values) + "]")
    raise TypeError(f"not JSON-serialisable: {type(obj).__name__}")


def encode(obj) -> bytes:
    """Compact UTF-8 JSON (orjson: dicts, lists, str, int, float, None; a non-finite float is null).

    Bytes, as they are written: a batch's entries go from the workers to the output without
    being decoded and encoded again."""
    return orjson.dumps(obj, default=_default)


@lru_cache(maxsize=256)
def _string(text: str) -> str:
    """A JSON string literal (codes, severities, units, clauses, stations: few distinct ones)."""
    return orjson.dumps(text).decode("utf-8")


@lru_cache(maxsize=None)
def _template(fields: tuple[tuple[str, int | None], ...]) -> tuple[str, str, tuple[int, ...]]:
    """For ``fields`` (key, decimals; None: the value is a JSON literal already): the object's
    template, the same with every value as ``%s``, and the positions of the numbers."""
    head = "{" + ",".join(f'"{key}":%s' for key, _ in fields) + "}"
    fast = "{" + ",".join(f'"{key}":' + ("%s" if d is None else f"%.{d}f") for key, d in fields) + "}"
    return fast, head, tuple(i for i, (_, d) in enumerate(fields) if d is not None)


def _objects(fields: tuple[tuple[str, int | None], ...], rows: list[tuple]) -> str:
    """JSON objects, one per row, comma-separated; keys and decimals as ``fields`` says."""
    fast, plain, numbers = _template(fields)
    columns = list(zip(*rows))
    if not all(all(map(math.isfinite, columns[i])) for i in numbers):
        # A non-finite number (not from the geometry or the rules as they are): null, as for
        # any other float, each value formatted on its own.
        decimals = [d for _, d in fields]
        rows = [tuple(v if d is None else (f"%.{d}f" % v if math.isfinite(v) else "null")
                      for v, d in zip(r, decimals)) for r in rows]
        fast = plain
    return ",".join([fast] * len(rows)) % tuple(chain.from_iterable(rows))


def _records(fields: tuple[tuple[str, int | None], ...], rows: list[tuple]) -> orjson.Fragment:
    """A JSON array of objects (:func:`_objects`)."""
    return orjson.Fragment("[" + _objects(fields, rows) + "]" if rows else b"[]")


_SEGMENT = (("start_m", 3), ("end_m", 3), ("start_display", None), ("end_display", None), ("grade_percent", 4),
            ("length_m", 3), ("start_elevation_m", 3), ("end_elevation_m", 3))
_CURVE = (("pvi_m", 3), ("start_m", 3), ("end_m", 3), ("length_m", 3), ("radius_m", 3), ("kind", None),
          ("type", None))
_FINDING = (("code", None), ("severity", None), ("start_m", 3), ("end_m", 3), ("value", 4), ("limit", 4),
            ("unit", None), ("clause", None), ("message", None))
_FINDING_DIRECTION = _FINDING + (("direction", None),)
_DISPLAY = (("start_display", None), ("end_display", None))


def issue_dict(i: Issue) -> dict:
    return {"code": i.code, "severity": i.severity, "message": i.message, "location": i.location}


def _round(x: float | None, decimals: int = 3) -> float | None:
    return None if x is None else round(x, decimals)


def trace_dict(t: SpeedTrace, vehicle: dict | None) -> dict:
    return {"vehicle": vehicle, "direction": t.direction, "entry_speed_kmh": t.entry_speed_kmh,
            "min_speed_kmh": round(t.min_speed_kmh, 3), "max_drop_kmh": round(t.max_drop_kmh, 3),
            "stalled_at_m": _round(t.stalled_at_m), "station_m": Samples(tuple(t.station_m)),
            "speed_kmh": Samples(tuple(t.speed_kmh))}


def _findings(findings: tuple[Finding, ...], k) -> orjson.Fragment:
    q = _string
    rows = [(q(f.code), q(f.severity), f.start_m, f.end_m, f.value, f.limit, q(f.unit), q(f.clause),
             orjson.dumps(f.message).decode("utf-8"))
            + ((q(f.direction),) if f.direction else ()) + (q(k(f.start_m)), q(k(f.end_m))) for f in findings]
    # Simulation findings name a direction, the others do not: each run of rows its template.
    runs, i = [], 0
    for directed, run in groupby(findings, key=lambda f: bool(f.direction)):
        n = len(list(run))
        runs.append(_objects((_FINDING_DIRECTION if directed else _FINDING) + _DISPLAY, rows[i:i + n]))
        i += n
    return orjson.Fragment("[" + ",".join(runs) + "]")


def profile_dict(p: ProfileReport) -> dict:
    g = p.geometry
    shown: dict[float, str] = {}  # a segment's end is the next one's start: format each once

    def k(station_m: float) -> str:
        text = shown.get(station_m)
        if text is None:
            text = shown[station_m] = p.display(station_m)
        return text

    segments = g.segments if g else ()
    curves = g.curves if g else ()
    return {
        "alignment": p.alignment, "profile": p.profile, "design_speed_kmh": p.design_speed_kmh,
        "speed_source": p.speed_source, "status": p.status, "error": p.error,
        "issues": [issue_dict(i) for i in p.issues],
        # The displays are K notation (digits, K, +, -): JSON strings as they are.
        "segments": _records(_SEGMENT, [(s.start_m, s.end_m, f'"{k(s.start_m)}"', f'"{k(s.end_m)}"', 100 * s.grade,
                                         s.length_m, s.start_elevation_m, s.end_elevation_m) for s in segments]),
        "curves": _records(_CURVE, [(c.pvi_m, c.start_m, c.end_m, c.length_m, c.radius_m, _string(c.kind),
                                     _string(c.curve_type)) for c in curves]),
        "findings": _findings(p.findings, k),
        "max_passing_speed_kmh": p.max_passing_speed_kmh,
        "longest_steep_m": _round(p.longest_steep_m),
        "simulations": [trace_dict(t, p.vehicle) for t in p.traces],
    }


def file_dict(f: FileReport) -> dict:
    return {"path": f.path, "status": f.status, "error": f.error, "issues": [issue_dict(i) for i in f.issues],
            "profiles": [profile_dict(p) for p in f.profiles]}


def file_entry(f: FileReport) -> bytes:
    """One file's entry of the report's ``files`` array, encoded (a batch worker makes these)."""
    return encode(file_dict(f))


def header_dict(report: Report) -> dict:
    """The report without its files and summary (schema_version, tool, ruleset)."""
    rs = report.ruleset
    return {
        "schema_version": 1,
        "tool": {"name": "aligncheck", "version": __version__},
        "ruleset": {"name": rs.name, "title": rs.title, "source": rs.source, "path": rs.path,
                    "policy": {"between_rows": rs.between_rows},
                    "notes": list(rs.notes)} if rs else None,
    }


def render(report: Report) -> bytes:
    """The schema_version 1 report (UTF-8); file entries the batch workers encoded are used as
    they are."""
    entries = report.file_json if report.file_json is not None else [file_entry(f) for f in report.files]
    head = encode(header_dict(report))
    summary = encode({**report.summary(), "skipped": report.skipped})
    return b"".join((head[:-1], b',"files":[', b",".join(entries), b'],"summary":', summary, b"}"))
