"""Rules that need the plan: the composite grade (CG, CG-MIN; JTG D20-2017 §8.5) and the plan and
profile together (COMBO-…, the standard's guidance on 平纵组合: warnings).

CG measures I = √(i_h² + i_z²) on the exact geometry (``planmath``) where the superelevation
is known: the steeper side against the maximum (a flow line down the steeper half of the
carriageway), the flatter side against the drainage minimum (water stands on the flatter half:
where the outer half turns level in a superelevation transition, I is the grade alone).

The COMBO rules take a vertical curve's *top* (a crest) or *bottom* (a sag) as its point of zero
grade; a curve whose grades do not change sign has none, and the rules about tops and bottoms
pass it by. A vertical curve *meets* a horizontal curve where their stretches overlap. The
vertical curves are the ones the file draws (``Geometry.curves_as_drawn``: its radii, the
design's intent, as VC-R judges them), not the ones the grade line shortens where curves overlap
(VC-OVERLAP is that error).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator

from ..phrasebook import say
from .lookup import speed_value
from .phrases import Phrase, Phrases
from .planmath import (
    HorizontalCurve,
    curve_at,
    element_at,
    horizontal_curves,
    largest,
    parts,
    reversal_points,
    smallest,
    stretches,
)
from .spec import FLOAT, MAX, MIN, SPEED_TABLE, Context, Measurement, RuleSpec, Tier
from .spec import COUNT, GRADE, LENGTH, PERCENT_SHARE, RATIO  # the parameters' ranges

# -- "not checked": one note for every rule that lacks the same thing --------------------------

def _missing_note(ctx: Context, needs_superelevation: bool) -> list[Phrase]:
    """The one note a profile gets for the rules it lacks the plan or the superelevation for
    (every such rule returns the same words, and ``rules.notes`` keeps each once)."""
    plan, se = bool(ctx.horizontal), bool(ctx.superelevation)
    if not plan and not se:
        return [Phrase("note_no_plan_se")]
    if needs_superelevation and not se:
        return [Phrase("note_no_se")]
    if not needs_superelevation and not plan:
        return [Phrase("note_no_plan")]
    return []


def _known_over(ctx: Context, runs: list[tuple[float, float]]) -> str | Phrase | None:
    """Where on the profile ``runs`` (station ranges [m]) are known, worded, where they do not
    cover the whole profile (to 1 mm); None where they do."""
    start, end = ctx.geometry.start_m, ctx.geometry.end_m
    known = sorted((max(a, start), min(b, end)) for a, b in runs if min(b, end) > max(a, start))
    if sum(b - a for a, b in known) >= (end - start) - 1e-3:
        return None
    show = ctx.stationing.show
    return ", ".join(f"{show(a)}–{show(b)}" for a, b in known) or Phrase("nowhere")


def _cg_notes(ctx: Context, p: dict) -> list[Phrase]:
    notes = _missing_note(ctx, True)
    if notes or not ctx.geometry.pvis:
        return notes
    where = _known_over(ctx, [(run[0].station_m, run[-1].station_m)
                              for run in ctx.superelevation if run])
    if where is None:
        return []
    # --superelevation FILE covering part of the road answers an option given: said by default
    given = ctx.options.get("superelevation_given")
    if isinstance(where, Phrase):   # the cross-falls' stations do not meet the profile's at all
        runs = [(run[0].station_m, run[-1].station_m) for run in ctx.superelevation if run]
        show = ctx.stationing.show
        span = f"{show(min(a for a, _ in runs))}–{show(max(b for _, b in runs))}"
        return [Phrase("note_se_apart_given" if given else "note_se_apart", (span,))]
    return [Phrase("note_se_partial_given" if given else "note_se_partial", (where,))]


def _cg_max_notes(ctx: Context, p: dict) -> list[Phrase]:
    """CG's notes (:func:`_cg_notes`), and that --snow-ice asked for cannot apply: no
    superelevation, so no composite grade, or no snow-and-ice maximum in the ruleset."""
    notes = _cg_notes(ctx, p)
    if ctx.options.get("snow_ice") and not ctx.superelevation:
        notes.append(Phrase("note_snow_ice_unused", (Phrase("snow_no_se"),)))
    elif ctx.options.get("snow_ice") and p.get("snow_ice_max_percent") is None:
        notes.append(Phrase("note_snow_ice_unused", (Phrase("snow_no_max"),)))
    return notes


def _combo_notes(ctx: Context, p: dict) -> list[Phrase]:
    notes = _missing_note(ctx, False)
    if notes or not ctx.geometry.pvis:
        return notes
    plan = [(e.start_m, e.end_m) for e in ctx.horizontal]
    where = _known_over(ctx, _merged(plan))
    if where is None:
        return []
    if isinstance(where, Phrase):   # the plan's stations do not meet the profile's at all
        lo, hi = min(a for a, _ in plan), max(b for _, b in plan)
        show = ctx.stationing.show
        return [Phrase("note_plan_apart", (f"{show(lo)}–{show(hi)}",))]
    return [Phrase("note_plan_partial", (where,))]


def _merged(runs: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Station ranges [m] joined where they touch or overlap (to 1 mm): a plan's elements."""
    out: list[tuple[float, float]] = []
    for a, b in sorted(runs):
        if out and a <= out[-1][1] + 1e-3:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


