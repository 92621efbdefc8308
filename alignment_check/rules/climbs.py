"""Climb rules: consecutive steep grades (LSL-SUM) and the average grade of long climbs (AVG).

A climb is judged in the direction of travel, so each profile is read both ways. Grades,
lengths and relief grades are compared with the ruleset's tolerance, as every limit is.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Iterator
from functools import partial
from itertools import groupby
from operator import itemgetter

from ..numbers import apart
from . import fitted
from .phrases import Phrase
from .grade import LSL, lsl_grid
from .lookup import slope_limit, speed_value
from .spec import FLOAT, FLOAT_LIST, MAX, SPEED_GRADE_TABLE, SPEED_TABLE, Context, Measurement, RuleSpec, Tier
from .spec import ALLOWANCE, GRADE, LENGTH, NON_NEGATIVE, ROAD_CLASS  # the parameters' ranges

DIRECTIONS = (("forward", 1.0), ("reverse", -1.0))


def climbs(segments, relief_max: float, relief_min_m: float, direction: str, tolerance: float = 0.0):
    """Continuous climbs in one direction of travel, as lists of segment indexes.

    A climb ends at a relief grade: one whose grade in the direction of travel is at most
    ``relief_max`` [fraction] and which is at least ``relief_min_m`` long, both at the
    ruleset's ``tolerance`` (3.0000000001 % is 3 %; 99.99999999999994 m is 100 m). A gentler
    but too-short grade does not end it.
    """
    n = len(segments)
    order, sign = (range(n), 1.0) if direction == "forward" else (range(n - 1, -1, -1), -1.0)
    g_max = relief_max * (1 + tolerance)
    l_min = relief_min_m * (1 - tolerance)
    out: list[list[int]] = []
    cur: list[int] = []
    for i in order:
        if sign * segments[i].grade <= g_max and segments[i].length_m >= l_min:
            if cur:
                out.append(cur)
            cur = []
        else:
            cur.append(i)
    if cur:
        out.append(cur)
    return out


def _climb_shares(ctx: Context, rows, climb, sign, forbidden: list | None = None,
                  mls_percent: float | None = None):
    """(segment, grade %, share L/Lmax, share uncertainty) of each steep grade of a climb. A
    grade past the maximum grade ``mls_percent`` (its MLS error reports it) is counted at the
    maximum — the least the MLS asks of it — and added to ``forbidden`` as (segment, grade %,
    the maximum); without a maximum, one of which no length is allowed has no share."""
    segs = ctx.geometry.segments
    out = []
    for i in climb:
        g = 100 * sign * segs[i].grade
        if g <= 0:
            continue
        limit, _ = slope_limit(rows, g, ctx.between_rows, ctx.beyond_last_row, ctx.tolerance)
        # No limit; or a limit extrapolated to 0 m (no length of the grade is allowed: its MLS
        # error reports it), which has no share to add: the sum's words say it was left out.
        # A grade past the maximum counts at the maximum: the least its MLS error asks of it
        # (its own length limit, extrapolated past the maximum, is not judged: rules.run).
        if mls_percent is not None and g > mls_percent * (1 + ctx.tolerance):
            at_max, _ = slope_limit(rows, mls_percent, ctx.between_rows, ctx.beyond_last_row, ctx.tolerance)
            if at_max is not None and at_max >= LSL.precision:
                if forbidden is not None:
                    forbidden.append((i, g, mls_percent))
                u = fitted.length(ctx.geometry, i)
                out.append((i, mls_percent, segs[i].length_m / at_max, None if u is None else u / at_max))
                continue
        if limit is None or limit < LSL.precision:
            if limit is not None and forbidden is not None:
                forbidden.append((i, g, None))
            continue
        u = fitted.length(ctx.geometry, i)
        out.append((i, g, segs[i].length_m / limit, None if u is None else u / limit))
    return out


def _lsl_sum_words(ctx: Context, shares, lo: float, hi: float, direction: str, total: float,
                   forbidden: tuple = ()) -> dict:
    """The words of a climb's LSL-SUM finding: its parts, and the segment where the sum passes 1."""
    segs = ctx.geometry.segments
    run, at = 0.0, shares[-1][0]
    # one decimal more than the total shows, so that the parts visibly add up to it
    d = len(apart(total, 1.0, 2, 5)[0].split(".")[1]) + 1
    for i, _, s, _ in shares:
        run += s
        if run > 1:
            at = i
            break
    return {"direction": Phrase(direction), "from": ctx.stationing.show(lo), "to": ctx.stationing.show(hi),
            "parts": " + ".join(f"{g:.2f} %×{segs[i].length_m:.1f} m→{s:.{d}f}" for i, g, s, _ in shares),
            "at_from": ctx.stationing.show(segs[at].start_m), "at_to": ctx.stationing.show(segs[at].end_m),
            "speed": f"{ctx.speed_kmh:g}",
            "left": _left_out(segs, forbidden)}


