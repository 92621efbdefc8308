"""JSON output: the interface's schema_version 1 report, rendered from the report records.

A batch prints about a quarter of a million numbers (segments, curves, findings, speed
samples): those of a profile are rounded in two passes (:func:`numbers.rounded_parts`) and
printed by orjson (stations, lengths and speeds to 3 decimals, grades and finding values to 4).
"""

from __future__ import annotations

from ..frozen import dataclass, replace
from collections.abc import Sequence

import orjson

from ..version import __version__
from ..model import GROUND_TOLERANCE_M, Finding, Ground, Issue, PlanElement, SpeedTrace
from ..numbers import rounded, rounded_parts
from ..report import FileReport, ProfileReport, RunReport
from . import ruleset_version


def encode(obj) -> bytes:
    """Compact UTF-8 JSON (orjson: dicts, lists, str, int, float, None; a non-finite float is null).

    Bytes, as they are written: a batch's entries go from the workers to the output without
    being decoded and encoded again."""
    return orjson.dumps(obj)


def issue_dict(i: Issue) -> dict:
    return {"code": i.code, "severity": i.severity, "message": i.message, "location": i.location}


def trace_dict(t: SpeedTrace, vehicle: dict | None, station_m: list[float], speed_kmh: list[float]) -> dict:
    """A simulation, its samples rounded already (:func:`profile_dict`)."""
    return {"vehicle": vehicle, "direction": t.direction, "entry_speed_kmh": t.entry_speed_kmh,
            "min_speed_kmh": round(t.min_speed_kmh, 3), "max_drop_kmh": round(t.max_drop_kmh, 3),
            "stalled_at_m": None if t.stalled_at_m is None else round(t.stalled_at_m, 3),
            "energy_kwh": None if t.energy_kwh is None else round(t.energy_kwh, 3),
            "station_m": station_m, "speed_kmh": speed_kmh}


def _rows(values: list, width: int):
    """``values`` in rows of ``width`` (as they were put in)."""
    return zip(*[iter(values)] * width)


def finding_dict(f: Finding, start_m: float, end_m: float, value: float, limit: float, k) -> dict:
    """A finding, its numbers rounded already (:func:`profile_dict`)."""
    d = {"code": f.code, "severity": f.severity, "start_m": start_m, "end_m": end_m,
         "value": value, "limit": limit, "unit": f.unit, "clause": f.clause, "message": f.message}
    if f.direction:
        d["direction"] = f.direction
    d["start_display"] = k(f.start_m)
    d["end_display"] = k(f.end_m)
    if f.uncertainty is not None:
        # four decimals, or two significant digits where that shows nothing (±0.000008 %)
        u = f.uncertainty
        d["uncertainty"] = round(u, 4) if u == 0 or abs(u) >= 1e-3 else float(f"{u:.2g}")
    if f.simulated is not None:
        d["simulated"] = simulated_dict(f.simulated)
    if f.sight_line is not None:
        d["sight_line"] = {"eye_m": round(f.sight_line[0], 3), "object_m": round(f.sight_line[1], 3)}
    if f.plan_m is not None:
        d["plan_m"] = [round(f.plan_m[0], 3), round(f.plan_m[1], 3)]
    return d


def plan_dict(e: PlanElement, k) -> dict:
    """One plan element: arcs with their signed radius (+ left), spirals with their end radii
    (null: infinite), stations to 3 decimals."""
    d: dict = {"kind": e.kind, "start_m": round(e.start_m, 3), "end_m": round(e.end_m, 3),
               "start_display": k(e.start_m), "end_display": k(e.end_m)}
    if e.kind == "arc":
        d["radius_m"] = None if e.radius_m is None else round(e.radius_m, 3)
    elif e.kind == "spiral":
        d["start_radius_m"] = None if e.start_radius_m is None else round(e.start_radius_m, 3)
        d["end_radius_m"] = None if e.end_radius_m is None else round(e.end_radius_m, 3)
    return d