# -- CG: the composite grade -------------------------------------------------------------------

def _cg_limit(ctx: Context, p: dict) -> tuple[float, Phrase]:
    limit = float(speed_value(p["max_composite_percent"], ctx.speed_kmh))
    snow = p.get("snow_ice_max_percent")
    if ctx.options.get("snow_ice") and snow is not None and snow < limit:
        return float(snow), Phrase("cg_snow", (float(snow),))
    return limit, Phrase("cg_speed", (limit, ctx.speed_kmh))


def measure_cg(ctx: Context, p: dict) -> Iterator[Measurement]:
    if not ctx.superelevation:
        return
    limit, why = _cg_limit(ctx, p)
    all_parts = parts(ctx.geometry.pieces, ctx.superelevation)
    for start, end, over in stretches(all_parts, limit / 100, above=True):
        value, at = largest(start, end, over)
        yield Measurement(start, end, 100 * value, (Tier(limit),),
                          {"from": ctx.stationing.show(start), "to": ctx.stationing.show(end),
                           "at": ctx.stationing.show(at), "why": why})


def measure_cg_min(ctx: Context, p: dict) -> Iterator[Measurement]:
    if not ctx.superelevation:
        return
    limit = float(p["min_composite_percent"])
    all_parts = parts(ctx.geometry.pieces, ctx.superelevation)
    for start, end, over in stretches(all_parts, limit / 100, above=False):
        value, at = smallest(start, end, over)
        yield Measurement(start, end, 100 * value, (Tier(limit),),
                          {"from": ctx.stationing.show(start), "to": ctx.stationing.show(end),
                           "at": ctx.stationing.show(at)})


CG = RuleSpec(
    code="CG", family="plan", summary="Composite grade: √(superelevation² + grade²) above the maximum for the speed",
    measures="composite grade √(i_h² + i_z²) of the steeper half of the carriageway", unit="%", comparison=MAX, func=measure_cg,
    params={"max_composite_percent": SPEED_TABLE},
    lookup="the speed's column; with --snow-ice the snow-and-ice maximum where it is lower; where the "
           "superelevation is known (the file's, or --superelevation FILE), linear between its stations",
    optional={"snow_ice_max_percent": FLOAT}, notes=_cg_max_notes,
    ranges={"max_composite_percent": GRADE, "snow_ice_max_percent": GRADE})

CG_MIN = RuleSpec(
    code="CG-MIN", family="plan", summary="Composite grade below the drainage minimum (superelevation transitions on flat grades)",
    measures="composite grade √(i_h² + i_z²) of the flatter half of the carriageway", unit="%", comparison=MIN, func=measure_cg_min,
    params={"min_composite_percent": FLOAT},
    lookup="one value for every speed; where the superelevation is known", notes=_cg_notes,
    ranges={"min_composite_percent": GRADE})