def _left_out(segs, forbidden) -> Phrase | str:
    """What the sum says of the grades of which no length is allowed: counted at the maximum
    grade (a fix must at least bring them to it), or left out where the ruleset has none."""
    at_max = [(i, g, m) for i, g, m in forbidden if m is not None]
    left = [(i, g) for i, g, m in forbidden if m is None]
    parts = []
    if at_max:
        parts.append(Phrase("sum_at_max", (", ".join(f"{g:.2f} %×{segs[i].length_m:.1f} m"
                                                     for i, g, _ in at_max), f"{at_max[0][2]:g}")))
    if left:
        parts.append(Phrase("sum_left_out", (", ".join(f"{g:.2f} %×{segs[i].length_m:.1f} m"
                                                       for i, g in left),)))
    return parts[0] if len(parts) == 1 else (Phrase("sum_both", tuple(parts)) if parts else "")


def _lsl_sum(ctx: Context, climb: list[int], shares, direction: str, forbidden: tuple = ()) -> Measurement:
    """One climb's sum of shares, over the stations the climb spans (worded only if it fails)."""
    segs = ctx.geometry.segments
    total = sum(s for _, _, s, _ in shares)
    lo = min(segs[i].start_m for i in climb)
    hi = max(segs[i].end_m for i in climb)
    # The shares' uncertainties are all known (fitted values) or all None (a PVI file).
    u = None if ctx.geometry.fit_errors is None else sum(u for *_, u in shares)
    return Measurement(lo, hi, total, (Tier(1.0),),
                       partial(_lsl_sum_words, ctx, shares, lo, hi, direction, total, forbidden), direction, u)


def measure_lsl_sum(ctx: Context, p: dict) -> Iterator[Measurement]:
    rows = lsl_grid(ctx, p)
    relief_min = float(speed_value(p["relief_min_length_m"], ctx.speed_kmh))
    segs = ctx.geometry.segments
    mls = float(speed_value(p["max_grade_percent"], ctx.speed_kmh)) if "max_grade_percent" in p else None
    for direction, sign in DIRECTIONS:
        for climb in climbs(segs, p["relief_max_grade_percent"] / 100, relief_min, direction, ctx.tolerance):
            forbidden: list = []
            shares = _climb_shares(ctx, rows, climb, sign, forbidden, mls)
            if len(shares) >= 2:  # a single grade over its own limit is LSL's
                yield _lsl_sum(ctx, climb, shares, direction, tuple(forbidden))


LSL_SUM = RuleSpec(
    code="LSL-SUM", family="climbs", summary="Consecutive steep grades: Σ Lᵢ/Lmax,ᵢ ≤ 1 across a continuous climb, in each direction",
    measures="sum of each steep grade's length as a share of its own limit", unit="share", comparison=MAX, func=measure_lsl_sum,
    params={"max_length_m": SPEED_GRADE_TABLE, "free_grade_percent": SPEED_TABLE, "relief_max_grade_percent": FLOAT,
     "relief_min_length_m": SPEED_TABLE}, optional={"max_grade_percent": SPEED_TABLE},
    lookup="each steep grade's limit by LSL's look-up principle; a relief grade (at most relief_max_grade_percent "
           "and at least relief_min_length_m long) ends the climb; reported where two or more steep grades "
           "together pass 1; a grade of which no length is allowed is counted at the maximum grade (MLS's "
           "max_grade_percent, shared)", precision=0.01,
    shared={"max_length_m": "LSL", "free_grade_percent": "LSL", "max_grade_percent": "MLS"},
    ranges={"max_length_m": LENGTH, "free_grade_percent": ALLOWANCE,
            "relief_max_grade_percent": GRADE, "relief_min_length_m": LENGTH,
            "max_grade_percent": GRADE})