def sight_dict(run) -> dict:
    """A profile's sight record of one kind and direction (``sight.Run``): the eye stations and
    the available distance there (a value at ``cap_m``: at least that much), metres to 3 decimals."""
    required = round(run.required_m, 3)
    return {"direction": run.direction, "kind": run.kind, "station_m": [round(s, 3) for s in run.station_m],
            "available_m": [round(d, 3) for d in run.available_m], "required_m": [required] * len(run.station_m),
            "cap_m": round(run.cap_m, 3), "eye_height_m": run.eye_m, "object_height_m": run.object_m}


def simulated_dict(s: dict) -> dict:
    """The interface's optional ``simulated`` block of a finding, speeds to 3 decimals."""
    return {"vehicle": s["vehicle"], "direction": s["direction"], "min_speed_kmh": round(s["min_speed_kmh"], 3),
            "loss_kmh": round(s["loss_kmh"], 3), "agrees": bool(s["agrees"])}


def _to_3_decimals(p: ProfileReport, segments, curves) -> list[list[float]]:
    """The first pass: the stations, lengths, elevations and radii of the segments and curves
    (five a row), the findings' stations (two a row), then each trace's stations and speeds."""
    return rounded_parts(
        [[v for s in segments for v in (s.start_m, s.end_m, s.length_m, s.start_elevation_m, s.end_elevation_m)],
         [v for c in curves for v in (c.pvi_m, c.start_m, c.end_m, c.length_m, c.radius_m)],
         [v for f in p.findings for v in (f.start_m, f.end_m)],
         *(list(part) for t in (*p.traces, *p.truck_traces)
           for part in (t.station_m, t.speed_kmh))], 3)


def _to_4_decimals(p: ProfileReport, segments) -> list[list[float]]:
    """The second pass: the segments' grades [%] and the findings' values and limits (two a row)."""
    return rounded_parts([[100 * s.grade for s in segments], [v for f in p.findings for v in (f.value, f.limit)]], 4)


def _curve_dicts(g, curves, curve3: list[float]) -> list[dict]:
    """The interface's ``curves``: each as drawn, its numbers rounded already (``curve3``); where
    the grade line shortens it (overlapping curves), ``shortened_length_m`` the length it has
    there (the one the simulation drives; VC-OVERLAP is the error)."""
    out = [{"pvi_m": pvi, "start_m": a, "end_m": b, "length_m": length, "radius_m": radius, "kind": c.kind,
            "type": c.curve_type} for c, (pvi, a, b, length, radius) in zip(curves, _rows(curve3, 5))]
    shortened = g.shortened_curves() if g else {}
    for d, c in zip(out, curves):
        built = shortened.get(round(c.pvi_m, 6))
        if built is not None:
            d["shortened_length_m"] = rounded([built.length_m], 3)[0]
    return out


def ground_dict(g: Ground) -> dict:
    """The interface's ``ground`` block: the ground line's points to 1 cm (:meth:`Ground.simplified`),
    stations and elevations to 3 decimals, and where the file has it."""
    xs, zs = g.simplified(GROUND_TOLERANCE_M)
    station_m, elevation_m = rounded_parts([xs, zs], 3)
    return {"source": g.source, "tolerance_m": GROUND_TOLERANCE_M, "points": len(g.station_m),
            "station_m": station_m, "elevation_m": elevation_m}


