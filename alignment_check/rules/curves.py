"""Vertical-curve rules: radius (VC-R), length (VC-L) and curves that do not fit (VC-OVERLAP).

The curves judged are the ones the file draws (``Geometry.drawn_curves``): where a file's
length, radius and grade change disagree, the geometry stage says so and uses the length; the
radius is then L/|Δg| (JTG: L = R·ω, ω the grade change). Where curves overlap, VC-OVERLAP is
the error and VC-R/VC-L judge the curves as drawn, not as the grade line shortens them for the
simulation (numbers that appear nowhere in the submission). Below the general value:
the ``general_severity`` (a warning); below the limit value: the rule's ``severity``.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import partial

from . import rounding
from .phrases import Phrase
from .lookup import speed_value
from .spec import MAX, MIN, SPEED_TABLE, STR, Context, Measurement, RuleSpec, Tier
from .spec import LENGTH  # the parameters' ranges


def _tiers(p: dict, ctx: Context, prefix: str) -> tuple[Tier, Tier]:
    return (Tier(float(speed_value(p[f"{prefix}_limit_m"], ctx.speed_kmh)), "severity", Phrase("limit value")),
            Tier(float(speed_value(p[f"{prefix}_general_m"], ctx.speed_kmh)), "general_severity", Phrase("general value")))


def drawn_curves(ctx: Context):
    """The curves as the file draws them (before overlapping ones are shortened to meet)."""
    return ctx.geometry.curves_as_drawn


def _curve_words(ctx: Context, c) -> dict:
    """A curve finding's params (worded only for a finding: most curves hold)."""
    return {"kind": Phrase(c.kind), "at": ctx.stationing.show(c.pvi_m), "speed": f"{ctx.speed_kmh:g}"}


def measure_vc_radius(ctx: Context, p: dict) -> Iterator[Measurement]:
    tiers = {side: _tiers(p, ctx, side) for side in ("crest", "sag")}
    bounds = rounding.curve_bounds(ctx.geometry)
    least = {side: max(t.bound for t in ts) for side, ts in tiers.items()}  # the loosest bound (min)
    for c in drawn_curves(ctx):
        if c.radius_m >= least[c.kind]:  # at least every bound: passed unmeasured (spec's contract)
            continue
        u, r, _, _ = bounds[id(c)]
        yield Measurement(c.start_m, c.end_m, c.radius_m, tiers[c.kind], partial(_curve_words, ctx, c),
                          uncertainty=u, rounding=r)


VC_R = RuleSpec(
    code="VC-R", family="curves", summary="Vertical-curve radius below the general value (warning) or the limit value (error)",
    measures="radius of the vertical curve (L/|Δg| of the curve as drawn)", unit="m", comparison=MIN, func=measure_vc_radius,
    params={"crest_general_m": SPEED_TABLE, "crest_limit_m": SPEED_TABLE, "sag_general_m": SPEED_TABLE,
     "sag_limit_m": SPEED_TABLE, "general_severity": STR},
    lookup="the speed's column, crest or sag by the grades either side", decimals=1, precision=1.0, about="curve",
    ranges={"crest_general_m": LENGTH, "crest_limit_m": LENGTH, "sag_general_m": LENGTH,
            "sag_limit_m": LENGTH})


def measure_vc_length(ctx: Context, p: dict) -> Iterator[Measurement]:
    tiers = _tiers(p, ctx, "length")
    geometry = ctx.geometry
    curves = drawn_curves(ctx)
    with_curve = {round(c.pvi_m, 6) for c in curves}
    bounds = rounding.curve_bounds(geometry)
    least = max(t.bound for t in tiers)  # the loosest bound (min)
    for c in curves:
        if c.length_m >= least:  # at least every bound: passed unmeasured (spec's contract)
            continue
        _, _, u, r = bounds[id(c)]
        yield Measurement(c.start_m, c.end_m, c.length_m, tiers, partial(_curve_words, ctx, c), uncertainty=u,
                          rounding=r)
    segs = geometry.segments
    for i in range(1, len(segs)):
        pvi = segs[i].start_m
        dg = segs[i].grade - segs[i - 1].grade
        if round(pvi, 6) not in with_curve and dg != 0:
            yield Measurement(pvi, pvi, 0.0, tiers[:1], {"change": f"{100 * dg:+.2f}", "at": ctx.stationing.show(pvi),
                                                         "speed": f"{ctx.speed_kmh:g}"}, template="none")


VC_L = RuleSpec(
    code="VC-L", family="curves", summary="Vertical-curve length below the general (warning) or limit (error) value; a grade "
    "change with no curve is a curve of length 0",
    measures="length of the vertical curve (horizontal, start to end)", unit="m", comparison=MIN, func=measure_vc_length,
    params={"length_general_m": SPEED_TABLE, "length_limit_m": SPEED_TABLE, "general_severity": STR},
    lookup="the speed's column", decimals=1, precision=1.0, about="curve",
    ranges={"length_general_m": LENGTH, "length_limit_m": LENGTH})


def measure_overlap(ctx: Context, p: dict) -> Iterator[Measurement]:
    """Per tangent: the length its two curves take as the file draws them [m], against the
    tangent's length."""
    geometry = ctx.geometry
    drawn = geometry.drawn_sides_m
    if not drawn:
        return
    for i, seg in enumerate(geometry.segments):
        out_m, in_m = drawn[i][1], drawn[i + 1][0]
        if out_m == 0 and in_m == 0 or out_m + in_m <= seg.length_m:  # within the tangent: passed
            continue
        both_ends = sum(drawn[i]) > 0 and sum(drawn[i + 1]) > 0  # two curves overlap; else one is too long
        yield Measurement(seg.start_m, seg.end_m, out_m + in_m, (Tier(seg.length_m),),
                          partial(_overlap_words, ctx, drawn, i, seg), template="" if both_ends else "one")


def _overlap_words(ctx: Context, drawn, i: int, seg) -> dict:
    """A VC-OVERLAP finding's params (worded only for a finding)."""
    names = _curve_names(ctx, drawn, i)
    return {"what": Phrase("overlap" if len(names) == 4 else "too_long", tuple(names)),
            "from": ctx.stationing.show(seg.start_m), "to": ctx.stationing.show(seg.end_m)}


def _curve_names(ctx: Context, drawn, i: int) -> list[str]:
    """Station and drawn length [m] of each curve at tangent ``i``'s ends (one or both)."""
    return [a for j in (i, i + 1) if sum(drawn[j]) > 0
            for a in (ctx.stationing.show(ctx.geometry.pvis[j].station_m), f"{sum(drawn[j]):.1f}")]


VC_OVERLAP = RuleSpec(
    code="VC-OVERLAP", family="curves", summary="Vertical curves that overlap, or a curve longer than its tangent",
    measures="length of tangent the curves at its two ends take", unit="m", comparison=MAX, func=measure_overlap, params={},
    lookup="the tangent's own length (PVI to PVI)", decimals=1, precision=1.0)
