"""One file through the pipeline: read → geometry → simulation → rules → report records.

This is the only code path, used for one file and for batches alike. Input errors become a
failed :class:`FileReport`; nothing here prints or exits.
"""

from __future__ import annotations

import traceback
from dataclasses import dataclass, field

from . import climb, evidence, readers, segments
from .errors import AlignCheckError, InputError
from .model import Issue, Profile
from .report import FileReport, ProfileReport
from .rules import RULES, Context, load_all
from .rules._tables import grade_limit, grid, speed_value
from .ruleset import Ruleset


@dataclass(frozen=True)
class Options:
    design_speed_kmh: float | None = None
    alignment: str | None = None
    vehicle: object = None               # vehicles.Vehicle or None
    vehicle_requested: bool = False      # --vehicle given: run the speed rules even where disabled
    simulate: bool = True
    directions: tuple[str, ...] = ("forward", "reverse")
    reconstruction: bool = False
    road_class: int | None = None
    reader_options: dict = field(default_factory=dict)
    verbose: bool = False


def check_file(path: str, ruleset: Ruleset, options: Options) -> FileReport:
    try:
        result = readers.read(path, **options.reader_options)
    except InputError as exc:
        return FileReport(str(path), "failed", exc.detail)
    except AlignCheckError as exc:
        return FileReport(str(path), "failed", str(exc))
    except Exception as exc:  # a reader bug must not stop a batch
        detail = traceback.format_exc() if options.verbose else f"{type(exc).__name__}: {exc}"
        return FileReport(str(path), "failed", f"internal error while reading ({detail})")
    profiles = list(result.profiles)
    issues = list(result.issues)
    if options.alignment is not None:
        chosen = [p for p in profiles if p.alignment == options.alignment or
                  f"{p.alignment}/{p.name}" == options.alignment]
        if not chosen:
            names = sorted({p.alignment for p in profiles})
            return FileReport(str(path), "failed", f"no alignment named {options.alignment!r} "
                              f"(the file has: {', '.join(names)})", tuple(issues))
        profiles = chosen
    reports = []
    for prof in profiles:
        try:
            reports.append(check_profile(prof, ruleset, options))
        except InputError as exc:
            reports.append(ProfileReport(prof.alignment, prof.name, None, "", prof.issues, None, (),
                                         error=exc.reason))
        except AlignCheckError as exc:
            reports.append(ProfileReport(prof.alignment, prof.name, None, "", prof.issues, None, (),
                                         error=str(exc)))
        except Exception as exc:
            detail = traceback.format_exc() if options.verbose else f"{type(exc).__name__}: {exc}"
            reports.append(ProfileReport(prof.alignment, prof.name, None, "", prof.issues, None, (),
                                         error=f"internal error ({detail})"))
    return FileReport(str(path), "ok", None, tuple(issues), tuple(reports))


def resolve_speed(prof: Profile, ruleset: Ruleset, options: Options) -> tuple[float, str, list[Issue]]:
    speeds = ", ".join(str(s) for s in ruleset.speeds_kmh)
    if options.design_speed_kmh is not None:
        return float(options.design_speed_kmh), "option", []
    if prof.design_speed_kmh is not None:
        if ruleset.has_speed(prof.design_speed_kmh):
            return float(round(prof.design_speed_kmh)), "file", []
        raise InputError(prof.source, f"design speed {prof.design_speed_kmh:.1f} km/h from the file is not in "
                         f"ruleset {ruleset.name!r} (it has {speeds} km/h): give --design-speed",
                         f"alignment {prof.alignment!r}")
    return float(ruleset.default_speed_kmh), "default", [Issue(
        "SPEED-DEFAULT", f"no design speed given or found: the ruleset default {ruleset.default_speed_kmh} km/h "
        f"is used ({ruleset.default_speed_reason})", "", "info")]