# -- COMBO: the plan and the profile together --------------------------------------------------

def _top(c) -> float | None:
    """A vertical curve's point of zero grade [m] (its top or bottom), or None."""
    if c.grade_in * c.grade_out >= 0 or c.grade_in == c.grade_out:
        return None
    return c.start_m + (c.end_m - c.start_m) * c.grade_in / (c.grade_in - c.grade_out)


def _hc_words(ctx: Context, h: HorizontalCurve) -> Phrase:
    show = ctx.stationing.show
    # a compound curve's arcs by their smallest and largest radius (its smallest alone read as
    # the whole curve's)
    radius = f"{h.radius_m:.1f}" if f"{h.largest_radius_m:.1f}" == f"{h.radius_m:.1f}" \
        else f"{h.radius_m:.1f}–{h.largest_radius_m:.1f}"
    return Phrase("hcurve", (show(h.start_m), show(h.end_m), radius, Phrase("left" if h.sense > 0 else "right")))


def _vc_words(ctx: Context, c) -> Phrase:
    show = ctx.stationing.show
    return Phrase("vcurve", (Phrase(c.kind), show(c.start_m), show(c.end_m), show(c.pvi_m), f"{c.radius_m:.0f}"))


def _met(ctx: Context, c, curves: list[HorizontalCurve]) -> HorizontalCurve | None:
    """The horizontal curve a vertical curve overlaps most, or None."""
    best, most = None, 0.0
    for h in curves:
        overlap = min(h.end_m, c.end_m) - max(h.start_m, c.start_m)
        if overlap > most:
            best, most = h, overlap
    return best


def measure_contain(ctx: Context, p: dict) -> Iterator[Measurement]:
    curves = horizontal_curves(ctx.horizontal)
    for c in ctx.geometry.curves_as_drawn:
        h = _met(ctx, c, curves)
        if h is None or c.length_m <= 0:
            continue
        inside = min(h.end_m, c.end_m) - max(h.start_m, c.start_m)
        outside = c.length_m - inside
        yield Measurement(c.start_m, c.end_m, 100 * inside / c.length_m, (Tier(float(p["min_inside_percent"])),),
                          {"vc": _vc_words(ctx, c), "hc": _hc_words(ctx, h), "outside": f"{outside:.1f}"},
                          plan_m=(h.start_m, h.end_m))


def measure_ratio(ctx: Context, p: dict, low: bool) -> Iterator[Measurement]:
    curves = horizontal_curves(ctx.horizontal)
    bound = float(p["min_ratio"] if low else p["max_ratio"])
    for c in ctx.geometry.curves_as_drawn:
        h = _met(ctx, c, curves)
        if h is None:
            continue
        # of a compound curve, the arcs the vertical curve overlaps, the one that strains the
        # bound most (the largest radius for the least ratio, the smallest for the greatest)
        radii = h.arc_radii_over(c.start_m, c.end_m) or [h.radius_m]
        radius = max(radii) if low else min(radii)
        yield Measurement(c.start_m, c.end_m, c.radius_m / radius, (Tier(bound),),
                          {"vc": _vc_words(ctx, c), "hc": _hc_words(ctx, h), "radius": f"{radius:.1f}"},
                          plan_m=(h.start_m, h.end_m))


def measure_ratio_low(ctx: Context, p: dict) -> Iterator[Measurement]:
    return measure_ratio(ctx, p, True)


def measure_ratio_high(ctx: Context, p: dict) -> Iterator[Measurement]:
    return measure_ratio(ctx, p, False)


def measure_top_radius(ctx: Context, p: dict) -> Iterator[Measurement]:
    limit = float(speed_value(p["min_radius_m"], ctx.speed_kmh))
    curves = horizontal_curves(ctx.horizontal)
    for c in ctx.geometry.curves_as_drawn:
        top = _top(c)
        e = None if top is None else element_at(ctx.horizontal, top)
        k = 0.0 if e is None or top is None else e.curvature_at(top)
        h = None if top is None else curve_at(curves, top)
        if top is None or k == 0 or h is None:
            continue
        yield Measurement(c.start_m, c.end_m, 1 / abs(k), (Tier(limit),),
                          {"vc": _vc_words(ctx, c), "hc": _hc_words(ctx, h), "top": Phrase(f"top_{c.kind}"),
                           "at": ctx.stationing.show(top), "speed": f"{ctx.speed_kmh:g}"},
                          plan_m=(h.start_m, h.end_m))