def _sign_blocks(segments) -> list[tuple[int, list[int]]]:
    """(sign, indexes) of the maximal stretches of segments of one grade sign (+1, -1; 0 flat)."""
    signs = [(s.grade > 0) - (s.grade < 0) for s in segments]
    return [(sign, [i for i, _ in block]) for sign, block in groupby(enumerate(signs), key=itemgetter(1))]


def _next_of_sign(blocks, k: int, sign: int) -> tuple[int, list[int]]:
    """The next block of ``sign`` after block ``k`` (``len(blocks)``: none), and the segment
    indexes between them."""
    j, gap = k + 1, []
    while j < len(blocks) and blocks[j][0] != sign:
        gap += blocks[j][1]
        j += 1
    return j, gap


def _run_from(segments, blocks, k: int, short_m: float) -> tuple[int, list[int], list[int]]:
    """The run that starts at block ``k``, joined across gaps no longer than ``short_m``: (its
    last block, its segment indexes, its counter-grade indexes)."""
    sign = blocks[k][0]
    members: list[int] = list(blocks[k][1])
    counter: list[int] = []
    while True:
        j, gap = _next_of_sign(blocks, k, sign)
        if j == len(blocks) or sum(segments[i].length_m for i in gap) > short_m:
            return k, members, counter
        counter += gap
        members += gap + blocks[j][1]
        k = j


def runs(segments, min_length_m: float, tolerance: float) -> list[tuple[list[int], list[int]]]:
    """Continuous climbs and descents: (segment indexes, counter-grade indexes) of each.

    Segments of one sign make a run; a stretch of the other sign or flat that is no longer than
    the minimum slope length (with the tolerance) between two runs of the same sign does not
    end the run, and is listed with it: shorter, it is no slope by the standard's own measure;
    at the least length the standard allows a slope, it relieves no long climb (JTG 40 km/h:
    120 m at -0.3 % inside a 5 km climb).

    The climbs and the descents are found each on their own, so that a short counter-grade
    inside a climb may also begin or end a descent: read from either end the road has the same
    runs (found one after the other, a climb that took a short dip as its counter-grade left
    the descent after it without that dip, and the profile reversed had another run).
    """
    blocks = _sign_blocks(segments)
    short = min_length_m * (1 + tolerance)
    out: list[tuple[list[int], list[int]]] = []
    for sign in (1, -1):
        k = 0
        while k < len(blocks):
            if blocks[k][0] == sign:
                k, members, counter = _run_from(segments, blocks, k, short)
                out.append((members, counter))
            k += 1
    return sorted(out, key=lambda r: r[0][0])


def _window_starts(xs: list[float], w: float) -> list[float]:
    """The starts [m] of the ``w`` m windows over the stations ``xs`` that begin or end at one of
    them, in order: the largest difference over a window of a piecewise-linear line starts or
    ends at a vertex."""
    return sorted({x for x in xs if x + w <= xs[-1]} | {x - w for x in xs if x - w >= xs[0]})


def _window(segs, run, w):
    """The ``w`` m window of a run with the largest height difference: (start [m], average %)."""
    b = segs[run[-1]]
    xs = [segs[i].start_m for i in run] + [b.end_m]
    zs = [segs[i].start_elevation_m for i in run] + [b.end_elevation_m]

    def z(x):
        j = min(max(bisect_left(xs, x), 1), len(xs) - 1)
        x0, x1 = xs[j - 1], xs[j]
        return zs[j - 1] + (zs[j] - zs[j - 1]) * (x - x0) / (x1 - x0)

    starts = _window_starts(xs, w)
    rise = [abs(z(s0 + w) - z(s0)) for s0 in starts]
    top = max(rise)
    # Among windows that rise alike (a constant grade: all of them) the first in stationing,
    # so that float noise does not move the window.
    best = next(s0 for s0, r in zip(starts, rise) if r >= top * (1 - 1e-9))
    return best, 100 * top / w


