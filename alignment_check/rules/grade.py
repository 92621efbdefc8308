"""Grade rules: maximum grade (MLS), slope length (LSL), minimum slope length (MIN-LEN).

Grades are checked by magnitude: roads carry traffic both ways, so a descent in the
direction of stationing is a climb for the other direction.
"""

from __future__ import annotations

import math
from bisect import bisect_left
from collections.abc import Iterator

from ..model import Finding
from ..numbers import apart
from . import BOOL, FLOAT, SPEED_GRADE_TABLE, SPEED_TABLE, Context, rule
from ._tables import grade_limit, grid, speed_value


def _finding(code, p, seg, value, limit, unit, message, start=None, end=None):
    return Finding(code, p["severity"], seg.start_m if start is None else start, seg.end_m if end is None else end,
                   value, limit, unit, p["clause"], message)


def _mls_base(ctx: Context, p: dict, explain: bool) -> tuple[float, str]:
    """The maximum grade [%] for the speed, with the reconstruction allowance (no altitude yet)."""
    base = float(speed_value(p["max_grade_percent"], ctx.speed_kmh))
    limit, why = base, (f"{base:g} % at {ctx.speed_kmh:g} km/h" if explain else "")
    if ctx.options.get("reconstruction") and "reconstruction_allowance_percent" in p:
        speeds = [int(s) for s in p.get("reconstruction_speeds_kmh", [])]
        if int(round(ctx.speed_kmh)) in speeds:
            limit += p["reconstruction_allowance_percent"]
            if explain:
                why += f" + {p['reconstruction_allowance_percent']:g} % reconstruction allowance"
    return limit, why


def mls_limit(ctx: Context, p: dict, elevation_m: float, explain: bool = True,
              base: tuple[float, str] | None = None) -> tuple[float, str]:
    """The maximum grade [%] at one place, with the altitude reduction and reconstruction allowance.

    ``explain=False`` skips the wording (``""``): the rule words only the places that fail.
    ``base``: ``_mls_base`` for this speed, when the caller has it already.
    """
    limit, why = base if base is not None else _mls_base(ctx, p, explain)
    road_class = ctx.options.get("road_class")
    if road_class == 4 and "class4_altitude_m" in p and elevation_m > p["class4_altitude_m"]:
        if limit > p["class4_max_grade_percent"]:
            limit = p["class4_max_grade_percent"]
            if explain:
                why += f", class-4 road above {p['class4_altitude_m']:g} m: at most {limit:g} %"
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
            if explain:
                why += (f", reduced by {reduction:g} % for altitude {elevation_m:.0f} m "
                        f"(> {max(h for h in steps if elevation_m > h):g} m)"
                        f"{'; not below ' + format(floor, 'g') + ' %' if reduced > limit - reduction else ''}")
            limit = reduced
    return limit, why


def _mls_plain_below_m(ctx: Context, p: dict) -> float:
    """The elevation [m] up to which :func:`mls_limit` is its base (no altitude or class-4 cut)."""
    heights = list(p.get("altitude_steps_m") or ())
    if ctx.options.get("road_class") == 4 and "class4_altitude_m" in p:
        heights.append(p["class4_altitude_m"])
    return min(heights, default=math.inf)


@rule("MLS", {"max_grade_percent": SPEED_TABLE},
      optional={"altitude_steps_m": "float_list", "altitude_reduction_percent": "float_list",
                "altitude_floor_percent": FLOAT, "reconstruction_allowance_percent": FLOAT,
                "reconstruction_speeds_kmh": "float_list", "class4_altitude_m": FLOAT,
                "class4_max_grade_percent": FLOAT})
def check_mls(ctx: Context, p: dict) -> Iterator[Finding]:
    """Maximum grade: a segment steeper (either way) than the maximum for the speed.

    Parameters: ``max_grade_percent`` [%] per speed; optionally the altitude reduction
    (``altitude_steps_m`` [m], ``altitude_reduction_percent`` [%], ``altitude_floor_percent``
    [%]) judged on the segment's highest PVI, and the reconstruction allowance [%] for
    ``reconstruction_speeds_kmh`` when ``--reconstruction`` is given.
    Pass: 6.0 % at 60 km/h under JTG (max 6 %). Fail: 6.5 % at 60 km/h.
    """
    res = 100 * ctx.grade_resolution
    base = _mls_base(ctx, p, False)
    plain_below_m = _mls_plain_below_m(ctx, p)
    for seg in ctx.geometry.segments:
        g = 100 * seg.grade
        elevation = max(seg.start_elevation_m, seg.end_elevation_m)
        limit = base[0] if elevation <= plain_below_m else mls_limit(ctx, p, elevation, False, base)[0]
        if abs(g) > limit + res:
            why = mls_limit(ctx, p, elevation)[1]
            yield _finding("MLS", p, seg, abs(g), limit, "%", f"grade {g:+.2f} % steeper than the maximum {limit:.2f} % ({why})")