def _findings(ctx: Context, ruleset: Ruleset, codes: tuple[str, ...] | None = None, speed_rules: bool = False):
    """The findings of every enabled rule, one rule after the other, as they come."""
    load_all()
    for code, rc in ruleset.rules.items():
        if codes is not None and code not in codes:
            continue
        spec = RULES[code]
        if not rc.params.get("enabled", True) and not (speed_rules and spec.needs_simulation):
            continue
        if spec.needs_simulation and not ctx.traces:
            continue
        yield from spec.func(ctx, rc.params)


def run_rules(ctx: Context, ruleset: Ruleset, codes: tuple[str, ...] | None = None, speed_rules: bool = False):
    """Every enabled rule; ``speed_rules`` also runs disabled simulation rules (``--vehicle``)."""
    return sorted(_findings(ctx, ruleset, codes, speed_rules), key=lambda f: (f.start_m, f.end_m, f.code))


def check_profile(prof: Profile, ruleset: Ruleset, options: Options) -> ProfileReport:
    speed, source, speed_issues = resolve_speed(prof, ruleset, options)
    geometry = segments.build(prof)
    issues = tuple(prof.issues) + tuple(speed_issues) + tuple(geometry.issues)
    traces = ()
    vehicle = options.vehicle
    if vehicle is not None and options.simulate:
        traces = tuple(climb.simulate(geometry.pieces, vehicle, speed, d) for d in options.directions)
    opts = {"reconstruction": options.reconstruction, "road_class": options.road_class}
    ctx = Context(geometry, speed, ruleset.between_rows, ruleset.grade_resolution, traces, opts,
                  prof.station_equations)
    codes = None
    if not ruleset.has_speed(speed):
        # Only `simulate` lets an untabulated speed through: the table rules cannot apply.
        codes = tuple(c for c, spec in RULES.items() if spec.needs_simulation)
        issues += (Issue("SPEED-NOT-TABULATED", f"{speed:g} km/h is not in ruleset {ruleset.name!r}: only the "
                         "simulation rules (IVL, MVL) are applied", "", "info"),)
    findings = run_rules(ctx, ruleset, codes, speed_rules=options.vehicle_requested)
    # Both lines of evidence on the table and simulation findings (the `simulated` block).
    findings = evidence.attach(findings, traces, ruleset, speed, geometry)
    # The highest tabulated speed at which the profile has no MLS/LSL error.
    passing = None
    for s in sorted(ruleset.speeds_kmh, reverse=True):
        if float(s) == speed and codes is None:  # checked already, at the design speed
            failed = any(f.severity == "error" and f.code in ("MLS", "LSL") for f in findings)
        else:
            c = Context(geometry, float(s), ruleset.between_rows, ruleset.grade_resolution, (), opts)
            # Stops at the first error: at the speeds a steep road fails, that comes early.
            failed = any(f.severity == "error" for f in _findings(c, ruleset, ("MLS", "LSL")))
        if not failed:
            passing = float(s)
            break
    return ProfileReport(prof.alignment, prof.name, speed, source, issues, geometry, tuple(findings), traces,
                         vehicle.params() if vehicle is not None and traces else None, passing,
                         prof.station_equations, longest_steep_m=_longest_steep(geometry, ruleset, speed),
                         segment_count=len(geometry.segments),
                         steepest_percent=max(abs(100 * s.grade) for s in geometry.segments),
                         min_speed_kmh=min((t.min_speed_kmh for t in traces), default=None))


def _longest_steep(geometry, ruleset: Ruleset, speed: float) -> float | None:
    """The longest segment steep enough to have a slope-length limit at this speed (LSL rows)."""
    rc = ruleset.rules.get("LSL")
    if rc is None or not ruleset.has_speed(speed):
        return None
    rows = grid(speed_value(rc.params["max_length_m"], speed))
    steep = [s.length_m for s in geometry.segments
             if grade_limit(rows, 100 * s.grade, ruleset.between_rows, 100 * ruleset.grade_resolution, False)[0] is not None]
    return max(steep) if steep else None