def _counter_words(ctx: Context, segs, counter):
    if not counter:
        return ""
    return Phrase("counter", (", ".join(f"{ctx.stationing.show(segs[i].start_m)}–{ctx.stationing.show(segs[i].end_m)} {100 * segs[i].grade:+.2f} %"
                                        for i in counter),))


def _avg_limit(p: dict, height_m: float, tolerance: float) -> float | None:
    """The average grade [%] a height difference [m] allows (None: below the first step).

    A height at a step (within the tolerance) takes the step's limit, the stricter reading of
    "200-500 m ≤ 5.5 %; > 500 m ≤ 5 %": 200 m is judged, and 500 m gets the 5 %."""
    limit = None
    for h, lim in zip(p["height_steps_m"], p["max_average_percent"]):
        if height_m >= h * (1 - tolerance):
            limit = lim
    return limit


def _class_note(ctx: Context, p: dict) -> tuple[bool, str | Phrase]:
    """Whether AVG applies to the road class asked for, and the note where none was asked for:
    the rule is for the classes it names only, so without a class its averages are measured and
    shown, not judged (notes, never errors; ``--road-class`` judges them)."""
    road_class = ctx.options.get("road_class")
    classes = [int(c) for c in p["road_classes"]]
    if road_class is None:
        return True, Phrase("no_class", (", ".join(map(str, classes)),))
    return road_class in classes, ""


def _run_averages(ctx: Context, p: dict, run: list[int], counter: list[int], note) -> Iterator[Measurement]:
    """A run's average grade against its height difference's step, and its steepest window."""
    segs = ctx.geometry.segments
    w = p["window_m"]
    a, b = segs[run[0]], segs[run[-1]]
    height = abs(b.end_elevation_m - a.start_elevation_m)
    length = b.end_m - a.start_m
    words = {"kind": Phrase("climb" if a.grade > 0 else "descent"), "counter": _counter_words(ctx, segs, counter),
             "note": note}
    limit = _avg_limit(p, height, ctx.tolerance)
    if limit is not None:
        yield Measurement(a.start_m, b.end_m, 100 * height / length, (Tier(limit),),
                          {**words, "height": f"{height:.0f}", "length": f"{length:.0f}"},
                          uncertainty=fitted.average(ctx.geometry, length), judged=not note)
    if length >= w * (1 - ctx.tolerance) and height > p["window_min_height_m"]:
        span = min(w, length)  # a run within the tolerance of the window is measured whole
        start, avg = _window(segs, run, span)
        yield Measurement(start, start + span, avg, (Tier(p["window_max_percent"]),),
                          {**words, "window": f"{w:g}", "from": ctx.stationing.show(start)},
                          uncertainty=fitted.average(ctx.geometry, w), template="window", judged=not note)


def measure_avg(ctx: Context, p: dict) -> Iterator[Measurement]:
    applies, note = _class_note(ctx, p)
    if not applies:
        return
    min_len = float(speed_value(p["min_length_m"], ctx.speed_kmh))
    for run, counter in runs(ctx.geometry.segments, min_len, ctx.tolerance):
        yield from _run_averages(ctx, p, run, counter, note)


AVG = RuleSpec(
    code="AVG", family="climbs", summary="Average grade of a long continuous climb or descent, and of any window of it",
    measures="average grade (height difference / length)", unit="%", comparison=MAX, func=measure_avg,
    params={"height_steps_m": FLOAT_LIST, "max_average_percent": FLOAT_LIST, "window_m": FLOAT, "window_max_percent": FLOAT,
     "window_min_height_m": FLOAT, "road_classes": FLOAT_LIST, "min_length_m": SPEED_TABLE},
    lookup="the height difference's step (height_steps_m → max_average_percent); the window applies to climbs "
           "at least window_m long whose height difference exceeds window_min_height_m; a counter-grade no longer "
           "than the minimum slope length (MIN-LEN's table) does not end a climb",
    shared={"min_length_m": "MIN-LEN"},
    ranges={"height_steps_m": LENGTH, "max_average_percent": GRADE, "window_m": LENGTH,
            "window_max_percent": GRADE, "window_min_height_m": NON_NEGATIVE,
            "road_classes": ROAD_CLASS, "min_length_m": LENGTH})