@rule("LSL", {"max_length_m": SPEED_GRADE_TABLE})
def check_lsl(ctx: Context, p: dict) -> Iterator[Finding]:
    """Slope length: one grade longer than the limit for its steepness and the speed.

    Parameters: ``max_length_m`` [m] per speed and whole-percent grade; grades between rows
    follow the ruleset's ``between_rows`` policy. Pass: 6 % × 600 m at 60 km/h under JTG
    (limit 600 m). Fail: 6 % × 650 m.
    """
    rows = grid(speed_value(p["max_length_m"], ctx.speed_kmh))
    res = 100 * ctx.grade_resolution
    for seg in ctx.geometry.segments:
        g = 100 * seg.grade
        limit, _ = grade_limit(rows, g, ctx.between_rows, res, explain=False)
        if limit is not None and seg.length_m > limit + 1e-6:
            why = grade_limit(rows, g, ctx.between_rows, res)[1]
            length, _ = apart(seg.length_m, limit, 1, 3)
            yield _finding("LSL", p, seg, seg.length_m, limit, "m", f"slope {g:+.2f} % is {length} m long, "
                           f"more than {limit:g} m ({why}, {ctx.speed_kmh:g} km/h)")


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
            length, _ = apart(seg.length_m, limit, 1, 3)
            out.append(_finding("MIN-LEN", p, seg, seg.length_m, limit, "m",
                                f"slope {100 * seg.grade:+.2f} % between {ctx.k(seg.start_m)} and "
                                f"{ctx.k(seg.end_m)} is {length} m, shorter than the minimum "
                                f"{limit:g} m at {ctx.speed_kmh:g} km/h"))
    return out


def climbs(segments, relief_max: float, relief_min_m: float, direction: str):
    """Continuous climbs in one direction of travel, as lists of segment indexes.

    A climb is a run of segments; it ends at a relief grade: one whose grade in the direction
    of travel is at most ``relief_max`` [fraction] and which is at least ``relief_min_m`` long.
    A gentler but too-short grade does not end it.
    """
    order = range(len(segments)) if direction == "forward" else range(len(segments) - 1, -1, -1)
    sign = 1.0 if direction == "forward" else -1.0
    out, cur = [], []
    for i in order:
        g = sign * segments[i].grade
        if g <= relief_max and segments[i].length_m >= relief_min_m:
            if cur:
                out.append(cur)
            cur = []
        else:
            cur.append(i)
    if cur:
        out.append(cur)
    return out


@rule("LSL-SUM", {"max_length_m": SPEED_GRADE_TABLE, "relief_max_grade_percent": FLOAT,
                  "relief_min_length_m": SPEED_TABLE}, shared={"max_length_m": "LSL"})
def check_lsl_sum(ctx: Context, p: dict) -> list[Finding]:
    """Consecutive steep grades: Σ Lᵢ / Lmax,ᵢ ≤ 1 across a continuous climb, in each direction.

    ``max_length_m`` is the LSL rule's table unless the rule gives its own. Each steep grade (one
    with a length limit) counts its length as a share of its own limit; a
    relief grade (≤ ``relief_max_grade_percent`` [%] and at least ``relief_min_length_m`` [m])
    ends the climb. Reported where two or more steep grades together pass 1 (a single grade over
    its own limit is LSL). Pass at 30 km/h: 6 % × 300 m then 5 % × 400 m (0.43 + 0.44).
    Fail: 6 % × 400 m then 5 % × 900 m (0.57 + 1.00 = 1.57).
    """
    rows = grid(speed_value(p["max_length_m"], ctx.speed_kmh))
    relief_min = float(speed_value(p["relief_min_length_m"], ctx.speed_kmh))
    res = 100 * ctx.grade_resolution
    segs = ctx.geometry.segments
    out = []
    for direction in ("forward", "reverse"):
        sign = 1.0 if direction == "forward" else -1.0
        for climb in climbs(segs, p["relief_max_grade_percent"] / 100, relief_min, direction):
            shares, total, passed_at = [], 0.0, None
            for i in climb:
                g = 100 * sign * segs[i].grade
                if g <= 0:
                    continue
                limit, _ = grade_limit(rows, g, ctx.between_rows, res, explain=False)
                if limit is None:
                    continue
                share = segs[i].length_m / limit
                shares.append((i, g, share))
                total += share
                if passed_at is None and total > 1 + 1e-9:
                    passed_at = i
            if passed_at is None or len(shares) < 2:
                continue
            lo = min(segs[i].start_m for i in climb)
            hi = max(segs[i].end_m for i in climb)
            parts = " + ".join(f"{g:.2f} %×{segs[i].length_m:.0f} m→{s:.2f}" for i, g, s in shares)
            out.append(Finding("LSL-SUM", p["severity"], lo, hi, total, 1.0, "share", p["clause"],
                               f"{direction} climb {ctx.k(lo)}–{ctx.k(hi)}: Σ L/Lmax = {parts} = {total:.2f} > 1; "
                               f"passes 1 on the segment {ctx.k(segs[passed_at].start_m)}–{ctx.k(segs[passed_at].end_m)} "
                               f"({ctx.speed_kmh:g} km/h)", direction))
    return out