def measure_top_reversal(ctx: Context, p: dict) -> Iterator[Measurement]:
    reversals = reversal_points(horizontal_curves(ctx.horizontal))
    for c in ctx.geometry.curves_as_drawn:
        top = _top(c)
        if top is None:
            continue
        for r, a, b in reversals:
            if not c.start_m < r < c.end_m:
                continue
            to_end = (c.end_m - top) if r >= top else (top - c.start_m)
            yield Measurement(c.start_m, c.end_m, abs(r - top), (Tier(to_end),),
                              {"vc": _vc_words(ctx, c), "a": _hc_words(ctx, a), "b": _hc_words(ctx, b),
                               "top": Phrase(f"top_{c.kind}"), "at": ctx.stationing.show(top),
                               "r": ctx.stationing.show(r)}, plan_m=(a.start_m, b.end_m))


def measure_repeat(ctx: Context, p: dict) -> Iterator[Measurement]:
    """Per horizontal curve: how many vertical curves have their PVI within it."""
    show = ctx.stationing.show
    for h in horizontal_curves(ctx.horizontal):
        inside = [c for c in ctx.geometry.curves_as_drawn if h.start_m <= c.pvi_m <= h.end_m]
        if len(inside) < 2:
            continue
        names = Phrases(tuple(part for i, c in enumerate(inside)
                              for part in ((", " if i else ""), Phrase(c.kind), f" {show(c.pvi_m)}")))
        yield Measurement(inside[0].start_m, inside[-1].end_m, float(len(inside)),
                          (Tier(float(p["max_vertical_curves"])),),
                          {"hc": _hc_words(ctx, h), "curves": names}, plan_m=(h.start_m, h.end_m))


def measure_broken_back(ctx: Context, p: dict) -> Iterator[Measurement]:
    """Per tangent between two horizontal curves of the same sense: its length [m] against
    ``min_tangent_per_kmh`` times the speed."""
    limit = float(p["min_tangent_per_kmh"]) * ctx.speed_kmh
    curves = horizontal_curves(ctx.horizontal)
    start, end = (ctx.geometry.start_m, ctx.geometry.end_m) if ctx.geometry.pvis else (-math.inf, math.inf)
    for a, b in itertools.pairwise(curves):
        gap = b.start_m - a.end_m
        if a.sense != b.sense or gap <= 1e-3 or b.start_m < start or a.end_m > end:
            continue
        yield Measurement(a.end_m, b.start_m, gap, (Tier(limit),),
                          {"a": _hc_words(ctx, a), "b": _hc_words(ctx, b), "from": ctx.stationing.show(a.end_m),
                           "to": ctx.stationing.show(b.start_m), "speed": f"{ctx.speed_kmh:g}"},
                          plan_m=(a.start_m, b.end_m))


_CONF = "the standard's guidance (confidence C)"

COMBO_CONTAIN = RuleSpec(
    code="COMBO-CONTAIN", family="combo", summary="Plan and profile: a vertical curve to lie within the horizontal curve it meets (平包竖)",
    measures="share of the vertical curve's length within the horizontal curve it overlaps most", unit="%", comparison=MIN, func=measure_contain,
    params={"min_inside_percent": FLOAT},
    lookup=f"one value; {_CONF}", decimals=1, notes=_combo_notes,
    ranges={"min_inside_percent": PERCENT_SHARE})

COMBO_RATIO_LOW = RuleSpec(
    code="COMBO-RATIO-LOW", family="combo", summary="Plan and profile: vertical radius small for the horizontal curve it meets",
    measures="vertical radius / the largest radius of the horizontal curve's arcs it overlaps (of the curve it overlaps most)", unit="×", comparison=MIN, func=measure_ratio_low,
    params={"min_ratio": FLOAT},
    lookup=f"one value; {_CONF}", decimals=1, notes=_combo_notes,
    ranges={"min_ratio": RATIO})

