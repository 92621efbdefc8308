"""The report model: what every writer renders (text, JSON, Excel) and the exit code."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import NamedTuple

from . import __version__
from .model import Finding, Geometry, Issue, SpeedTrace, StationEquation
from .stations import shown_k


@dataclass(frozen=True)
class ProfileReport:
    alignment: str
    profile: str
    design_speed_kmh: float | None
    speed_source: str                # "option", "file", "default" or "" when not checked
    issues: tuple[Issue, ...]
    geometry: Geometry | None
    findings: tuple[Finding, ...]
    traces: tuple[SpeedTrace, ...] = ()
    vehicle: dict | None = None
    max_passing_speed_kmh: float | None = None
    station_equations: tuple[StationEquation, ...] = ()
    error: str | None = None         # the profile could not be checked (e.g. speed not tabulated)
    longest_steep_m: float | None = None  # longest segment that has a slope-length limit (LSL)
    # Read off the geometry and the traces when the report is made, so that a report without
    # them (a batch worker's light report) still has what the Summary shows.
    segment_count: int | None = None
    steepest_percent: float | None = None  # steepest segment, either way [%]
    min_speed_kmh: float | None = None     # lowest simulated speed, either direction; None: not simulated

    def display(self, station_m: float) -> str:
        return shown_k(station_m, self.station_equations)

    @property
    def errors(self) -> int:
        return sum(f.severity == "error" for f in self.findings)

    @property
    def warnings(self) -> int:
        return sum(f.severity == "warning" for f in self.findings)

    @property
    def status(self) -> str:
        if self.error:
            return "failed"
        return "error" if self.errors else ("warning" if self.warnings else "pass")

    def light(self) -> "ProfileReport":
        """The report without its geometry and speed traces (everything else kept)."""
        return replace(self, geometry=None, traces=())


@dataclass(frozen=True)
class FileReport:
    path: str
    status: str                      # "ok" or "failed"
    error: str | None
    issues: tuple[Issue, ...] = ()
    profiles: tuple[ProfileReport, ...] = ()


@dataclass(frozen=True)
class Report:
    ruleset: object                  # ruleset.Ruleset
    files: tuple[FileReport, ...]
    skipped: int = 0
    notes: tuple[str, ...] = field(default_factory=tuple)
    #: each file's JSON entry, already encoded by the batch workers (None: encode here)
    file_json: tuple[str, ...] | None = None
    #: each file's workbook rows, already rendered by the batch workers (``excel.file_rows``)
    file_sheets: tuple[dict, ...] | None = None

    @property
    def profiles(self) -> list[tuple[FileReport, ProfileReport]]:
        return [(f, p) for f in self.files for p in f.profiles]

    def detail_profiles(self, limit: int) -> list[int]:
        """Indexes into :attr:`profiles` of the ones whose details the workbook shows (grades
        table; speed sheet when simulated): the first ``limit`` that were checked."""
        return [i for i, (_, p) in enumerate(self.profiles) if p.error is None][:limit]

    def summary(self) -> dict:
        profs = self.profiles
        return {"files": len(self.files), "failed": sum(f.status == "failed" for f in self.files),
                "profiles": len(profs), "errors": sum(p.errors for _, p in profs),
                "warnings": sum(p.warnings for _, p in profs)}

    def exit_code(self) -> int:
        s = self.summary()
        unreadable = s["failed"] or any(p.error for _, p in self.profiles) or any(
            i.severity == "error" for f in self.files for i in f.issues)
        if unreadable:
            return 2
        return 1 if s["errors"] else 0


def issue_dict(i: Issue) -> dict:
    return {"code": i.code, "severity": i.severity, "message": i.message, "location": i.location}


def finding_dict(f: Finding) -> dict:
    d = {"code": f.code, "severity": f.severity, "start_m": round(f.start_m, 3), "end_m": round(f.end_m, 3),
         "value": round(f.value, 4), "limit": round(f.limit, 4), "unit": f.unit, "clause": f.clause,
         "message": f.message}
    if f.direction:
        d["direction"] = f.direction
    return d


class Samples(NamedTuple):
    """A long run of numbers the JSON writer prints with ``decimals`` decimals (in one go, not
    one ``round`` per number: a batch has hundreds of thousands of trace samples)."""

    values: tuple[float, ...]
    decimals: int = 3


def trace_dict(t: SpeedTrace, vehicle: dict | None) -> dict:
    return {"vehicle": vehicle, "direction": t.direction, "entry_speed_kmh": t.entry_speed_kmh,
            "min_speed_kmh": round(t.min_speed_kmh, 3), "max_drop_kmh": round(t.max_drop_kmh, 3),
            "stalled_at_m": None if t.stalled_at_m is None else round(t.stalled_at_m, 3),
            "station_m": Samples(tuple(t.station_m)), "speed_kmh": Samples(tuple(t.speed_kmh))}


def profile_dict(p: ProfileReport) -> dict:
    g = p.geometry
    shown: dict[float, str] = {}  # a segment's end is the next one's start: format each once

    def k(station_m: float) -> str:
        text = shown.get(station_m)
        if text is None:
            text = shown[station_m] = p.display(station_m)
        return text

    d = {
        "alignment": p.alignment, "profile": p.profile, "design_speed_kmh": p.design_speed_kmh,
        "speed_source": p.speed_source, "status": p.status, "error": p.error,
        "issues": [issue_dict(i) for i in p.issues],
        "segments": [{"start_m": round(s.start_m, 3), "end_m": round(s.end_m, 3),
                      "start_display": k(s.start_m), "end_display": k(s.end_m),
                      "grade_percent": round(100 * s.grade, 4), "length_m": round(s.length_m, 3),
                      "start_elevation_m": round(s.start_elevation_m, 3),
                      "end_elevation_m": round(s.end_elevation_m, 3)} for s in (g.segments if g else ())],
        "curves": [{"pvi_m": round(c.pvi_m, 3), "start_m": round(c.start_m, 3), "end_m": round(c.end_m, 3),
                    "length_m": round(c.length_m, 3), "radius_m": round(c.radius_m, 3), "kind": c.kind,
                    "type": c.curve_type} for c in (g.curves if g else ())],
        "findings": [{**finding_dict(f), "start_display": k(f.start_m), "end_display": k(f.end_m)}
                     for f in p.findings],
        "max_passing_speed_kmh": p.max_passing_speed_kmh,
        "longest_steep_m": None if p.longest_steep_m is None else round(p.longest_steep_m, 3),
        "simulations": [trace_dict(t, p.vehicle) for t in p.traces],
    }
    return d


def file_dict(f: FileReport) -> dict:
    return {"path": f.path, "status": f.status, "error": f.error, "issues": [issue_dict(i) for i in f.issues],
            "profiles": [profile_dict(p) for p in f.profiles]}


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


def to_dict(report: Report) -> dict:
    return {**header_dict(report), "files": [file_dict(f) for f in report.files],
            "summary": {**report.summary(), "skipped": report.skipped}}