@rule("DRAIN", {"min_grade_percent": FLOAT})
def check_drain(ctx: Context, p: dict) -> list[Finding]:
    """Drainage: a grade flatter than ``min_grade_percent`` [%]; JTG requires it in cuts, low fills
    and poorly drained sections, which the file does not mark, so the finding is a warning to check.
    Pass: 0.5 %. Fail: 0.2 %.
    """
    out = []
    for seg in ctx.geometry.segments:
        g = 100 * seg.grade
        if abs(g) < p["min_grade_percent"] - 100 * ctx.grade_resolution:
            shown, _ = apart(abs(g), p["min_grade_percent"])
            out.append(_finding("DRAIN", p, seg, abs(g), p["min_grade_percent"], "%",
                                f"grade {'+' if g >= 0 else '-'}{shown} % is flatter than {p['min_grade_percent']:g} %: needs longitudinal "
                                "drainage where it lies in a cut, a low fill or a poorly drained section"))
    return out


@rule("AVG", {"height_steps_m": "float_list", "max_average_percent": "float_list", "window_m": FLOAT,
              "window_max_percent": FLOAT, "road_classes": "float_list"})
def check_avg(ctx: Context, p: dict) -> list[Finding]:
    """Average grade of a long continuous climb or descent (a run of segments of one sign).

    A height difference above ``height_steps_m[k]`` [m] allows at most ``max_average_percent[k]``
    [%]; any ``window_m`` [m] of it at most ``window_max_percent`` [%]. Applies to the
    ``road_classes`` (``--road-class``); when no class is given it is checked and says so.
    Pass: 250 m up at 5.0 % on average. Fail: 250 m up at 6.0 %.
    """
    road_class = ctx.options.get("road_class")
    classes = [int(c) for c in p["road_classes"]]
    if road_class is not None and road_class not in classes:
        return []
    note = "" if road_class is not None else f" (road class not given; the rule is for classes {', '.join(map(str, classes))})"
    segs = ctx.geometry.segments
    out = []
    runs, cur = [], []
    for i, s in enumerate(segs):
        if cur and (s.grade > 0) != (segs[cur[-1]].grade > 0) or s.grade == 0:
            if cur:
                runs.append(cur)
            cur = [] if s.grade == 0 else [i]
        else:
            cur.append(i)
    if cur:
        runs.append(cur)
    for run in runs:
        a, b = segs[run[0]], segs[run[-1]]
        height = abs(b.end_elevation_m - a.start_elevation_m)
        length = b.end_m - a.start_m
        avg = 100 * height / length
        limit = None
        for h, lim in zip(p["height_steps_m"], p["max_average_percent"]):
            if height > h:
                limit = lim
        kind = "climb" if a.grade > 0 else "descent"
        if limit is not None and avg > limit + 100 * ctx.grade_resolution:
            out.append(Finding("AVG", p["severity"], a.start_m, b.end_m, avg, limit, "%", p["clause"],
                               f"continuous {kind} of {height:.0f} m over {length:.0f} m averages {avg:.2f} % "
                               f"> {limit:g} %{note}"))
        w = p["window_m"]
        if length > w:
            xs = [segs[i].start_m for i in run] + [b.end_m]
            zs = [segs[i].start_elevation_m for i in run] + [b.end_elevation_m]

            def z(x):
                j = min(max(bisect_left(xs, x), 1), len(xs) - 1)  # x within [xs[j-1], xs[j]]
                x0, x1 = xs[j - 1], xs[j]
                return zs[j - 1] + (zs[j] - zs[j - 1]) * (x - x0) / (x1 - x0)

            starts = sorted({x for x in xs if x + w <= b.end_m} | {x - w for x in xs if x - w >= a.start_m})
            best = max(starts, key=lambda s0: abs(z(s0 + w) - z(s0)))
            wavg = 100 * abs(z(best + w) - z(best)) / w
            if wavg > p["window_max_percent"] + 100 * ctx.grade_resolution:
                out.append(Finding("AVG", p["severity"], best, best + w, wavg, p["window_max_percent"], "%", p["clause"],
                                   f"the {w:g} m of the {kind} from {ctx.k(best)} average {wavg:.2f} % > "
                                   f"{p['window_max_percent']:g} %{note}"))
    return out