def profile_dict(p: ProfileReport) -> dict:
    g = p.geometry
    # the curves as drawn (what VC-R and VC-L judge); a shortened one also says its shortened length
    segments, curves = (g.segments, g.curves_as_drawn) if g else ((), ())
    k = p.stationing.show
    # Every number of the profile rounded in two passes: to 3 decimals (stations, lengths,
    # elevations, radii, speeds) and to 4 (grades, finding values).
    seg3, curve3, find3, *samples = _to_3_decimals(p, segments, curves)
    grades, find4 = _to_4_decimals(p, segments)
    d: dict = {
        "alignment": p.alignment, "profile": p.profile, "design_speed_kmh": p.design_speed_kmh,
        "speed_source": p.speed_source, "status": p.status, "error": p.error,
        "issues": [issue_dict(i) for i in p.issues],
        "segments": [{"start_m": a, "end_m": b, "start_display": k(s.start_m), "end_display": k(s.end_m),
                      "grade_percent": gp, "length_m": length, "start_elevation_m": za, "end_elevation_m": zb}
                     for s, (a, b, length, za, zb), gp in zip(segments, _rows(seg3, 5), grades)],
        "curves": _curve_dicts(g, curves, curve3),
        "findings": [finding_dict(f, a, b, value, limit, k)
                     for f, (a, b), (value, limit) in zip(p.findings, _rows(find3, 2), _rows(find4, 2))],
        "max_passing_speed_kmh": p.max_passing_speed_kmh,
        "longest_steep_m": None if p.longest_steep_m is None else round(p.longest_steep_m, 3),
        # the design truck's runs (--truck) after the vehicle's, each with its own vehicle block
        "simulations": [trace_dict(t, vehicle, *pair) for t, vehicle, pair
                        in zip((*p.traces, *p.truck_traces),
                               (*(p.vehicle,) * len(p.traces), *(p.truck,) * len(p.truck_traces)),
                               _rows(samples, 2))],
        "sight": [sight_dict(r) for r in p.sight],
    }
    if p.horizontal:  # only where the file has a plan: other files' entries stay as they were
        d["horizontal"] = [plan_dict(e, k) for e in p.horizontal]
    if p.ground is not None:  # only where the file has one: the others' JSON as it was
        d["ground"] = ground_dict(p.ground)
    return d


def file_dict(f: FileReport) -> dict:
    d: dict = {"path": f.path, "status": f.status, "error": f.error, "ruleset": f.ruleset,
         "issues": [issue_dict(i) for i in f.issues],
         "profiles": [profile_dict(p) for p in f.profiles]}
    if f.manifest_line:  # a manifest's row: its line (only there: other entries stay as they were)
        d["manifest_line"] = f.manifest_line
    return d


def file_entry(f: FileReport) -> bytes:
    """One file's entry of the report's ``files`` array, encoded (a batch worker makes these)."""
    return encode(file_dict(f))


@dataclass(frozen=True)
class EntryRenderer:
    """The JSON writer's per-file render step (:class:`alignment_check.render.FileRenderer`):
    each file's entry encoded in the batch worker that checked it, the entries put in
    ``RunReport.file_json`` in the parent (:func:`render` writes them as they are)."""

    findings_rendered: bool = True  # the entries hold the findings

    def render_file(self, report: FileReport, index: int, ruleset: object) -> bytes:
        return file_entry(report)

    def assemble(self, report: RunReport, rendered: Sequence[object | None]) -> RunReport:
        entries = tuple(t if isinstance(t, bytes) else file_entry(f) for t, f in zip(rendered, report.files))
        return replace(report, file_json=entries)


def header_dict(report: RunReport) -> dict:
    """The report without its files and summary (schema_version, tool, ruleset)."""
    rs = report.ruleset
    return {
        "schema_version": 1,
        "tool": {"name": "aligncheck", "version": __version__},
        # A bundled ruleset's path as rulesets/NAME.toml, not where the package is installed.
        "ruleset": {"name": rs.name, "version": ruleset_version(rs), "bundled": rs.bundled, "sha256": rs.sha256,
                    "title": rs.title, "source": rs.source, "path": rs.shown_path,
                    "policy": {"between_rows": rs.between_rows, "beyond_last_row": rs.beyond_last_row,
                               "limit_tolerance_fraction": rs.tolerance},
                    "notes": list(rs.notes)} if rs else None,
    }


def render(report: RunReport) -> bytes:
    """The schema_version 1 report (UTF-8); file entries the batch workers encoded are used as
    they are."""
    entries = report.file_json if report.file_json is not None else [file_entry(f) for f in report.files]
    head = encode(header_dict(report))
    # The disagreements the text and the workbook count, and the rulesets used (by name, how
    # many files each checked: a manifest row may name its own).
    extra = {"without_alignment": n} if (n := report.without_alignment()) else {}
    summary = encode({**report.summary(), "skipped": report.skipped, "disagreements": report.disagreements(),
                      "rulesets": report.rulesets_used(), **extra})
    return b"".join((head[:-1], b',"files":[', b",".join(entries), b'],"summary":', summary, b"}"))
