"""Both lines of evidence on a finding: what the table rule says and what the simulated vehicle did.

A ruleset that runs a vehicle judges a grade twice: by its tables (MLS, LSL, LSL-SUM) and by the
simulated speed of the vehicle (IVL, MVL). Each finding of either kind gets the interface's
``simulated`` block, ``{"vehicle", "direction", "min_speed_kmh", "loss_kmh", "agrees"}``:

* MLS, LSL, LSL-SUM (table findings): the run in the direction in which the stretch is a climb
  (where its end is higher than its start; LSL-SUM names its direction). A level stretch takes the
  direction with the larger loss. A descent is not where a table limit bites, and the other
  direction may still be slow there from an earlier climb, which would credit the stretch with
  a loss it did not cause. ``min_speed_kmh`` is the lowest simulated speed on the stretch,
  ``loss_kmh`` the operating speed less it. ``agrees``: the vehicle falls below the IVL bound on
  an LSL/LSL-SUM stretch, below the MVL bound on an MLS stretch (the table says the grade is too
  long / too steep, so they agree exactly when the simulation says so too).
* IVL, MVL (simulation findings): the finding's own run and stretch; ``agrees``: a table finding
  (MLS, LSL or LSL-SUM for the IVL; MLS for the MVL, the paper's MLS being where the steady
  speed reaches the MVL bound) overlaps the stretch and is a climb in the finding's direction.

Other findings carry no block. Pure functions; no thresholds of their own: the IVL and MVL
bounds come from the ruleset's IVL/MVL rules (``rules.speed.thresholds_kmh``).
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right

from ..model import Finding, Geometry, SpeedTrace
from ..phrasebook import BOOK, say

TABLE_CODES = ("MLS", "LSL", "LSL-SUM")
SPEED_CODES = ("IVL", "MVL")
#: the simulation rule each table rule is compared with, and the table rules each simulation rule is
BOUND_OF = {"MLS": "MVL", "LSL": "IVL", "LSL-SUM": "IVL"}
TABLES_FOR = {"IVL": ("MLS", "LSL", "LSL-SUM"), "MVL": ("MLS",)}


def thresholds(ruleset, speed_kmh: float) -> dict[str, float]:
    """The speeds [km/h] below which the IVL and MVL rules of the ruleset report (enabled or not)."""
    from .registry import speed_thresholds_kmh

    return speed_thresholds_kmh(ruleset, speed_kmh)


#: Per trace, its samples in ascending stations (a reverse run's reversed), and per geometry its
#: pieces' starts, made once for all the findings of a profile (keyed by identity; the value
#: holds the object, so an id is never taken for another's).
_MEMO: dict[int, tuple] = {}


def _memo(obj, make):
    hit = _MEMO.get(id(obj))
    if hit is None or hit[0] is not obj:
        if len(_MEMO) > 64:
            _MEMO.clear()
        hit = _MEMO[id(obj)] = (obj, make(obj))
    return hit[1]


def _ascending(trace: SpeedTrace) -> tuple[list[float], list[float]]:
    xs, vs = list(trace.station_m), list(trace.speed_kmh)
    return (xs[::-1], vs[::-1]) if xs and xs[-1] < xs[0] else (xs, vs)


def speed_at(trace: SpeedTrace, station_m: float) -> float:
    """The simulated speed [km/h] at a station, linear between samples (clamped to the run)."""
    xs, vs = _memo(trace, _ascending)
    i = bisect_left(xs, station_m)
    if i <= 0:
        return vs[0]
    if i >= len(xs):
        return vs[-1]
    x0, x1 = xs[i - 1], xs[i]
    f = 0.0 if x1 == x0 else (station_m - x0) / (x1 - x0)
    return vs[i - 1] + f * (vs[i] - vs[i - 1])


def min_speed_on(trace: SpeedTrace, start_m: float, end_m: float) -> float:
    """The lowest simulated speed [km/h] on [start_m, end_m]: every sample within and both ends."""
    lo, hi = min(start_m, end_m), max(start_m, end_m)
    xs, vs = _memo(trace, _ascending)
    i, j = bisect_left(xs, lo), bisect_right(xs, hi)
    ends = min(speed_at(trace, lo), speed_at(trace, hi))
    return min(ends, min(vs[i:j])) if i < j else ends


def elevation_at(geometry: Geometry, station_m: float) -> float:
    """The elevation [m] of the grade line at a station (its pieces), clamped to the profile."""
    pieces = geometry.pieces
    starts = _memo(geometry, lambda g: [p.start_m for p in g.pieces])
    pc = pieces[max(0, min(bisect_right(starts, station_m) - 1, len(pieces) - 1))]
    x = min(max(station_m, pc.start_m), pc.end_m)
    return pc.elevation_at(x)


def climb_direction(f: Finding, geometry: Geometry | None) -> str | None:
    """The direction in which a table finding's stretch is a climb; None when it is level."""
    if f.direction in ("forward", "reverse"):
        return f.direction
    if geometry is None or not geometry.pieces:
        return None
    rise = elevation_at(geometry, f.end_m) - elevation_at(geometry, f.start_m)
    if rise > 0:
        return "forward"
    if rise < 0:
        return "reverse"
    return None


