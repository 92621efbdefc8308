"""The plan as the plan-and-profile rules see it, and the composite grade on the exact geometry.

Horizontal curves: a run of consecutive arcs and spirals curving the same way (a spiral–arc–
spiral, a compound curve) is one horizontal curve; a line ends it, and so does a change of
sense (a reverse curve), whose meeting point is a plan reversal point. (Opposite curves with a
tangent between them have no reversal *point*: the tangent is.)

Composite grade (JTG D20-2017 §8.5): I = √(i_h² + i_z²), i_h the cross-fall, i_z the grade.
On every stretch where the grade line is one piece (the grade linear in the station: a
tangent, or a parabolic curve) and the cross-fall linear, I² on one side is a convex quadratic
in the station, so its stretches above a maximum or below a minimum are found exactly as the
roots of a quadratic, with no stepping; the largest value of a stretch is at a stretch's end or
a sub-stretch boundary (convexity), the smallest at a quadratic's vertex or an end.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from ..frozen import NamedTuple

from ..model import CrossFall, Piece, PlanElement

#: stretches that meet within this [m] are one
_JOIN_M = 1e-6


class HorizontalCurve(NamedTuple):
    """A run of same-sense arcs and spirals: its stretch [m], sense (+1 left, −1 right), smallest
    radius [m] (of its arcs; of its spirals' ends where it has no arc) and its elements."""

    start_m: float
    end_m: float
    sense: int
    radius_m: float
    elements: tuple[PlanElement, ...]

    @property
    def largest_radius_m(self) -> float:
        """The largest radius of its arcs [m] (a compound curve's two or more differ; its
        smallest where it has no arc)."""
        arcs = [abs(e.start_radius_m) for e in self.elements if e.kind == "arc" and e.start_radius_m]
        return max(arcs) if arcs else self.radius_m

    def arc_radii_over(self, start_m: float, end_m: float) -> list[float]:
        """The radii [m] of its arcs that overlap [start_m, end_m] (a vertical curve's stretch)."""
        return [abs(e.start_radius_m) for e in self.elements
                if e.kind == "arc" and e.start_radius_m and min(e.end_m, end_m) > max(e.start_m, start_m)]


def _sense(e: PlanElement) -> int:
    k = e.curvature_at((e.start_m + e.end_m) / 2)
    return 0 if e.kind == "line" or k == 0 else (1 if k > 0 else -1)


def horizontal_curves(plan: tuple[PlanElement, ...]) -> list[HorizontalCurve]:
    """The plan's horizontal curves in station order."""
    out = []
    for sense, group in itertools.groupby(plan, key=_sense):
        elements = tuple(group)
        if sense == 0:
            continue
        arcs = [abs(e.start_radius_m) for e in elements if e.kind == "arc" and e.start_radius_m]
        ends = [abs(r) for e in elements for r in (e.start_radius_m, e.end_radius_m) if r]
        out.append(HorizontalCurve(elements[0].start_m, elements[-1].end_m, sense, min(arcs or ends), elements))
    return out


def reversal_points(curves: list[HorizontalCurve]) -> list[tuple[float, HorizontalCurve, HorizontalCurve]]:
    """Where a curve meets one of the other sense directly: (station [m], before, after)."""
    return [(a.end_m, a, b) for a, b in itertools.pairwise(curves)
            if a.sense != b.sense and abs(b.start_m - a.end_m) <= 1e-3]


def element_at(plan: tuple[PlanElement, ...], station_m: float) -> PlanElement | None:
    """The plan element at a station (the later one at a joint), or None off the plan."""
    found = None
    for e in plan:
        if e.start_m <= station_m <= e.end_m:
            found = e
    return found


def curve_at(curves: list[HorizontalCurve], station_m: float) -> HorizontalCurve | None:
    return next((c for c in curves if c.start_m <= station_m <= c.end_m), None)


# -- the composite grade -----------------------------------------------------------------------

class Part(NamedTuple):
    """A stretch [a, b] with the grade and both cross-falls linear on it: each as (value at a,
    value at b), fractions."""

    a: float
    b: float
    grade: tuple[float, float]
    left: tuple[float, float]
    right: tuple[float, float]

    def squares(self, side: str) -> tuple[float, float, float]:
        """I² on one side as A·t² + B·t + C, t = (s − a)/(b − a)."""
        g0, g1 = self.grade
        c0, c1 = self.left if side == "left" else self.right
        dg, dc = g1 - g0, c1 - c0
        return dg * dg + dc * dc, 2 * (g0 * dg + c0 * dc), g0 * g0 + c0 * c0

    def at(self, side: str, s: float) -> float:
        """I on one side at a station of the part (a fraction)."""
        A, B, C = self.squares(side)
        t = 0.0 if self.b <= self.a else (s - self.a) / (self.b - self.a)
        return math.sqrt(max(0.0, (A * t + B) * t + C))


def parts(pieces: tuple[Piece, ...], runs: tuple[tuple[CrossFall, ...], ...]) -> list[Part]:
    """The stretches where the grade line and the cross-falls are known, cut where either
    changes its linear law (a piece's end, a cross-fall station)."""
    out = []
    for run in runs:
        for c0, c1 in itertools.pairwise(run):
            if c1.station_m <= c0.station_m:
                continue  # a step: two rows at one station
            for p in pieces:
                a, b = max(p.start_m, c0.station_m), min(p.end_m, c1.station_m)
                if b - a <= 1e-9:
                    continue
                out.append(Part(a, b, (p.grade_at(a), p.grade_at(b)), _linear(c0, c1, "left", a, b),
                                _linear(c0, c1, "right", a, b)))
    return sorted(out)


def _linear(c0: CrossFall, c1: CrossFall, side: str, a: float, b: float) -> tuple[float, float]:
    v0, v1 = (c0.left, c1.left) if side == "left" else (c0.right, c1.right)
    span = c1.station_m - c0.station_m
    return (v0 + (v1 - v0) * (a - c0.station_m) / span, v0 + (v1 - v0) * (b - c0.station_m) / span)


def _roots(A: float, B: float, C: float) -> tuple[float, float] | None:
    """The real roots (t1 ≤ t2) of A·t² + B·t + C = 0 with A ≥ 0, or None."""
    if A <= 1e-300:
        if abs(B) <= 1e-300:
            return None
        t = -C / B
        return (t, t)
    disc = B * B - 4 * A * C
    if disc < 0:
        return None
    q = -0.5 * (B + math.copysign(math.sqrt(disc), B))  # the stable form
    t1, t2 = (q / A, C / q) if q != 0 else (0.0, 0.0)
    return (min(t1, t2), max(t1, t2))


def _where(part: Part, side: str, level: float, above: bool) -> list[tuple[float, float]]:
    """The stretches of a part where I on one side is above (or below) ``level``."""
    A, B, C = part.squares(side)
    C -= level * level
    length = part.b - part.a
    f0 = C  # at t = 0
    roots = _roots(A, B, C)
    if A <= 1e-300:  # linear (or constant) in t
        if roots is None:
            inside = [(0.0, 1.0)] if ((f0 > 0) == above and f0 != 0) else []
        else:
            t = roots[0]
            inside = [(0.0, t), (t, 1.0)]
            inside = [(u, v) for u, v in inside if ((C + B * (u + v) / 2 > 0) == above)]
    elif roots is None:
        inside = [(0.0, 1.0)] if above else []
    elif above:
        inside = [(0.0, roots[0]), (roots[1], 1.0)]
    else:
        inside = [roots]
    out = []
    for u, v in inside:
        u, v = max(0.0, u), min(1.0, v)
        if v > u:
            out.append((part.a + u * length, part.a + v * length))
    return out


def stretches(all_parts: list[Part], level: float, above: bool) -> list[tuple[float, float, list[Part]]]:
    """The stretches where I on either side is above ``level`` (``above``) or below it, joined
    where they meet, each with the parts it runs over."""
    pieces = sorted((s, e, p) for p in all_parts for side in ("left", "right") for s, e in _where(p, side, level, above))
    merged: list[tuple[float, float, list[Part]]] = []
    for s, e, p in pieces:
        if merged and s <= merged[-1][1] + _JOIN_M:
            last = merged[-1]
            merged[-1] = (last[0], max(last[1], e), last[2] + ([p] if p not in last[2] else []))
        else:
            merged.append((s, e, [p]))
    return merged


def largest(start_m: float, end_m: float, over: list[Part]) -> tuple[float, float]:
    """The largest I (either side) on a stretch and where (I² convex on each part: at an end)."""
    best = (-1.0, start_m)
    for p in over:
        for s in (max(p.a, start_m), min(p.b, end_m)):
            for side in ("left", "right"):
                best = max(best, (p.at(side, s), s))
    return best


def smallest(start_m: float, end_m: float, over: list[Part]) -> tuple[float, float]:
    """The smallest I (either side) on a stretch and where (a vertex or an end of a part)."""
    best = (math.inf, start_m)
    for p in over:
        a, b = max(p.a, start_m), min(p.b, end_m)
        for side in ("left", "right"):
            A, B, _ = p.squares(side)
            candidates = [a, b]
            if A > 1e-300:
                vertex = p.a + (-B / (2 * A)) * (p.b - p.a)
                if a < vertex < b:
                    candidates.append(vertex)
            for s in candidates:
                best = min(best, (p.at(side, s), s))
    return best


def covered(runs: tuple[tuple[CrossFall, ...], ...]) -> Iterator[tuple[float, float]]:
    """The stretches [m] a superelevation's runs cover."""
    for run in runs:
        if run and run[-1].station_m > run[0].station_m:
            yield run[0].station_m, run[-1].station_m
