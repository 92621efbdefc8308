"""Grade rules: maximum grade (MLS), slope length (LSL), minimum slope length (MIN-LEN).

Grades are checked by magnitude: roads carry traffic both ways, so a descent in the
direction of stationing is a climb for the other direction.
"""

from __future__ import annotations

from ..model import Finding
from ..stations import format_k
from . import FLOAT, SPEED_GRADE_TABLE, SPEED_TABLE, BOOL, Context, rule
from ._tables import grade_limit, speed_value


def _finding(code, p, seg, value, limit, unit, message, start=None, end=None):
    return Finding(code, p["severity"], seg.start_m if start is None else start, seg.end_m if end is None else end,
                   value, limit, unit, p["clause"], message)


def mls_limit(ctx: Context, p: dict, elevation_m: float) -> tuple[float, str]:
    """The maximum grade [%] at one place, with the altitude reduction and reconstruction allowance."""
    base = float(speed_value(p["max_grade_percent"], ctx.speed_kmh))
    limit, why = base, f"{base:g} % at {ctx.speed_kmh:g} km/h"
    if ctx.options.get("reconstruction") and "reconstruction_allowance_percent" in p:
        speeds = [int(s) for s in p.get("reconstruction_speeds_kmh", [])]
        if int(round(ctx.speed_kmh)) in speeds:
            limit += p["reconstruction_allowance_percent"]
            why += f" + {p['reconstruction_allowance_percent']:g} % reconstruction allowance"
    steps = p.get("altitude_steps_m")
    if steps:
        cuts = p["altitude_reduction_percent"]
        floor = p["altitude_floor_percent"]
        reduction = 0.0
        for h, r in zip(steps, cuts):
            if elevation_m > h:
                reduction = r
        if reduction:
            reduced = max(limit - reduction, min(limit, floor))
            why += (f", reduced by {reduction:g} % for altitude {elevation_m:.0f} m (> {max(h for h in steps if elevation_m > h):g} m)"
                    f"{'; not below ' + format(floor, 'g') + ' %' if reduced > limit - reduction else ''}")
            limit = reduced
    return limit, why


@rule("MLS", {"max_grade_percent": SPEED_TABLE},
      optional={"altitude_steps_m": "float_list", "altitude_reduction_percent": "float_list",
                "altitude_floor_percent": FLOAT, "reconstruction_allowance_percent": FLOAT,
                "reconstruction_speeds_kmh": "float_list"})
def check_mls(ctx: Context, p: dict) -> list[Finding]:
    """Maximum grade: a segment steeper (either way) than the maximum for the speed.

    Parameters: ``max_grade_percent`` [%] per speed; optionally the altitude reduction
    (``altitude_steps_m`` [m], ``altitude_reduction_percent`` [%], ``altitude_floor_percent``
    [%]) judged on the segment's highest PVI, and the reconstruction allowance [%] for
    ``reconstruction_speeds_kmh`` when ``--reconstruction`` is given.
    Pass: 6.0 % at 60 km/h under JTG (max 6 %). Fail: 6.5 % at 60 km/h.
    """
    out = []
    res = 100 * ctx.grade_resolution
    for seg in ctx.geometry.segments:
        g = 100 * seg.grade
        limit, why = mls_limit(ctx, p, max(seg.start_elevation_m, seg.end_elevation_m))
        if abs(g) > limit + res:
            out.append(_finding("MLS", p, seg, abs(g), limit, "%",
                                f"grade {g:+.2f} % steeper than the maximum {limit:.2f} % ({why})"))
    return out


@rule("LSL", {"max_length_m": SPEED_GRADE_TABLE})
def check_lsl(ctx: Context, p: dict) -> list[Finding]:
    """Slope length: one grade longer than the limit for its steepness and the speed.

    Parameters: ``max_length_m`` [m] per speed and whole-percent grade; grades between rows
    follow the ruleset's ``between_rows`` policy. Pass: 6 % × 600 m at 60 km/h under JTG
    (limit 600 m). Fail: 6 % × 650 m.
    """
    out = []
    rows = speed_value(p["max_length_m"], ctx.speed_kmh)
    res = 100 * ctx.grade_resolution
    for seg in ctx.geometry.segments:
        g = 100 * seg.grade
        limit, why = grade_limit(rows, g, ctx.between_rows, res)
        if limit is not None and seg.length_m > limit + 1e-6:
            out.append(_finding("LSL", p, seg, seg.length_m, limit, "m",
                                f"slope {g:+.2f} % is {seg.length_m:.1f} m long, more than {limit:.0f} m "
                                f"({why}, {ctx.speed_kmh:g} km/h)"))
    return out


@rule("MIN-LEN", {"min_length_m": SPEED_TABLE}, optional={"include_end_segments": BOOL})
def check_min_len(ctx: Context, p: dict) -> list[Finding]:
    """Minimum slope length: a grade shorter than the minimum for the speed.

    Parameters: ``min_length_m`` [m] per speed; ``include_end_segments`` (default false):
    the first and last segments end where the file ends, not at a PVI, so they are checked
    only on request. Pass: 160 m at 60 km/h (min 150 m). Fail: 120 m at 60 km/h.
    """
    out = []
    limit = float(speed_value(p["min_length_m"], ctx.speed_kmh))
    segs = ctx.geometry.segments
    for i, seg in enumerate(segs):
        if not p.get("include_end_segments", False) and (i == 0 or i == len(segs) - 1):
            continue
        if seg.length_m < limit - 1e-6:
            out.append(_finding("MIN-LEN", p, seg, seg.length_m, limit, "m",
                                f"slope {100 * seg.grade:+.2f} % between {format_k(seg.start_m)} and "
                                f"{format_k(seg.end_m)} is {seg.length_m:.1f} m, shorter than the minimum "
                                f"{limit:.0f} m at {ctx.speed_kmh:g} km/h"))
    return out
