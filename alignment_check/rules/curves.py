"""Vertical-curve rules: radius (VC-R) and length (VC-L) against JTG D20-2017 §8.6.

The radius of a parabolic curve is R = L / |Δg| (the file may give only one of the two; the
geometry stage derives the other). Below the general value: the ``general_severity`` (a
warning); below the limit value: the rule's ``severity`` (an error).
"""

from __future__ import annotations

from ..model import Finding
from . import SPEED_TABLE, STR, Context, rule
from ._tables import speed_value


def _tiered(code, ctx, p, value, general, limit, curve, what, unit):
    if value < limit - 1e-6:
        sev, bound, word = p["severity"], limit, "limit"
    elif value < general - 1e-6:
        sev, bound, word = p["general_severity"], general, "general"
    else:
        return None
    return Finding(code, sev, curve.start_m, curve.end_m, value, bound, unit, p["clause"],
                   f"{curve.kind} curve at {ctx.k(curve.pvi_m)}: {what} {value:.1f} {unit} below the {word} value "
                   f"{bound:g} {unit} at {ctx.speed_kmh:g} km/h")


@rule("VC-R", {"crest_general_m": SPEED_TABLE, "crest_limit_m": SPEED_TABLE, "sag_general_m": SPEED_TABLE,
               "sag_limit_m": SPEED_TABLE, "general_severity": STR})
def check_vc_radius(ctx: Context, p: dict) -> list[Finding]:
    """Vertical-curve radius below the general value (warning) or the limit value (error).

    Parameters: crest and sag radius, general and limit values [m] per speed.
    Pass: a 2000 m crest at 60 km/h (general 2000 m). Fail: a 1300 m crest at 60 km/h (limit 1400 m).
    """
    out = []
    bounds = {side: (float(speed_value(p[f"{side}_general_m"], ctx.speed_kmh)),
                     float(speed_value(p[f"{side}_limit_m"], ctx.speed_kmh))) for side in ("crest", "sag")}
    for c in ctx.geometry.curves:
        f = _tiered("VC-R", ctx, p, c.radius_m, *bounds["crest" if c.kind == "crest" else "sag"], c, "radius", "m")
        if f:
            out.append(f)
    return out


@rule("VC-L", {"length_general_m": SPEED_TABLE, "length_limit_m": SPEED_TABLE, "general_severity": STR})
def check_vc_length(ctx: Context, p: dict) -> list[Finding]:
    """Vertical-curve length below the general (warning) or limit (error) value; a grade change
    with no curve at all is a curve of length 0.

    Parameters: curve length, general and limit values [m] per speed.
    Pass: a 60 m curve at 40 km/h (limit 35 m, general 90 m gives a warning). Fail: a 30 m curve.
    """
    out = []
    general = float(speed_value(p["length_general_m"], ctx.speed_kmh))
    limit = float(speed_value(p["length_limit_m"], ctx.speed_kmh))
    with_curve = {round(c.pvi_m, 6) for c in ctx.geometry.curves}
    for c in ctx.geometry.curves:
        f = _tiered("VC-L", ctx, p, c.length_m, general, limit, c, "length", "m")
        if f:
            out.append(f)
    segs = ctx.geometry.segments
    for i in range(1, len(segs)):
        pvi = segs[i].start_m
        dg = segs[i].grade - segs[i - 1].grade
        if round(pvi, 6) not in with_curve and abs(dg) > ctx.grade_resolution:
            out.append(Finding("VC-L", p["severity"], pvi, pvi, 0.0, limit, "m", p["clause"],
                               f"grade change {100 * dg:+.2f} % at {ctx.k(pvi)} has no vertical curve "
                               f"(the minimum length is {limit:g} m at {ctx.speed_kmh:g} km/h)"))
    return out
