"""Grade rules: maximum grade (MLS), slope length (LSL), minimum slope length (MIN-LEN),
drainage (DRAIN).

Grades are checked by magnitude: roads carry traffic both ways, so a descent in the
direction of stationing is a climb for the other direction.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from functools import partial

from ..numbers import apart
from . import rounding
from .phrases import Phrase, Phrases
from .lookup import grid, slope_limit, speed_value
from .spec import BOOL, FLOAT, FLOAT_LIST, MAX, MIN, SPEED_GRADE_TABLE, SPEED_TABLE, STR, Context, Measurement, \
    RuleSpec, Tier
from .spec import ALLOWANCE, ALTITUDE, GRADE, LENGTH, SPEED  # the parameters' ranges

#: The allowances of JTG §8.2 an option can ask for: (option, parameter prefix, words).
ALLOWANCES = (("reconstruction", "reconstruction", "what_reconstruction"),
              ("justified", "justified", "what_justified"))
_ALLOWANCE_PHRASE = {"reconstruction": "allow_reconstruction", "justified": "allow_justified"}


def _allowances(ctx: Context, p: dict) -> tuple[float, list, list[Phrase]]:
    """The allowances [%] that apply at this speed, their phrases, and notes on those asked for
    that do not apply here."""
    total, words, notes = 0.0, [], []
    speed = int(round(ctx.speed_kmh))
    for option, key, what in ALLOWANCES:
        if not ctx.options.get(option):
            continue
        amount = p.get(f"{key}_allowance_percent")
        speeds = [int(s) for s in p.get(f"{key}_speeds_kmh", [])]
        if amount and speed in speeds:
            total += amount
            words.append(Phrase(_ALLOWANCE_PHRASE[option], (amount,)))
        else:
            at = Phrase("note_allowance_at", (", ".join(map(str, speeds)),)) if speeds else Phrase("note_allowance_none")
            notes.append(Phrase("note_allowance", (Phrase(what), speed, at)))
    return total, words, notes


def mls_base(ctx: Context, p: dict) -> tuple[float, Phrases]:
    """The maximum grade [%] for the speed with the allowances that apply (no altitude yet)."""
    base = float(speed_value(p["max_grade_percent"], ctx.speed_kmh))
    extra, words, _ = _allowances(ctx, p)
    return base + extra, Phrases((Phrase("mls_base", (base, ctx.speed_kmh)), *words))


def mls_limit(ctx: Context, p: dict, elevation_m: float,
              base: tuple[float, Phrases] | None = None) -> tuple[float, Phrases]:
    """The maximum grade [%] at one place: the base with the class-4 cap and the altitude reduction."""
    limit, why = base if base is not None else mls_base(ctx, p)
    limit, why = _class4_cap(ctx, p, elevation_m, limit, why)
    return _altitude_cut(p, elevation_m, limit, why)


def _class4_cap(ctx: Context, p: dict, elevation_m: float, limit: float, why: Phrases) -> tuple[float, Phrases]:
    """A class-4 road above ``class4_altitude_m``: the maximum grade at most ``class4_max_grade_percent``."""
    if ctx.options.get("road_class") == 4 and "class4_altitude_m" in p and elevation_m > p["class4_altitude_m"]:
        if limit > p["class4_max_grade_percent"]:
            limit = p["class4_max_grade_percent"]
            why = Phrases(why.parts + (Phrase("class4", (p["class4_altitude_m"], limit)),))
    return limit, why


def _altitude_cut(p: dict, elevation_m: float, limit: float, why: Phrases) -> tuple[float, Phrases]:
    """Above an altitude step: the maximum grade less the highest passed step's reduction, but
    not below ``altitude_floor_percent`` (nor raised to it)."""
    steps = p.get("altitude_steps_m") or []
    above = [(h, r) for h, r in zip(steps, p.get("altitude_reduction_percent", [])) if elevation_m > h]
    if not above:
        return limit, why
    h, reduction = above[-1]
    floor = p["altitude_floor_percent"]
    reduced = max(limit - reduction, min(limit, floor))
    cut = (Phrase("altitude", (reduction, elevation_m, h)),)
    return reduced, Phrases(why.parts + cut + ((Phrase("altitude_floor", (floor,)),) if reduced > limit - reduction else ()))


def plain_below_m(ctx: Context, p: dict) -> float:
    """The elevation [m] up to which :func:`mls_limit` is its base (no altitude or class-4 cut)."""
    heights = list(p.get("altitude_steps_m") or ())
    if ctx.options.get("road_class") == 4 and "class4_altitude_m" in p:
        heights.append(p["class4_altitude_m"])
    return min(heights, default=math.inf)


def measure_mls(ctx: Context, p: dict, every: bool = True) -> Iterator[Measurement]:
    """Every segment's grade against its maximum (``suggest`` reads every segment's limit);
    ``every=False``: only the segments steeper than it (the rule's, :func:`measure_mls_steep`)."""
    base = mls_base(ctx, p)
    plain = plain_below_m(ctx, p)
    geometry = ctx.geometry
    bands, roundings, _, _ = rounding.segment_bounds(geometry)
    base_tiers = (Tier(base[0]),)  # the bound of every segment below the altitude steps
    for i, seg in enumerate(geometry.segments):
        g = 100 * seg.grade
        elevation = max(seg.start_elevation_m, seg.end_elevation_m)
        if elevation <= plain:
            tiers, why = base_tiers, base[1]
        else:
            limit, why = mls_limit(ctx, p, elevation, base)
            tiers = (Tier(limit),)
        if not every and abs(g) <= tiers[0].bound:  # at most the maximum: passed unmeasured
            continue
        yield Measurement(seg.start_m, seg.end_m, abs(g), tiers,
                          {"sign": "+" if g >= 0 else "-", "why": why}, uncertainty=bands[i], rounding=roundings[i])


def measure_mls_steep(ctx: Context, p: dict) -> Iterator[Measurement]:
    """MLS's measurements: the segments that may be too steep (the rule contract, ``spec``)."""
    return measure_mls(ctx, p, every=False)


def mls_notes(ctx: Context, p: dict) -> list[Phrase]:
    """Allowances asked for that do not apply; the altitude rule where the road is high."""
    notes = _allowances(ctx, p)[2]
    top = max((s.end_elevation_m for s in ctx.geometry.segments), default=0.0)
    top = max(top, ctx.geometry.pvis[0].elevation_m) if ctx.geometry.pvis else top
    if not p.get("altitude_steps_m") and p.get("altitude_reason") and top > p.get("altitude_note_above_m", math.inf):
        notes.append(Phrase("note_altitude", (top, p["altitude_reason"])))
    return notes


MLS = RuleSpec(
    code="MLS", family="grade", summary="Maximum grade: a segment steeper (either way) than the maximum for the speed",
    measures="grade magnitude", unit="%", comparison=MAX, func=measure_mls_steep,
    params={"max_grade_percent": SPEED_TABLE},
    lookup="the speed's column, plus the allowances asked for (--reconstruction, --justified-grade) where the "
           "ruleset gives them at that speed; the altitude reduction judged on the segment's higher end",
    optional={"altitude_steps_m": FLOAT_LIST, "altitude_reduction_percent": FLOAT_LIST,
              "altitude_floor_percent": FLOAT, "altitude_reason": STR, "altitude_note_above_m": FLOAT,
              "reconstruction_allowance_percent": FLOAT, "reconstruction_speeds_kmh": FLOAT_LIST,
              "justified_allowance_percent": FLOAT, "justified_speeds_kmh": FLOAT_LIST,
              "class4_altitude_m": FLOAT, "class4_max_grade_percent": FLOAT},
    summaries=("passing_speed",), notes=mls_notes,
    ranges={"max_grade_percent": GRADE, "altitude_steps_m": ALTITUDE,
            "altitude_reduction_percent": ALLOWANCE, "altitude_floor_percent": GRADE,
            "altitude_note_above_m": ALTITUDE, "reconstruction_allowance_percent": ALLOWANCE,
            "reconstruction_speeds_kmh": SPEED, "justified_allowance_percent": ALLOWANCE,
            "justified_speeds_kmh": SPEED, "class4_altitude_m": ALTITUDE,
            "class4_max_grade_percent": GRADE})


def lsl_grid(ctx: Context, p: dict):
    """The slope-length rows of the speed (LSL's table; LSL-SUM shares it)."""
    return grid(speed_value(p["max_length_m"], ctx.speed_kmh), speed_value(p["free_grade_percent"], ctx.speed_kmh))


def grade_text(grade_percent: float, near: tuple = ()) -> str:
    """A signed grade [%] with two decimals, or as many more as it takes to read apart from
    the grades [%] it is judged against (3.004 % is not "3.00 %" beside a 3 % free grade)."""
    text = f"{abs(grade_percent):.2f}"
    for other in near:
        if isinstance(other, (int, float)) and abs(abs(grade_percent) - other) > 1e-12:
            text = max(text, apart(abs(grade_percent), float(other))[0], key=len)
    return ("+" if grade_percent >= 0 else "-") + text


LSL_DECIMALS = 1  # the lengths' decimals in LSL's messages


def measure_lsl(ctx: Context, p: dict) -> Iterator[Measurement]:
    rows = lsl_grid(ctx, p)
    geometry = ctx.geometry
    _, _, bands, roundings = rounding.segment_bounds(geometry)
    for i, seg in enumerate(geometry.segments):
        g = 100 * seg.grade
        limit, how = slope_limit(rows, g, ctx.between_rows, ctx.beyond_last_row, ctx.tolerance)
        if limit is not None and seg.length_m > limit:  # at most the limit: passed unmeasured
            # A grade so far past the last row that the extrapolated length reaches 0 m (as
            # shown): no length of it is allowed, and the message says so (not "more than 0.0 m").
            yield Measurement(seg.start_m, seg.end_m, seg.length_m, (Tier(limit),),
                              partial(_lsl_words, g, how, ctx.speed_kmh), uncertainty=bands[i],
                              template="" if round(limit, LSL_DECIMALS) > 0 else "none", rounding=roundings[i])


def _lsl_words(g: float, how, speed_kmh: float) -> dict:
    """An LSL finding's params (worded only for a finding)."""
    return {"grade": grade_text(g, how.args), "how": how, "speed": f"{speed_kmh:g}"}


LSL = RuleSpec(
    code="LSL", family="grade", summary="Slope length: one grade longer than the limit for its steepness and the speed",
    measures="slope length (PVI to PVI, horizontal)", unit="m", comparison=MAX, func=measure_lsl,
    params={"max_length_m": SPEED_GRADE_TABLE, "free_grade_percent": SPEED_TABLE},
    lookup="the speed's rows by the look-up principle: a steeper grade never gets a longer length (a grade on a "
           "row takes it; up to free_grade_percent no limit; between rows the between_rows policy; past the "
           "last row the beyond_last_row policy)",
    decimals=LSL_DECIMALS, precision=1.0, summaries=("passing_speed", "longest_steep"),
    ranges={"max_length_m": LENGTH, "free_grade_percent": ALLOWANCE})


def measure_min_len(ctx: Context, p: dict) -> Iterator[Measurement]:
    tiers = (Tier(float(speed_value(p["min_length_m"], ctx.speed_kmh))),)  # one bound for every segment
    segs = ctx.geometry.segments
    ends = not p.get("include_end_segments", False)
    _, _, bands, roundings = rounding.segment_bounds(ctx.geometry)
    for i, seg in enumerate(segs):
        if ends and (i == 0 or i == len(segs) - 1) or seg.length_m >= tiers[0].bound:  # long enough: passed
            continue
        yield Measurement(seg.start_m, seg.end_m, seg.length_m, tiers, partial(_min_len_words, ctx, seg),
                          uncertainty=bands[i], rounding=roundings[i])


def _min_len_words(ctx: Context, seg) -> dict:
    return {"grade": f"{100 * seg.grade:+.2f}", "from": ctx.stationing.show(seg.start_m), "to": ctx.stationing.show(seg.end_m),
            "speed": f"{ctx.speed_kmh:g}"}


MIN_LEN = RuleSpec(
    code="MIN-LEN", family="grade", summary="Minimum slope length: an interior grade shorter than the minimum for the speed",
    measures="slope length (PVI to PVI, horizontal)", unit="m", comparison=MIN, func=measure_min_len,
    params={"min_length_m": SPEED_TABLE},
    lookup="the speed's column; the first and last segments end where the file ends and are checked only with "
           "include_end_segments", decimals=1, precision=1.0, optional={"include_end_segments": BOOL},
    ranges={"min_length_m": LENGTH})


def measure_drain(ctx: Context, p: dict) -> Iterator[Measurement]:
    tiers = (Tier(p["min_grade_percent"]),)  # one bound for every segment
    bands, roundings, _, _ = rounding.segment_bounds(ctx.geometry)
    for i, seg in enumerate(ctx.geometry.segments):
        g = 100 * seg.grade
        if abs(g) >= tiers[0].bound:  # steep enough to drain: passed unmeasured (spec's contract)
            continue
        yield Measurement(seg.start_m, seg.end_m, abs(g), tiers, {"sign": "+" if g >= 0 else "-"},
                          uncertainty=bands[i], rounding=roundings[i])


DRAIN = RuleSpec(
    code="DRAIN", family="grade", summary="Drainage: a grade flatter than the minimum (cuts, low fills, poorly drained sections)",
    measures="grade magnitude", unit="%", comparison=MIN, func=measure_drain, params={"min_grade_percent": FLOAT},
    lookup="one value for every speed",
    ranges={"min_grade_percent": GRADE})
