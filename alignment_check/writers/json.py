"""JSON output: the interface's schema_version 1 report, rendered from the report records.

A batch prints about a million numbers (segments, curves, findings, speed samples): each array
of them is rounded in one numpy operation (:func:`numbers.rounded`) and printed by orjson, instead
of one ``round`` per number (stations, lengths and speeds to 3 decimals, grades and finding values
to 4).
"""

from __future__ import annotations

import orjson

from .. import __version__
from ..model import Finding, GradeSegment, Issue, SpeedTrace, VerticalCurve
from ..numbers import rounded
from ..report import FileReport, ProfileReport, Report


def encode(obj) -> bytes:
    """Compact UTF-8 JSON (orjson: dicts, lists, str, int, float, None; a non-finite float is null).

    Bytes, as they are written: a batch's entries go from the workers to the output without
    being decoded and encoded again."""
    return orjson.dumps(obj)


def issue_dict(i: Issue) -> dict:
    return {"code": i.code, "severity": i.severity, "message": i.message, "location": i.location}


def trace_dict(t: SpeedTrace, vehicle: dict | None) -> dict:
    return {"vehicle": vehicle, "direction": t.direction, "entry_speed_kmh": t.entry_speed_kmh,
            "min_speed_kmh": round(t.min_speed_kmh, 3), "max_drop_kmh": round(t.max_drop_kmh, 3),
            "stalled_at_m": None if t.stalled_at_m is None else round(t.stalled_at_m, 3),
            "station_m": rounded(t.station_m, 3), "speed_kmh": rounded(t.speed_kmh, 3)}


def _segments(segments: tuple[GradeSegment, ...], k) -> list[dict]:
    if not segments:
        return []
    m = rounded([(s.start_m, s.end_m, s.length_m, s.start_elevation_m, s.end_elevation_m) for s in segments], 3)
    g = rounded([100 * s.grade for s in segments], 4)
    return [{"start_m": r[0], "end_m": r[1], "start_display": k(s.start_m), "end_display": k(s.end_m),
             "grade_percent": gp, "length_m": r[2], "start_elevation_m": r[3], "end_elevation_m": r[4]}
            for s, r, gp in zip(segments, m, g)]


def _curves(curves: tuple[VerticalCurve, ...]) -> list[dict]:
    if not curves:
        return []
    m = rounded([(c.pvi_m, c.start_m, c.end_m, c.length_m, c.radius_m) for c in curves], 3)
    return [{"pvi_m": r[0], "start_m": r[1], "end_m": r[2], "length_m": r[3], "radius_m": r[4], "kind": c.kind,
             "type": c.curve_type} for c, r in zip(curves, m)]


def finding_dict(f: Finding, stations: list[float], values: list[float], k) -> dict:
    """A finding with its stations and value/limit rounded already (:func:`_findings`)."""
    d = {"code": f.code, "severity": f.severity, "start_m": stations[0], "end_m": stations[1],
         "value": values[0], "limit": values[1], "unit": f.unit, "clause": f.clause, "message": f.message}
    if f.direction:
        d["direction"] = f.direction
    d["start_display"] = k(f.start_m)
    d["end_display"] = k(f.end_m)
    return d


def _findings(findings: tuple[Finding, ...], k) -> list[dict]:
    if not findings:
        return []
    stations = rounded([(f.start_m, f.end_m) for f in findings], 3)
    values = rounded([(f.value, f.limit) for f in findings], 4)
    return [finding_dict(f, s, v, k) for f, s, v in zip(findings, stations, values)]


def profile_dict(p: ProfileReport) -> dict:
    g = p.geometry
    segments = g.segments if g else ()
    shown: dict[float, str] = {}  # a segment's end is the next one's start: format each once

    def k(station_m: float) -> str:
        text = shown.get(station_m)
        if text is None:
            text = shown[station_m] = p.display(station_m)
        return text

    return {
        "alignment": p.alignment, "profile": p.profile, "design_speed_kmh": p.design_speed_kmh,
        "speed_source": p.speed_source, "status": p.status, "error": p.error,
        "issues": [issue_dict(i) for i in p.issues],
        "segments": _segments(segments, k),
        "curves": _curves(g.curves if g else ()),
        "findings": _findings(p.findings, k),
        "max_passing_speed_kmh": p.max_passing_speed_kmh,
        "longest_steep_m": None if p.longest_steep_m is None else round(p.longest_steep_m, 3),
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