def block(trace: SpeedTrace, start_m: float, end_m: float, agrees: bool) -> dict:
    """The interface's ``simulated`` block for one run over one stretch."""
    return _block(trace, min_speed_on(trace, start_m, end_m), agrees)


def _block(trace: SpeedTrace, vmin: float, agrees: bool) -> dict:
    """:func:`block` with the stretch's lowest speed known already."""
    return {"vehicle": trace.vehicle, "direction": trace.direction, "min_speed_kmh": vmin,
            "loss_kmh": trace.entry_speed_kmh - vmin, "agrees": bool(agrees)}


def table_evidence(f: Finding, traces: dict[str, SpeedTrace], bounds: dict[str, float],
                   geometry: Geometry | None, direction: str | None | bool = False) -> dict | None:
    """The block of an MLS/LSL/LSL-SUM finding: the climbing run (or the worse one when level).
    ``direction``: the finding's :func:`climb_direction` where the caller has it (False: not)."""
    bound = bounds.get(BOUND_OF[f.code])
    if bound is None or not traces:
        return None
    if direction is False:
        direction = climb_direction(f, geometry)
    if direction is None:
        candidates = list(traces.values())
    elif direction in traces:
        candidates = [traces[direction]]
    else:
        return None  # the climbing direction was not simulated
    # Each run's lowest speed on the stretch once; the first of the lowest, as min() with a key.
    vmin, trace = min(((min_speed_on(t, f.start_m, f.end_m), t) for t in candidates), key=_first)
    return _block(trace, vmin, vmin < bound)


def _first(pair: tuple):
    return pair[0]


def _overlaps(a: Finding, b: Finding) -> bool:
    return min(a.end_m, b.end_m) - max(a.start_m, b.start_m) > 1e-6


def speed_evidence(f: Finding, traces: dict[str, SpeedTrace], table: list[tuple[Finding, str | None]]) -> dict | None:
    """The block of an IVL/MVL finding: its own run; agrees when a table finding of the kind
    that stands for it overlaps the stretch, climbing in the finding's direction."""
    trace = traces.get(f.direction or "")
    if trace is None:
        return None
    flagged = any(t.code in TABLES_FOR[f.code] and _overlaps(t, f) and d in (None, f.direction)
                  for t, d in table)
    return block(trace, f.start_m, f.end_m, flagged)


def attach(findings, traces, ruleset, speed_kmh: float, geometry: Geometry | None = None) -> list[Finding]:
    """The findings with the ``simulated`` block set on the table and simulation findings
    (``Finding.simulated``); unchanged when nothing was simulated or the ruleset has no table
    for the speed (then there is nothing for the simulation to agree with)."""
    findings = list(findings)
    if not traces or not ruleset.has_speed(speed_kmh):
        return findings  # nothing simulated, or no table at this speed (`simulate` at any speed)
    runs = {t.direction: t for t in traces}
    bounds = thresholds(ruleset, speed_kmh)
    table = [(f, climb_direction(f, geometry)) for f in findings if f.code in TABLE_CODES]
    directions = iter([d for _, d in table])  # the table findings' in their order, found once
    out = []
    for f in findings:
        if f.code in TABLE_CODES:
            sim = table_evidence(f, runs, bounds, geometry, next(directions))
        elif f.code in SPEED_CODES:
            sim = speed_evidence(f, runs, table)
        else:
            sim = None
        out.append(f._replace(simulated=sim) if sim is not None else f)
    return out


def disagrees(f: Finding) -> bool:
    """The finding's two lines of evidence disagree (its block says ``agrees: false``)."""
    return f.simulated is not None and not f.simulated.get("agrees", True)


def _direction(d: str, lang: str) -> str:
    key = "word.direction." + d
    return say(key, lang) if key in BOOK else d


def describe(f: Finding, lang: str = "en") -> str:
    """The simulation's side of a finding in words, for the text line and the workbook:
    "simulated: a loss of 6.3 km/h (jinlong-xmq6801g forward, lowest 33.7 km/h), within the IVL
    — the table is stricter here" (仿真：降速 6.3 km/h…); "" without a block."""
    s = f.simulated
    if not s:
        return ""
    loss = f"{s['loss_kmh']:.1f}"
    # a loss, not a speed: "a loss of 6.3 km/h" (降速), "no speed loss" where it was held. "Table"
    # is the ruleset's tabulated limits (the standard's or the paper's Table 3): 表列限值, never 规范表.
    loss = say("evidence.loss", lang, loss=loss) if float(loss) > 0 else say("evidence.no_loss", lang)
    head = say("evidence.head", lang, loss=loss, vehicle=s["vehicle"],
               direction=_direction(s["direction"], lang), lowest=f"{s['min_speed_kmh']:.1f}")
    if f.code in TABLE_CODES:
        return say("evidence." + ("beyond" if s["agrees"] else "within"), lang, head=head, bound=BOUND_OF[f.code])
    return say("evidence." + ("flagged" if s["agrees"] else "unflagged"), lang, head=head)