COMBO_RATIO_HIGH = RuleSpec(
    code="COMBO-RATIO-HIGH", family="combo", summary="Plan and profile: vertical radius large for the horizontal curve it meets",
    measures="vertical radius / the smallest radius of the horizontal curve's arcs it overlaps (of the curve it overlaps most)", unit="×", comparison=MAX, func=measure_ratio_high,
    params={"max_ratio": FLOAT},
    lookup=f"one value; {_CONF}", decimals=1, notes=_combo_notes,
    ranges={"max_ratio": RATIO})

COMBO_TOP_RADIUS = RuleSpec(
    code="COMBO-TOP-RADIUS", family="combo", summary="Plan and profile: a small horizontal radius at the top of a crest or the "
    "bottom of a sag",
    measures="horizontal radius at the vertical curve's point of zero grade", unit="m", comparison=MIN, func=measure_top_radius,
    params={"min_radius_m": SPEED_TABLE},
    lookup=f"the speed's column; {_CONF}", decimals=1, precision=1.0, notes=_combo_notes,
    ranges={"min_radius_m": LENGTH})

COMBO_TOP_REVERSAL = RuleSpec(
    code="COMBO-TOP-REVERSAL", family="combo", summary="Plan and profile: a plan reversal point within a crest or sag curve",
    measures="distance from the curve's top (bottom) to the plan reversal point", unit="m", comparison=MIN, func=measure_top_reversal,
    params={},
    lookup="the vertical curve's own extent: the reversal is to lie outside it; " + _CONF, decimals=1,
    precision=1.0, notes=_combo_notes)

COMBO_REPEAT = RuleSpec(
    code="COMBO-REPEAT", family="combo", summary="Plan and profile: repeated crests and sags within one horizontal curve",
    measures="vertical curves whose PVI lies within the horizontal curve", unit="curves", comparison=MAX, func=measure_repeat,
    params={"max_vertical_curves": FLOAT},
    lookup=f"one value; {_CONF}", decimals=0, precision=1.0, notes=_combo_notes,
    ranges={"max_vertical_curves": COUNT})

COMBO_BROKEN_BACK = RuleSpec(
    code="COMBO-BROKEN-BACK", family="combo", summary="Plan: a short tangent between two horizontal curves of the same sense "
    "(broken-back curves)",
    measures="tangent length between two same-sense horizontal curves", unit="m", comparison=MIN, func=measure_broken_back,
    params={"min_tangent_per_kmh": FLOAT},
    lookup="min_tangent_per_kmh times the speed (km/h) in metres, over the profile's extent", decimals=1,
    precision=1.0, notes=_combo_notes,
    ranges={"min_tangent_per_kmh": LENGTH})

# -- what the plan-and-profile guidance asks that is not checked, and why ------------------------

#: The guidance of issue 26 item 4 with no rule: what it asks, and why it is not checked (no
#: number in the reference, and none may be made up). ``aligncheck rules`` lists them; their
#: words are the phrasebook's ``rules.not-checked.NAME`` (what) and ``….why``.
NOT_CHECKED: tuple[str, ...] = ("broken-back", "steep-sharp")


def not_checked_lines(lang: str = "en") -> list[str]:
    """``aligncheck rules``' closing section: the guidance with no rule, and why."""
    lines = ["", say("rules.not-checked", lang)]
    for name in NOT_CHECKED:
        key = "rules.not-checked." + name
        lines += [f"  {say(key, lang)}", say("rules.why", lang, say(key + ".why", lang))]
    return lines


SPECS = (CG, CG_MIN, COMBO_CONTAIN, COMBO_RATIO_LOW, COMBO_RATIO_HIGH, COMBO_TOP_RADIUS, COMBO_TOP_REVERSAL,
         COMBO_REPEAT, COMBO_BROKEN_BACK)
